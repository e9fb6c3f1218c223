#include "shape.hpp"

#include <numbers>
#include <sstream>

namespace bubbles::warp {

namespace {

Error make_error(ErrorCode code, const std::string& message) {
    return Error{code, message};
}

std::string point_text(const Vec2& p) {
    std::ostringstream s;
    s << "(" << p.x() << ", " << p.y() << ")";
    return s.str();
}

// O(n²) pair test: shapes are at most a few thousand points, and validation runs once per
// edit, never per frame.
std::optional<std::pair<size_t, size_t>> first_crossing(const Polygon& pts) {
    const size_t n = pts.size();
    for (size_t i = 0; i < n; ++i) {
        const Vec2& a = pts[i];
        const Vec2& b = pts[(i + 1) % n];
        const Rect ab = bounding_box({a, b});
        for (size_t j = i + 1; j < n; ++j) {
            const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
            if (adjacent) continue;
            const Vec2& c = pts[j];
            const Vec2& d = pts[(j + 1) % n];
            if (std::max(c.x(), d.x()) < ab.x0 || std::min(c.x(), d.x()) > ab.x1 ||
                std::max(c.y(), d.y()) < ab.y0 || std::min(c.y(), d.y()) > ab.y1)
                continue;
            if (segments_intersect(a, b, c, d)) return std::make_pair(i, j);
        }
    }
    return std::nullopt;
}

// Adjacent edges that fold back onto each other overlap without a proper crossing.
std::optional<std::pair<size_t, size_t>> first_fold(const Polygon& pts) {
    const size_t n = pts.size();
    for (size_t i = 0; i < n; ++i) {
        const Vec2& a = pts[(i + n - 1) % n];
        const Vec2& b = pts[i];
        const Vec2& c = pts[(i + 1) % n];
        const Vec2 u = b - a, v = c - b;
        if (std::abs(cross(u, v)) <= 1e-12 * u.norm() * v.norm() && u.dot(v) < 0)
            return std::make_pair((i + n - 1) % n, i);
    }
    return std::nullopt;
}

} // namespace

Result<Shape> Shape::make(Polygon input) {
    for (size_t i = 0; i < input.size(); ++i) {
        if (!is_finite(input[i]))
            return make_error(ErrorCode::non_finite,
                              "shape point " + std::to_string(i) + " is not a finite number");
    }
    Polygon pts;
    pts.reserve(input.size());
    for (const Vec2& p : input) {
        if (pts.empty() || (p - pts.back()).norm() > 1e-9) pts.push_back(p);
    }
    while (pts.size() > 1 && (pts.front() - pts.back()).norm() <= 1e-9) pts.pop_back();
    if (pts.size() < 3)
        return make_error(ErrorCode::too_few_points, "shape has " + std::to_string(pts.size()) +
                                                         " distinct points; at least 3 are needed");
    auto crossing_error = [&](std::pair<size_t, size_t> hit) {
        return make_error(ErrorCode::self_intersection,
                          "shape intersects itself: edge " + std::to_string(hit.first) +
                              " starting at " + point_text(pts[hit.first]) + " crosses edge " +
                              std::to_string(hit.second) + " starting at " +
                              point_text(pts[hit.second]));
    };
    // A crossing first: a figure eight also has zero net area, but its fault is the crossing.
    if (auto hit = first_crossing(pts)) return crossing_error(*hit);
    const Rect box = bounding_box(pts);
    const double extent = std::max(box.width(), box.height());
    double area = signed_area(pts);
    if (!(std::abs(area) > 1e-9 * std::max(1.0, extent * extent)))
        return make_error(ErrorCode::zero_area, "shape encloses no area");
    if (auto hit = first_fold(pts)) return crossing_error(*hit);
    if (area < 0) {
        std::reverse(pts.begin(), pts.end());
        area = -area;
    }
    return Shape(std::move(pts), area);
}

std::optional<Error> check_inside(const Shape& S, const Rect& R) {
    if (!R.valid())
        return make_error(ErrorCode::bad_rect, "rect must be finite with width and height > 0");
    for (size_t i = 0; i < S.size(); ++i) {
        if (!R.strictly_contains(S.points()[i], 0))
            return make_error(ErrorCode::shape_outside_rect, "shape point " + std::to_string(i) +
                                                                 " " + point_text(S.points()[i]) +
                                                                 " is not inside the rect");
    }
    return std::nullopt;
}

Result<Shape> Shape::make_inside(Polygon points, const Rect& R) {
    auto shape = make(std::move(points));
    if (!shape) return shape;
    if (auto err = check_inside(*shape, R)) return *err;
    return shape;
}

double Shape::perimeter() const {
    double len = 0;
    for (size_t i = 0; i < points_.size(); ++i)
        len += (points_[(i + 1) % points_.size()] - points_[i]).norm();
    return len;
}

Vec2 Shape::centroid() const {
    Vec2 c = Vec2::Zero();
    const size_t n = points_.size();
    for (size_t i = 0; i < n; ++i) {
        const Vec2& a = points_[i];
        const Vec2& b = points_[(i + 1) % n];
        c += (a + b) * cross(a, b);
    }
    return c / (6 * area_);
}

bool Shape::is_convex() const {
    const size_t n = points_.size();
    for (size_t i = 0; i < n; ++i) {
        const Vec2 u = points_[(i + 1) % n] - points_[i];
        const Vec2 v = points_[(i + 2) % n] - points_[(i + 1) % n];
        if (cross(u, v) < -1e-12 * u.norm() * v.norm()) return false;
    }
    return true;
}

bool Shape::inside(const Rect& R) const {
    return !check_inside(*this, R).has_value();
}

Shape Shape::resampled(size_t count) const {
    count = std::max<size_t>(count, 3);
    const size_t n = points_.size();
    const double total = perimeter();
    Polygon out;
    out.reserve(count);
    size_t edge = 0;
    double edge_start = 0;
    double edge_len = (points_[1 % n] - points_[0]).norm();
    for (size_t k = 0; k < count; ++k) {
        const double s = total * static_cast<double>(k) / static_cast<double>(count);
        while (edge + 1 < n && edge_start + edge_len < s) {
            edge_start += edge_len;
            ++edge;
            edge_len = (points_[(edge + 1) % n] - points_[edge]).norm();
        }
        const double t = edge_len > 0 ? std::clamp((s - edge_start) / edge_len, 0.0, 1.0) : 0.0;
        out.push_back(points_[edge] + t * (points_[(edge + 1) % n] - points_[edge]));
    }
    // Resampling a simple polygon finely enough keeps it simple; if a coarse count cut a
    // corner into a crossing, keep the original.
    auto made = make(std::move(out));
    return made ? std::move(made).value() : *this;
}

Shape Shape::resampled_by_spacing(double spacing) const {
    if (!(spacing > 0) || !std::isfinite(spacing)) return *this;
    const double count = std::ceil(perimeter() / spacing);
    return resampled(static_cast<size_t>(std::clamp(count, 3.0, 65536.0)));
}

Shape Shape::translated(const Vec2& d) const {
    Polygon pts = points_;
    for (Vec2& p : pts) p += d;
    return Shape(std::move(pts), area_);
}

Shape demo_shape(const std::string& name, const Rect& R) {
    const Vec2 c = R.center();
    const double rx = R.width() * 0.36, ry = R.height() * 0.36;
    const int n = 96;
    Polygon pts;
    for (int k = 0; k < n; ++k) {
        const double t = 2 * std::numbers::pi * k / n;
        double r = 1;
        Vec2 p;
        if (name == "star") {
            r = 0.72 + 0.28 * std::cos(5 * t);
            p = {std::cos(t) * r, std::sin(t) * r};
        } else if (name == "kidney") {
            // A C-like kidney: a circle with a deep, smooth bay cut into its right side.
            r = 1 - 0.55 * std::exp(-std::pow(std::remainder(t, 2 * std::numbers::pi) / 0.55, 2));
            p = {std::cos(t) * r, std::sin(t) * r};
        } else {
            // A gently irregular convex blob.
            r = 1 + 0.06 * std::cos(2 * t) - 0.03 * std::sin(3 * t);
            p = {std::cos(t) * r * 0.95, std::sin(t) * r};
        }
        pts.emplace_back(c.x() + rx * p.x(), c.y() + ry * p.y());
    }
    return std::move(Shape::make(std::move(pts))).value();
}

} // namespace bubbles::warp
