// Where a short segment first meets the boundary of a polygon, found through a bucket grid
// of the polygon's edges so that a query costs a few edge tests instead of one per edge.
// The warp ends field lines on S's true outline with it: the interpolated field reaches
// V_S only within a fraction of a cell of ∂S, and that fraction wanders from line to line.
#pragma once

#include "bucket_grid.hpp"
#include "geometry.hpp"

#include <optional>

namespace bubbles::warp {

class BoundaryLocator {
public:
    explicit BoundaryLocator(const Polygon& points);

    // The fraction t ∈ [0, 1] of the segment a → b where it first crosses or touches the
    // boundary; none if it does not.
    std::optional<double> first_crossing(const Vec2& a, const Vec2& b) const;
    bool contains(const Vec2& p) const { return polygon_contains(*points_, p); }

private:
    const Polygon* points_;
    BucketGrid edges_; // edge k runs from point k to point k + 1
};

} // namespace bubbles::warp
