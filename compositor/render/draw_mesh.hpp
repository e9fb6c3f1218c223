// The triangles a painter draws for one bubble: every warping-grid vertex with its place on
// the output (warped, then posed) and its content point. Both painters draw exactly this
// mesh, and input is mapped back through the same warp mesh, so what is seen is what is hit.
#pragma once

#include "warp/geometry.hpp"
#include "warp/warp_mesh.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace bubbles::render {

struct MeshVertex {
    float x, y; // output pixels
    float s, t; // content pixels
};

struct PixelBox {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0; // half-open
    bool empty() const { return x1 <= x0 || y1 <= y0; }
    PixelBox intersect(const PixelBox& o) const;
    PixelBox unite(const PixelBox& o) const;
};

// How far a vertex may be from a whole-pixel offset and still count as one: float vertices
// round at about 1e-4 px. The mesh's cell classification and the rasteriser's per-triangle
// test share it.
inline constexpr double whole_pixel_eps = 2e-3;

struct DrawMesh {
    std::vector<MeshVertex> vertices;
    std::vector<warp::Triangle> triangles; // as grid_triangles: two per grid cell, row by row
    int grid_w = 0, grid_h = 0;            // vertices per row and column
    PixelBox bounds;                       // output pixels covered by any triangle
    // Per grid cell (row by row): whether its four corners show the content moved by the same
    // whole number of pixels (the undistorted inside of S), and by how much (content minus
    // P times output). The rasteriser copies such cells; an opaque bubble hides what lies under
    // them.
    std::vector<uint8_t> undistorted;
    std::vector<std::array<int, 2>> cell_offset;
    // How the content is read in such cells: content = P · output + offset, P row by row. The
    // identity but on a turned or mirrored output (a ceiling or rear projector), where the
    // inside of S is still copied pixel for pixel, in another order.
    std::array<int, 4> copy_map{1, 0, 0, 1};

    // Refills the mesh from a warp mesh and the map from the bubble's local frame to the
    // output. Keeps its storage between calls.
    // texture_offset: subtracted from content points (the focus offset of equation 6).
    void build(const warp::WarpMesh& mesh, const warp::Affine& local_to_output,
               const warp::Vec2& texture_offset = warp::Vec2::Zero());

    // The output pixels whose centres lie in grid cells [i0, i1) × [j0, j1) of undistorted
    // cells (an axis-aligned rectangle on the output, whatever way P reads it): what the
    // rasteriser's copy of them writes.
    PixelBox cell_pixels(int i0, int j0, int i1, int j1) const;

private:
    static std::array<int, 4> whole_pixel_map(const warp::Affine& local_to_output);
    void classify_cells();
};

// The output pixels that a content rectangle can reach: the posed bounding box of the warped
// grid cells it overlaps. A client's damage becomes output damage this way.
PixelBox damage_through_warp(const warp::WarpMesh& mesh, const warp::Affine& local_to_output,
                             const warp::Rect& content_damage);

} // namespace bubbles::render
