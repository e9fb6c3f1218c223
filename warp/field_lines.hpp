// Field lines of the potential (paper 4.1, "Field Lines"): from a point of R \ S up the
// gradient towards S. Parametrised by arc length in content pixels, so the distance mode
// (equation 4) reads distances straight off the trace.
//
// Integrators: euler (the paper's, fixed step), rk4 (fixed step; the reference), and
// adaptive (Bogacki–Shampine 3(2) with step control: long steps where lines are straight,
// short ones where they bend). Crossings of a target potential are located inside the
// last step on its cubic Hermite interpolant, so the end point does not depend on where a
// step happened to land.
#pragma once

#include "boundary_locator.hpp"
#include "potential_field.hpp"

#include <span>
#include <vector>

namespace bubbles::warp {

enum class Integrator { euler, rk4, adaptive };

struct TraceOptions {
    Integrator integrator = Integrator::adaptive;
    double step_cells = 0.25;      // euler and rk4
    double tolerance_cells = 1e-2; // adaptive: local error per step
    double max_step_cells = 8;     // adaptive
    int max_steps = 20000;
    bool operator==(const TraceOptions&) const = default;
};

struct PathPoint {
    Vec2 x;
    Vec2 direction; // unit tangent
    double s;       // arc length from the start
};

class FieldLineTracer {
public:
    FieldLineTracer(const PotentialField& field, const TraceOptions& options);

    // The point of p's field line where the potential reaches target (p itself if it is
    // already there).
    Vec2 to_potential(const Vec2& p, double target) const;
    // The same for many points at once: out[k] for points[k] and targets[k]. The adaptive
    // integrator advances several lines in lock step, so the CPU overlaps their
    // independent field samples instead of waiting on one line's chain of dependent steps.
    void to_potential(std::span<const Vec2> points, std::span<const double> targets,
                      std::span<Vec2> out) const;
    // The whole line from p to ∂S; path.back().s is the distance D_PS along it.
    void to_focus(const Vec2& p, std::vector<PathPoint>& path) const;

    // A point of a recorded path at arc length s (clamped to the path).
    static Vec2 point_at(const std::vector<PathPoint>& path, double s);
    // Ends a path of to_focus() on S's outline itself: cut where it first meets the
    // boundary, or, where it stops short of it, continued along its last direction for up
    // to `reach`. The interpolated field reaches V_S only within about a quarter of a cell
    // of ∂S, differently on neighbouring lines; lengths measured to the outline do not
    // carry that error.
    static void end_on_boundary(std::vector<PathPoint>& path, const BoundaryLocator& boundary,
                                double reach);

private:
    Vec2 direction(const Vec2& x, const FieldSample& sample) const {
        const double n2 = sample.gradient.squaredNorm();
        if (n2 > tiny_gradient_ * tiny_gradient_) return sample.gradient * (1 / std::sqrt(n2));
        return steepest_probe(x);
    }
    Vec2 direction(const Vec2& x) const { return direction(x, field_.sample(x)); }
    Vec2 steepest_probe(const Vec2& x) const;
    struct Request {
        Vec2 p;
        double target;
        std::vector<PathPoint>* path; // null: only the end point is wanted
    };
    // Fixed-step integrators (euler, rk4), one line.
    Vec2 march(const Request& r) const;
    // The adaptive integrator, any number of lines.
    void march_adaptive(std::span<const Request> requests, std::span<Vec2> out) const;
    struct Crossing {
        double target;
        double Va, Vb;           // the potential at both ends of the step
        double slope_a, slope_b; // |∇V| at both ends
    };
    Vec2 locate_crossing(const PathPoint& a, const PathPoint& b, const Crossing& c,
                         bool linear) const;

    const PotentialField& field_;
    TraceOptions options_;
    double cell_ = 1;
    double tiny_gradient_ = 0;
    double stall_rise_ = 0; // a step that climbs less than this has stalled
};

// Cubic Hermite point between two path points.
inline Vec2 hermite(const PathPoint& a, const PathPoint& b, double tau) {
    const double h = b.s - a.s;
    const double t2 = tau * tau, t3 = t2 * tau;
    return (2 * t3 - 3 * t2 + 1) * a.x + (t3 - 2 * t2 + tau) * h * a.direction +
           (-2 * t3 + 3 * t2) * b.x + (t3 - t2) * h * b.direction;
}

} // namespace bubbles::warp
