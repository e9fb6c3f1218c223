// Plain 2D geometry shared by every part of warp/ (and by sensing/ and the compositor).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

namespace bubbles::warp {

using Vec2 = Eigen::Vector2d;
using Polygon = std::vector<Vec2>;

inline bool is_finite(const Vec2& p) {
    return std::isfinite(p.x()) && std::isfinite(p.y());
}

inline double cross(const Vec2& a, const Vec2& b) {
    return a.x() * b.y() - a.y() * b.x();
}

// Axis-aligned rectangle [x0, x1] × [y0, y1].
struct Rect {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;

    static Rect from_size(double w, double h) { return {0, 0, w, h}; }
    double width() const { return x1 - x0; }
    double height() const { return y1 - y0; }
    Vec2 center() const { return {(x0 + x1) / 2, (y0 + y1) / 2}; }
    bool valid() const {
        return std::isfinite(x0) && std::isfinite(y0) && std::isfinite(x1) && std::isfinite(y1) &&
               x1 > x0 && y1 > y0;
    }
    bool contains(const Vec2& p, double margin = 0) const {
        return p.x() >= x0 - margin && p.x() <= x1 + margin && p.y() >= y0 - margin &&
               p.y() <= y1 + margin;
    }
    bool strictly_contains(const Vec2& p, double margin) const {
        return p.x() > x0 + margin && p.x() < x1 - margin && p.y() > y0 + margin &&
               p.y() < y1 - margin;
    }
    Vec2 clamp(const Vec2& p) const {
        return {std::clamp(p.x(), x0, x1), std::clamp(p.y(), y0, y1)};
    }
    Rect united(const Rect& o) const {
        return {std::min(x0, o.x0), std::min(y0, o.y0), std::max(x1, o.x1), std::max(y1, o.y1)};
    }
    Rect grown(double d) const { return {x0 - d, y0 - d, x1 + d, y1 + d}; }
};

Rect bounding_box(const Polygon& points);

// Shoelace formula; positive for counter-clockwise order in a y-up frame.
double signed_area(const Polygon& points);

// Even-odd rule; points exactly on an edge may go either way.
bool polygon_contains(const Polygon& points, const Vec2& p);

// Distance from p to the polygon's boundary, and the boundary point where it is reached
// (p itself for an empty polygon).
double distance_to_boundary(const Polygon& points, const Vec2& p);
Vec2 nearest_boundary_point(const Polygon& points, const Vec2& p);

// Proper or touching intersection of the closed segments ab and cd.
bool segments_intersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

// Where a closed polygon crosses each of a family of evenly spaced lines: the horizontal
// lines y = origin + k·spacing (Axis::rows, crossings are x) or the vertical lines
// x = origin + k·spacing (Axis::columns, crossings are y), k = 0 … count − 1. The half-open
// rule counts a vertex on a line once per crossing, so the parity of the crossings left of
// a point tells whether it is inside. Each edge visits only the lines it spans, so a whole
// grid costs O(edges + crossings) rather than O(edges × lines).
class ScanlineCrossings {
public:
    enum class Axis { rows, columns };
    void compute(const Polygon& points, Axis axis, double origin, double spacing, int count);
    // Sorted crossings of line k.
    const double* begin(int k) const { return at_.data() + start_[k]; }
    const double* end(int k) const { return at_.data() + start_[k + 1]; }
    size_t size(int k) const { return static_cast<size_t>(start_[k + 1] - start_[k]); }

private:
    std::vector<int> start_; // line → first crossing in at_
    std::vector<double> at_;
    std::vector<int> fill_;
};

// A similarity transform p ↦ s·Rot(θ)·p + t.
struct Similarity {
    double scale = 1;
    double angle = 0; // radians
    Vec2 translation = Vec2::Zero();

    Vec2 apply(const Vec2& p) const {
        const double c = std::cos(angle) * scale, s = std::sin(angle) * scale;
        return {c * p.x() - s * p.y() + translation.x(), s * p.x() + c * p.y() + translation.y()};
    }
    Similarity inverse() const {
        Similarity inv;
        inv.scale = 1 / scale;
        inv.angle = -angle;
        inv.translation = Vec2::Zero();
        inv.translation = -inv.apply(translation);
        return inv;
    }
    // (this ∘ other)(p) = this(other(p))
    Similarity compose(const Similarity& other) const {
        Similarity r;
        r.scale = scale * other.scale;
        r.angle = angle + other.angle;
        r.translation = apply(other.translation);
        return r;
    }
};

// An affine map p ↦ L·p + t. A similarity followed by an output's transform is one: a flipped
// (mirrored) output turns the table's orientation over, which no similarity can.
struct Affine {
    Eigen::Matrix2d linear = Eigen::Matrix2d::Identity();
    Vec2 translation = Vec2::Zero();

    Affine() = default;
    Affine(const Eigen::Matrix2d& l, const Vec2& t)
        : linear(l)
        , translation(t) {}
    // Every similarity is one, so the two mix freely.
    Affine(const Similarity& s)
        : translation(s.translation) {
        const double c = std::cos(s.angle) * s.scale, sn = std::sin(s.angle) * s.scale;
        linear << c, -sn, sn, c;
    }

    Vec2 apply(const Vec2& p) const { return linear * p + translation; }
    // (this ∘ other)(p) = this(other(p))
    Affine compose(const Affine& other) const {
        return {linear * other.linear, apply(other.translation)};
    }
    bool operator==(const Affine& o) const {
        return linear == o.linear && translation == o.translation;
    }
};

} // namespace bubbles::warp
