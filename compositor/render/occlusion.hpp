// What an opaque bubble is sure to cover: the largest axis-aligned rectangle of its
// undistorted grid cells (the inside of S, which the rasteriser copies pixel for pixel).
// Whatever lies under that rectangle in the bubbles below need not be drawn. Only the
// undistorted cells qualify: their pixels are written exactly, whatever the content.
#pragma once

#include "draw_mesh.hpp"

namespace bubbles::render {

// Output pixels whose centres lie in the largest rectangle of grid cells that show the
// content moved by one whole-pixel offset; empty when there is none.
PixelBox solid_box(const DrawMesh& mesh);

} // namespace bubbles::render
