#include "bucket_grid.hpp"

namespace bubbles::warp {

BucketGrid::BucketGrid(const Rect& bounds, int nx, int ny, std::span<const Rect> boxes)
    : bounds_(bounds)
    , nx_(std::max(1, nx))
    , ny_(std::max(1, ny))
    , sx_(nx_ / std::max(bounds.width(), 1e-9))
    , sy_(ny_ / std::max(bounds.height(), 1e-9)) {
    std::vector<int> count(static_cast<size_t>(nx_) * ny_ + 1, 0);
    auto each_bucket = [&](const Rect& box, auto&& fn) {
        const Span s = span_of(box);
        for (int j = s.j0; j <= s.j1; ++j)
            for (int i = s.i0; i <= s.i1; ++i) fn(static_cast<size_t>(j) * nx_ + i);
    };
    for (const Rect& box : boxes) each_bucket(box, [&](size_t b) { ++count[b + 1]; });
    for (size_t b = 1; b < count.size(); ++b) count[b] += count[b - 1];
    start_ = count;
    items_.resize(static_cast<size_t>(count.back()));
    for (size_t k = 0; k < boxes.size(); ++k)
        each_bucket(boxes[k], [&](size_t b) { items_[count[b]++] = static_cast<int>(k); });
}

BucketGrid::Span BucketGrid::span_of(const Rect& box) const {
    // Clamped before the cast: a box far outside the bounds has no bucket number as an int.
    auto bucket = [](double at, int count) {
        return at > 0 ? static_cast<int>(std::min(at, count - 1.0)) : 0;
    };
    auto column = [&](double x) { return bucket((x - bounds_.x0) * sx_, nx_); };
    auto row = [&](double y) { return bucket((y - bounds_.y0) * sy_, ny_); };
    return {column(box.x0), column(box.x1), row(box.y0), row(box.y1)};
}

std::span<const int> BucketGrid::at(const Vec2& p) const {
    if (items_.empty() || !is_finite(p) || !bounds_.contains(p, 1e-9)) return {};
    const Span s = span_of({p.x(), p.y(), p.x(), p.y()});
    const size_t b = static_cast<size_t>(s.j0) * nx_ + s.i0;
    return {items_.data() + start_[b], static_cast<size_t>(start_[b + 1] - start_[b])};
}

} // namespace bubbles::warp
