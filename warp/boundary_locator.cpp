#include "boundary_locator.hpp"

#include <cmath>

namespace bubbles::warp {

BoundaryLocator::BoundaryLocator(const Polygon& points)
    : points_(&points) {
    const size_t n = points.size();
    if (n < 2) return;
    // Buckets about the size of a mean edge: a few edges in each along the outline.
    std::vector<Rect> boxes(n);
    double perimeter = 0;
    for (size_t k = 0; k < n; ++k) {
        const Vec2& a = points[k];
        const Vec2& b = points[(k + 1) % n];
        perimeter += (b - a).norm();
        boxes[k] = {std::min(a.x(), b.x()), std::min(a.y(), b.y()), std::max(a.x(), b.x()),
                    std::max(a.y(), b.y())};
    }
    const Rect bounds = bounding_box(points);
    const double side = std::max(perimeter / n, 1e-9 * (1 + perimeter));
    const int nx = std::clamp(static_cast<int>(bounds.width() / side) + 1, 1, 256);
    const int ny = std::clamp(static_cast<int>(bounds.height() / side) + 1, 1, 256);
    edges_ = BucketGrid(bounds, nx, ny, boxes);
}

std::optional<double> BoundaryLocator::first_crossing(const Vec2& a, const Vec2& b) const {
    const Polygon& pts = *points_;
    const size_t n = pts.size();
    const Vec2 d = b - a;
    double best = 2;
    const Rect box{std::min(a.x(), b.x()), std::min(a.y(), b.y()), std::max(a.x(), b.x()),
                   std::max(a.y(), b.y())};
    edges_.for_each_near(box, [&](int edge) {
        const Vec2& p = pts[static_cast<size_t>(edge)];
        const Vec2 q = pts[(static_cast<size_t>(edge) + 1) % n] - p;
        const double denom = cross(d, q);
        if (std::abs(denom) < 1e-300) return; // parallel: the neighbouring edges catch it
        const double t = cross(p - a, q) / denom;
        const double u = cross(p - a, d) / denom;
        if (t >= 0 && t <= 1 && u >= 0 && u <= 1) best = std::min(best, t);
    });
    if (best > 1) return std::nullopt;
    return best;
}

} // namespace bubbles::warp
