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

double distance_to_boundary(const Polygon& points, const Vec2& p) {
    double best = std::numeric_limits<double>::max();
    const size_t n = points.size();
    for (size_t i = 0; i < n; ++i) {
        const Vec2& a = points[i];
        const Vec2 ab = points[(i + 1) % n] - a;
        const double len2 = ab.squaredNorm();
        const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
        best = std::min(best, (a + t * ab - p).norm());
    }
    return n ? best : 0;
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

namespace {
template <int Along, int Across>
void axis_crossings(const Polygon& points, double level, std::vector<double>& out) {
    out.clear();
    const size_t n = points.size();
    for (size_t i = 0, j = n - 1; i < n; j = i++) {
        const double ai = points[i][Across], aj = points[j][Across];
        if ((ai > level) != (aj > level)) {
            const double t = (level - ai) / (aj - ai);
            out.push_back(points[i][Along] + t * (points[j][Along] - points[i][Along]));
        }
    }
    std::sort(out.begin(), out.end());
}
} // namespace

void row_crossings(const Polygon& points, double y0, std::vector<double>& out) {
    axis_crossings<0, 1>(points, y0, out);
}

void column_crossings(const Polygon& points, double x0, std::vector<double>& out) {
    axis_crossings<1, 0>(points, x0, out);
}

} // namespace bubbles::warp
