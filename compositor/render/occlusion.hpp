// What an opaque bubble is sure to cover, so that the bubbles below need not draw it: a
// rectangle of its undistorted cells (copied pixel for pixel whatever the content), or,
// when its content is opaque, the largest rectangle inside its whole outline.
#pragma once

#include "draw_mesh.hpp"

namespace bubbles::render {

// Output pixels whose centres lie in the largest rectangle of grid cells that show the
// content moved by one whole-pixel offset; empty when there is none.
PixelBox solid_box(const DrawMesh& mesh);

// Output pixels a bubble of opaque content surely writes: the largest axis-aligned
// rectangle inside its warped outline, a pixel clear of it on every side. The triangles of
// the mesh cover every pixel centre inside the outline, and opaque content gives every such
// pixel an opaque colour, filtered or not. Only the part within `view` (the output) is
// looked at: the search is quadratic in the rows, and a huge bubble reaches far past any
// output.
PixelBox inscribed_box(const DrawMesh& mesh, const PixelBox& view);

} // namespace bubbles::render
