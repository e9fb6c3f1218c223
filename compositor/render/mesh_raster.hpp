// The CPU painter's core: textured triangles into a 32-bit image, with no renderer behind
// it. pixman composites through one transform per call and rasterises a mask per triangle,
// which is far too slow for thousands of small triangles a frame; a scanline rasteriser
// with one affine map per triangle costs a few nanoseconds a pixel and copies the undistorted
// inside of S pixel for pixel.
#pragma once

#include "draw_mesh.hpp"

#include <cstdint>

namespace bubbles::render {

// Premultiplied ARGB in native 32-bit words (pixman's a8r8g8b8 / x8r8g8b8).
struct Image32 {
    uint32_t* data = nullptr;
    int width = 0, height = 0;
    int stride = 0;      // in pixels
    bool opaque = false; // x8r8g8b8: the top byte is not alpha
};

struct MeshSource {
    const Image32* image = nullptr;
    // Content coordinates of the image's pixel (0, 0) corner: a surface's place in the
    // bubble's content.
    double x = 0, y = 0;
    // Image pixels per content pixel (a surface with buffer scale 2, or a viewport).
    double scale_x = 1, scale_y = 1;
};

struct RasterStats {
    long pixels = 0;        // pixels written
    long copied_pixels = 0; // of which by the whole-pixel fast path
    int triangles = 0;      // triangles that covered at least one row
};

// Draws every triangle of the mesh that samples the source, clipped to clip and to dst.
// Triangles cover pixel centres with a consistent rule, so neighbours leave no seam and
// overlap nowhere. Content points outside the source image are left untouched.
RasterStats draw_mesh(const DrawMesh& mesh, const MeshSource& source, Image32& dst,
                      const PixelBox& clip);

// Fills a box with one opaque colour.
void fill_box(Image32& dst, const PixelBox& box, uint32_t argb);

} // namespace bubbles::render
