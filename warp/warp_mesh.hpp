// The warping grid of paper 4.1 ("Optimization"): a W×H grid of content points (x, y) over
// R with their warped points (u, v). The painters draw exactly these triangles, and input
// is mapped back on the same piecewise-linear mesh, so a click lands on what is drawn.
#pragma once

#include "bucket_grid.hpp"
#include "geometry.hpp"

#include <array>
#include <optional>
#include <vector>

namespace bubbles::warp {

using Triangle = std::array<int, 3>;

// The triangles of a W×H vertex grid (row by row), each quad split along the same
// diagonal, counter-clockwise in the content frame.
std::vector<Triangle> grid_triangles(int W, int H);

// Twice the warped area below which a triangle of a W×H grid over R counts as folded:
// triangles squeezed to nothing (V_Δ → 0 clips to S) are not folds, only a reversed
// orientation beyond rounding is.
double fold_threshold(int W, int H, const Rect& R);
// The folded triangles of grid_triangles(W, H) for the warped points (row by row), counted
// quad by quad without allocating.
int folded_grid_triangles(int W, int H, const Rect& R, const std::vector<Vec2>& warped);

class WarpMesh {
public:
    WarpMesh() = default;
    WarpMesh(int W, int H, const Rect& R, std::vector<Vec2> warped);

    int width() const { return W_; }
    int height() const { return H_; }
    const Rect& rect() const { return R_; }
    Vec2 content(int i, int j) const;
    std::vector<Vec2> content_points() const;
    const std::vector<Vec2>& warped() const { return warped_; }
    const Vec2& warped(int i, int j) const { return warped_[j * W_ + i]; }
    const std::vector<Triangle>& triangles() const { return triangles_; }

    // ∂C₂: the warped border of R, counter-clockwise, starting at R's corner (x0, y0).
    Polygon outline() const;
    // Triangles whose warped orientation is reversed (a fold in the mapping).
    int flipped_triangles() const;
    // The piecewise-linear forward map M of an arbitrary content point; none outside R.
    std::optional<Vec2> forward(const Vec2& xy) const;

private:
    int W_ = 0, H_ = 0;
    Rect R_;
    std::vector<Vec2> warped_;
    std::vector<Triangle> triangles_;
};

// M⁻¹ on the mesh: a bucket grid over the warped triangles, barycentric weights inside the
// one that holds (u, v). Off the bubble there is no content point.
class InverseLookup {
public:
    explicit InverseLookup(const WarpMesh& mesh);
    std::optional<Vec2> content_at(const Vec2& uv) const;

private:
    const WarpMesh* mesh_;
    BucketGrid triangles_;
};

} // namespace bubbles::warp
