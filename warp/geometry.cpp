#include "geometry.hpp"

#include <limits>

namespace bubbles::warp {

Rect bounding_box(const Polygon& points) {
    if (points.empty()) return {};
    Rect r{points[0].x(), points[0].y(), points[0].x(), points[0].y()};
    for (const Vec2& p : points) {
        r.x0 = std::min(r.x0, p.x());
        r.y0 = std::min(r.y0, p.y());
        r.x1 = std::max(r.x1, p.x());
        r.y1 = std::max(r.y1, p.y());
    }
    return r;
}

double signed_area(const Polygon& points) {
    const size_t n = points.size();
    double twice = 0;
    for (size_t i = 0; i < n; ++i) twice += cross(points[i], points[(i + 1) % n]);
    return twice / 2;
}

bool polygon_contains(const Polygon& points, const Vec2& p) {
    bool inside = false;
    const size_t n = points.size();
    for (size_t i = 0, j = n - 1; i < n; j = i++) {
        const Vec2& a = points[i];
        const Vec2& b = points[j];
        if ((a.y() > p.y()) != (b.y() > p.y())) {
            const double x = a.x() + (p.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
            if (p.x() < x) inside = !inside;
        }
    }
    return inside;
}

Vec2 nearest_boundary_point(const Polygon& points, const Vec2& p) {
    double best = std::numeric_limits<double>::max();
    Vec2 at = p;
    const size_t n = points.size();
    for (size_t i = 0; i < n; ++i) {
        const Vec2& a = points[i];
        const Vec2 ab = points[(i + 1) % n] - a;
        const double len2 = ab.squaredNorm();
        const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
        const Vec2 q = a + t * ab;
        const double d = (q - p).squaredNorm();
        if (d < best) best = d, at = q;
    }
    return at;
}

double distance_to_boundary(const Polygon& points, const Vec2& p) {
    return (nearest_boundary_point(points, p) - p).norm();
}

namespace {
int orientation(const Vec2& a, const Vec2& b, const Vec2& c) {
    const double v = cross(b - a, c - a);
    const double scale = (b - a).lpNorm<Eigen::Infinity>() * (c - a).lpNorm<Eigen::Infinity>();
    if (std::abs(v) <= 1e-12 * scale) return 0;
    return v > 0 ? 1 : -1;
}
bool on_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
    return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
           std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}
} // namespace

bool segments_intersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
    const int o1 = orientation(a, b, c), o2 = orientation(a, b, d);
    const int o3 = orientation(c, d, a), o4 = orientation(c, d, b);
    if (o1 != o2 && o3 != o4) return true;
    if (o1 == 0 && on_segment(a, b, c)) return true;
    if (o2 == 0 && on_segment(a, b, d)) return true;
    if (o3 == 0 && on_segment(c, d, a)) return true;
    if (o4 == 0 && on_segment(c, d, b)) return true;
    return false;
}

void ScanlineCrossings::compute(const Polygon& points, Axis axis, double origin, double spacing,
                                int count) {
    const int across = axis == Axis::rows ? 1 : 0, along = 1 - across;
    const size_t n = points.size();
    start_.assign(static_cast<size_t>(count) + 1, 0);
    // Calls fn(line, crossing) for every line the edge j → i crosses.
    auto for_crossings = [&](size_t i, size_t j, auto&& fn) {
        const double ai = points[i][across], aj = points[j][across];
        const double lo = std::min(ai, aj), hi = std::max(ai, aj);
        // The range is widened by one line each way and every line is tested exactly, so
        // rounding in the division cannot drop or double a crossing.
        const int k0 = std::max(0, static_cast<int>(std::ceil((lo - origin) / spacing)) - 1);
        const int k1 =
            std::min(count - 1, static_cast<int>(std::floor((hi - origin) / spacing)) + 1);
        for (int k = k0; k <= k1; ++k) {
            const double level = origin + k * spacing;
            if ((ai > level) != (aj > level)) {
                const double t = (level - ai) / (aj - ai);
                fn(k, points[i][along] + t * (points[j][along] - points[i][along]));
            }
        }
    };
    for (size_t i = 0, j = n - 1; i < n; j = i++)
        for_crossings(i, j, [&](int k, double) { ++start_[k + 1]; });
    for (int k = 0; k < count; ++k) start_[k + 1] += start_[k];
    at_.resize(static_cast<size_t>(start_[count]));
    fill_.assign(start_.begin(), start_.end() - 1);
    for (size_t i = 0, j = n - 1; i < n; j = i++)
        for_crossings(i, j, [&](int k, double x) { at_[fill_[k]++] = x; });
    for (int k = 0; k < count; ++k) std::sort(at_.begin() + start_[k], at_.begin() + start_[k + 1]);
}

} // namespace bubbles::warp
