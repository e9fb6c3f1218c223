// A uniform grid of buckets over a rectangle, each listing the items whose bounding box
// touches it (compressed rows), so that a point or a small box meets only the few items
// near it. The mesh's inverse lookup files triangles in one, the boundary locator edges.
#pragma once

#include "geometry.hpp"

#include <span>
#include <vector>

namespace bubbles::warp {

class BucketGrid {
public:
    BucketGrid() = default;
    // nx × ny buckets over bounds; boxes[k] is item k's bounding box.
    BucketGrid(const Rect& bounds, int nx, int ny, std::span<const Rect> boxes);

    const Rect& bounds() const { return bounds_; }
    bool empty() const { return items_.empty(); }
    // The items filed in the bucket that holds p; none outside the grid.
    std::span<const int> at(const Vec2& p) const;
    // fn(item) for every item filed in a bucket the box touches; an item that spans several
    // of them comes once for each.
    template <class Fn> void for_each_near(const Rect& box, Fn&& fn) const {
        if (items_.empty() || box.x1 < bounds_.x0 || box.x0 > bounds_.x1 || box.y1 < bounds_.y0 ||
            box.y0 > bounds_.y1)
            return;
        const Span s = span_of(box);
        for (int j = s.j0; j <= s.j1; ++j)
            for (int i = s.i0; i <= s.i1; ++i) {
                const size_t b = static_cast<size_t>(j) * nx_ + i;
                for (int e = start_[b]; e < start_[b + 1]; ++e) fn(items_[e]);
            }
    }

private:
    struct Span {
        int i0, i1, j0, j1;
    };
    Span span_of(const Rect& box) const;

    Rect bounds_;
    int nx_ = 1, ny_ = 1;
    double sx_ = 1, sy_ = 1; // buckets per content pixel
    std::vector<int> start_; // bucket → first entry in items_
    std::vector<int> items_;
};

} // namespace bubbles::warp
