// The focus shape S of paper section 4.1: a closed, simple polygon in the bubble's content
// frame. A Shape can only be made through validation, so every Shape in the program is
// simple, finite, and of non-zero area.
#pragma once

#include "error.hpp"
#include "geometry.hpp"

#include <optional>
#include <string>

namespace bubbles::warp {

class Shape {
public:
    // Validates the outline and normalises it: consecutive duplicate points are dropped and
    // the orientation is made counter-clockwise (positive signed area).
    static Result<Shape> make(Polygon points);
    // As make(), and also requires S to lie strictly inside R.
    static Result<Shape> make_inside(Polygon points, const Rect& R);

    const Polygon& points() const { return points_; }
    size_t size() const { return points_.size(); }
    double area() const { return area_; }
    double perimeter() const;
    Vec2 centroid() const;
    Rect bounds() const { return bounding_box(points_); }
    bool is_convex() const;
    bool contains(const Vec2& p) const { return polygon_contains(points_, p); }
    bool inside(const Rect& R) const;

    // Evenly spaced points along the outline by arc length (at least 3).
    Shape resampled(size_t count) const;
    Shape resampled_by_spacing(double spacing) const;
    Shape translated(const Vec2& d) const;

private:
    explicit Shape(Polygon points, double area)
        : points_(std::move(points))
        , area_(area) {}
    Polygon points_;
    double area_ = 0;
};

// Checks that R is finite and non-empty, and that S lies strictly inside it.
std::optional<Error> check_inside(const Shape& S, const Rect& R);

// A shape that is convenient in tests, demos and defaults: an ellipse-like blob, a concave
// kidney, a star, each fitted into the rectangle with the given margin fraction.
Shape demo_shape(const std::string& name, const Rect& R);

} // namespace bubbles::warp
