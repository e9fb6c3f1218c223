#include "field_lines.hpp"

#include <numbers>

namespace bubbles::warp {

Vec2 hermite(const PathPoint& a, const PathPoint& b, double tau) {
    const double h = b.s - a.s;
    const double t2 = tau * tau, t3 = t2 * tau;
    return (2 * t3 - 3 * t2 + 1) * a.x + (t3 - 2 * t2 + tau) * h * a.direction +
           (-2 * t3 + 3 * t2) * b.x + (t3 - t2) * h * b.direction;
}

FieldLineTracer::FieldLineTracer(const PotentialField& field, const TraceOptions& options)
    : field_(field)
    , options_(options) {
    const GridGeometry& g = field.grid();
    cell_ = std::min(g.hx, g.hy);
    const double extent = std::max(g.R.width(), g.R.height());
    tiny_gradient_ = 1e-9 * (V_S - V_R) / extent;
}

// Where the gradient vanishes (R's corners, where two border edges meet, and saddles of the
// discrete field) the line leaves along the direction in which the potential rises most.
Vec2 FieldLineTracer::steepest_probe(const Vec2& x) const {
    constexpr int directions = 16;
    const double radius = 0.5 * cell_;
    double best = -1;
    Vec2 best_dir = Vec2::Zero();
    const double here = field_.potential(x);
    for (int k = 0; k < directions; ++k) {
        const double a = 2 * std::numbers::pi * k / directions;
        const Vec2 d(std::cos(a), std::sin(a));
        const double rise = field_.potential(field_.grid().R.clamp(x + radius * d)) - here;
        if (rise > best) {
            best = rise;
            best_dir = d;
        }
    }
    return best > 0 ? best_dir : Vec2::Zero();
}

Vec2 FieldLineTracer::direction(const Vec2& x, const FieldSample& sample) const {
    const double n2 = sample.gradient.squaredNorm();
    if (n2 > tiny_gradient_ * tiny_gradient_) return sample.gradient * (1 / std::sqrt(n2));
    return steepest_probe(x);
}

Vec2 FieldLineTracer::locate_crossing(const PathPoint& a, const PathPoint& b, double target,
                                      bool linear) const {
    const double fa = field_.potential(a.x) - target;
    const double fb = field_.potential(b.x) - target;
    if (fb <= fa) return b.x;
    if (linear) return a.x + (b.x - a.x) * std::clamp(-fa / (fb - fa), 0.0, 1.0);
    // Illinois variant of regula falsi on the Hermite interpolant.
    double lo = 0, hi = 1, flo = fa, fhi = fb;
    int side = 0;
    double tau = 0;
    // The crossing is wanted to about 1e-6 of a step (steps are at most a few cells).
    const double f_tol = 1e-9 * (V_S - V_R);
    for (int it = 0; it < 12; ++it) {
        tau = std::clamp((lo * fhi - hi * flo) / (fhi - flo), lo, hi);
        const double f = field_.potential(hermite(a, b, tau)) - target;
        if (std::abs(f) < f_tol || hi - lo < 1e-6) break;
        if (f < 0) {
            lo = tau;
            flo = f;
            if (side == -1) fhi /= 2;
            side = -1;
        } else {
            hi = tau;
            fhi = f;
            if (side == 1) flo /= 2;
            side = 1;
        }
    }
    return hermite(a, b, tau);
}

Vec2 FieldLineTracer::march(const Vec2& p, double target, std::vector<PathPoint>* path) const {
    const Rect& R = field_.grid().R;
    PathPoint cur{R.clamp(p), Vec2::Zero(), 0};
    FieldSample s0 = field_.sample(cur.x);
    cur.direction = direction(cur.x, s0);
    if (path) path->push_back(cur);
    double V0 = s0.V;
    if (V0 >= target || cur.direction.isZero()) return cur.x;

    const bool adaptive = options_.integrator == Integrator::adaptive;
    const double tol = options_.tolerance_cells * cell_;
    const double h_min = 1e-3 * cell_;
    const double h_max = (adaptive ? options_.max_step_cells : options_.step_cells) * cell_;
    double h = adaptive ? cell_ : options_.step_cells * cell_;
    const double max_length = 4 * (R.width() + R.height());

    for (int step = 0; step < options_.max_steps && cur.s < max_length; ++step) {
        const Vec2& x = cur.x;
        const Vec2& k1 = cur.direction;
        // Near the target, shorten the step towards the estimated crossing so the root is
        // found where the interpolant is accurate.
        double h_try = h;
        const double slope = s0.gradient.norm();
        if (adaptive && slope > tiny_gradient_)
            h_try = std::min(h_try, std::max(0.5 * cell_, 1.5 * (target - V0) / slope));

        Vec2 x1;
        double err = 0;
        if (options_.integrator == Integrator::euler) {
            x1 = x + h_try * k1;
        } else if (options_.integrator == Integrator::rk4) {
            const Vec2 k2 = direction(R.clamp(x + h_try / 2 * k1));
            const Vec2 k3 = direction(R.clamp(x + h_try / 2 * k2));
            const Vec2 k4 = direction(R.clamp(x + h_try * k3));
            x1 = x + h_try / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        } else {
            const Vec2 k2 = direction(R.clamp(x + h_try / 2 * k1));
            const Vec2 k3 = direction(R.clamp(x + 0.75 * h_try * k2));
            x1 = x + h_try * (2.0 / 9 * k1 + 1.0 / 3 * k2 + 4.0 / 9 * k3);
            const Vec2 k4 = direction(R.clamp(x1));
            err = h_try * (-5.0 / 72 * k1 + 1.0 / 12 * k2 + 1.0 / 9 * k3 - 1.0 / 8 * k4).norm();
            if (err > tol && h_try > h_min) {
                h = std::max(h_min, h_try * std::max(0.2, 0.9 * std::cbrt(tol / err)));
                continue;
            }
        }
        x1 = R.clamp(x1);
        const FieldSample s1 = field_.sample(x1);
        PathPoint next{x1, direction(x1, s1), cur.s + (x1 - x).norm()};
        if (s1.V >= target) {
            const bool linear = options_.integrator == Integrator::euler;
            const Vec2 hit = locate_crossing(cur, next, target, linear);
            if (path) {
                path->push_back({hit, direction(hit), cur.s + (hit - x).norm()});
            }
            return hit;
        }
        if (next.direction.isZero() || (x1 - x).norm() < 1e-12 * cell_) break; // stuck
        if (path) path->push_back(next);
        cur = next;
        s0 = s1;
        V0 = s1.V;
        if (adaptive) {
            const double grow = err > 0 ? 0.9 * std::cbrt(tol / err) : 4.0;
            h = std::clamp(h_try * std::min(4.0, grow), h_min, h_max);
        }
    }
    return cur.x;
}

Vec2 FieldLineTracer::to_potential(const Vec2& p, double target) const {
    return march(p, std::min(target, V_S), nullptr);
}

void FieldLineTracer::to_focus(const Vec2& p, std::vector<PathPoint>& path) const {
    path.clear();
    march(p, V_S - 1e-10 * (V_S - V_R), &path);
}

Vec2 FieldLineTracer::point_at(const std::vector<PathPoint>& path, double s) {
    if (path.empty()) return Vec2::Zero();
    if (s <= 0) return path.front().x;
    if (s >= path.back().s) return path.back().x;
    size_t lo = 0, hi = path.size() - 1;
    while (hi - lo > 1) {
        const size_t mid = (lo + hi) / 2;
        (path[mid].s <= s ? lo : hi) = mid;
    }
    const double len = path[hi].s - path[lo].s;
    if (!(len > 0)) return path[lo].x;
    return hermite(path[lo], path[hi], (s - path[lo].s) / len);
}

} // namespace bubbles::warp
