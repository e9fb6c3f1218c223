#include "field_lines.hpp"

#include <numbers>

namespace bubbles::warp {

namespace {
// q^(1/3), the step-size factor of a third-order pair, to the few digits a step controller
// needs, without a libm call on the tracer's critical path: a rational seed and two Halley
// steps. Outside [1e-3, 100] the controller clamps the factor anyway.
double step_factor(double q) {
    q = std::clamp(q, 1e-3, 100.0);
    double x = (1 + 2 * q) / (2 + q);
    for (int k = 0; k < 2; ++k) {
        const double x3 = x * x * x;
        x *= (x3 + 2 * q) / (2 * x3 + q);
    }
    return x;
}
} // namespace

FieldLineTracer::FieldLineTracer(const PotentialField& field, const TraceOptions& options)
    : field_(field)
    , options_(options) {
    const GridGeometry& g = field.grid();
    cell_ = std::min(g.hx, g.hy);
    const double extent = std::max(g.R.width(), g.R.height());
    tiny_gradient_ = 1e-9 * (V_S - V_R) / extent;
    stall_rise_ = 1e-13 * (V_S - V_R);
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

Vec2 FieldLineTracer::locate_crossing(const PathPoint& a, const PathPoint& b, const Crossing& c,
                                      bool linear) const {
    const double fa = c.Va - c.target;
    const double fb = c.Vb - c.target;
    if (fb <= fa) return b.x;
    if (linear) return a.x + (b.x - a.x) * std::clamp(-fa / (fb - fa), 0.0, 1.0);
    // First guess without sampling: along the step V(τ) is close to the cubic through both
    // ends with slopes |∇V|·h (the line follows the gradient); a few Newton steps on it.
    const double h = b.s - a.s;
    const double da = c.slope_a * h, db = c.slope_b * h;
    double guess = -fa / (fb - fa);
    for (int it = 0; it < 2; ++it) {
        const double t = guess, t2 = t * t, t3 = t2 * t;
        const double v = (2 * t3 - 3 * t2 + 1) * fa + (t3 - 2 * t2 + t) * da +
                         (-2 * t3 + 3 * t2) * fb + (t3 - t2) * db;
        const double dv = (6 * t2 - 6 * t) * fa + (3 * t2 - 4 * t + 1) * da +
                          (-6 * t2 + 6 * t) * fb + (3 * t2 - 2 * t) * db;
        if (!(dv > 0)) break;
        guess = std::clamp(t - v / dv, 0.0, 1.0);
    }
    // Then the Illinois variant of regula falsi on the position's Hermite interpolant,
    // starting from that guess.
    double lo = 0, hi = 1, flo = fa, fhi = fb;
    int side = 0;
    double tau = guess;
    // The crossing is wanted to 1e-4 of a cell (that much potential at the end's slope):
    // the outermost rows of a strongly compressed ring lie closer together than that, and a
    // coarser crossing can fold their sliver triangles.
    const double f_tol = 1e-4 * cell_ * std::max(c.slope_b, tiny_gradient_);
    const double tau_tol = 1e-4 * cell_ / std::max(h, 1e-300);
    for (int it = 0; it < 12; ++it) {
        if (it > 0) tau = std::clamp((lo * fhi - hi * flo) / (fhi - flo), lo, hi);
        const double f = field_.potential(hermite(a, b, tau)) - c.target;
        if (std::abs(f) < f_tol || hi - lo < tau_tol) break;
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

Vec2 FieldLineTracer::march(const Request& r) const {
    const Rect& R = field_.grid().R;
    const double target = r.target;
    PathPoint cur{R.clamp(r.p), Vec2::Zero(), 0};
    FieldSample s0 = field_.sample(cur.x);
    cur.direction = direction(cur.x, s0);
    if (r.path) r.path->push_back(cur);
    if (s0.V >= target || cur.direction.isZero()) return cur.x;
    const double h = options_.step_cells * cell_;
    const double max_length = 4 * (R.width() + R.height());
    const bool euler = options_.integrator == Integrator::euler;
    for (int step = 0; step < options_.max_steps && cur.s < max_length; ++step) {
        const Vec2& x = cur.x;
        const Vec2& k1 = cur.direction;
        Vec2 x1;
        if (euler) {
            x1 = x + h * k1;
        } else {
            const Vec2 k2 = direction(R.clamp(x + h / 2 * k1));
            const Vec2 k3 = direction(R.clamp(x + h / 2 * k2));
            const Vec2 k4 = direction(R.clamp(x + h * k3));
            x1 = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        }
        x1 = R.clamp(x1);
        const FieldSample s1 = field_.sample(x1);
        const PathPoint next{x1, direction(x1, s1), cur.s + (x1 - x).norm()};
        if (s1.V >= target) {
            const Vec2 hit = locate_crossing(
                cur, next, {target, s0.V, s1.V, s0.gradient.norm(), s1.gradient.norm()}, euler);
            if (r.path) r.path->push_back({hit, direction(hit), cur.s + (hit - x).norm()});
            return hit;
        }
        if (!(s1.V > s0.V + stall_rise_) || next.direction.isZero()) break; // see march_adaptive
        if (r.path) r.path->push_back(next);
        cur = next;
        s0 = s1;
    }
    return cur.x;
}

void FieldLineTracer::march_adaptive(std::span<const Request> requests, std::span<Vec2> out) const {
    // Bogacki–Shampine 3(2) with step control, on `lanes` lines at a time. Every phase of
    // a step runs over all lanes before the next phase, so the lanes' samples are
    // independent of each other and overlap in the pipeline.
    constexpr int lanes = 4;
    struct Lane {
        PathPoint cur;
        FieldSample s0;
        const Request* request = nullptr;
        size_t index = 0;
        double h = 0, h_try = 0;
        int steps = 0;
        Vec2 k2, k3, x1;
        FieldSample s1;
        Vec2 k4;
    };
    const Rect& R = field_.grid().R;
    const double tol = options_.tolerance_cells * cell_;
    const double h_min = 1e-3 * cell_;
    const double h_max = options_.max_step_cells * cell_;
    const double max_length = 4 * (R.width() + R.height());

    Lane lane[lanes];
    size_t next_request = 0;
    // Starts the next request that needs tracing in this lane; false when none is left.
    auto refill = [&](Lane& ln) {
        while (next_request < requests.size()) {
            const size_t k = next_request++;
            const Request& r = requests[k];
            ln.cur = {R.clamp(r.p), Vec2::Zero(), 0};
            ln.s0 = field_.sample(ln.cur.x);
            ln.cur.direction = direction(ln.cur.x, ln.s0);
            if (r.path) r.path->push_back(ln.cur);
            if (ln.s0.V >= r.target || ln.cur.direction.isZero()) {
                out[k] = ln.cur.x;
                continue;
            }
            ln.request = &r;
            ln.index = k;
            ln.steps = 0;
            // The first step aims at the crossing as a straight line would reach it.
            const double slope = ln.s0.gradient.norm();
            const double guess = slope > tiny_gradient_ ? (r.target - ln.s0.V) / slope : cell_;
            ln.h = std::clamp(guess, cell_, std::min(h_max, 3 * cell_));
            return true;
        }
        ln.request = nullptr;
        return false;
    };
    int active = 0;
    for (Lane& ln : lane) active += refill(ln);

    auto finish = [&](Lane& ln, const Vec2& end) {
        out[ln.index] = end;
        if (!refill(ln)) --active;
    };

    while (active > 0) {
        for (Lane& ln : lane) {
            if (!ln.request) continue;
            // Near the target, shorten the step towards the estimated crossing so the root
            // is found where the interpolant is accurate.
            ln.h_try = ln.h;
            const double slope = ln.s0.gradient.norm();
            if (slope > tiny_gradient_)
                ln.h_try = std::min(
                    ln.h_try, std::max(0.5 * cell_, 1.5 * (ln.request->target - ln.s0.V) / slope));
            ln.k2 = direction(R.clamp(ln.cur.x + ln.h_try / 2 * ln.cur.direction));
        }
        for (Lane& ln : lane) {
            if (ln.request) ln.k3 = direction(R.clamp(ln.cur.x + 0.75 * ln.h_try * ln.k2));
        }
        for (Lane& ln : lane) {
            if (!ln.request) continue;
            ln.x1 = R.clamp(ln.cur.x + ln.h_try * (2.0 / 9 * ln.cur.direction + 1.0 / 3 * ln.k2 +
                                                   4.0 / 9 * ln.k3));
            ln.s1 = field_.sample(ln.x1);
            ln.k4 = direction(ln.x1, ln.s1);
        }
        for (Lane& ln : lane) {
            if (!ln.request) continue;
            const Request& r = *ln.request;
            const Vec2& k1 = ln.cur.direction;
            const double err =
                ln.h_try *
                (-5.0 / 72 * k1 + 1.0 / 12 * ln.k2 + 1.0 / 9 * ln.k3 - 1.0 / 8 * ln.k4).norm();
            if (err > tol && ln.h_try > h_min) {
                ln.h = std::max(h_min, ln.h_try * std::max(0.2, 0.9 * step_factor(tol / err)));
                continue;
            }
            const Vec2& x = ln.cur.x;
            const PathPoint next{ln.x1, ln.k4, ln.cur.s + (ln.x1 - x).norm()};
            if (ln.s1.V >= r.target) {
                const Vec2 hit = locate_crossing(
                    ln.cur, next,
                    {r.target, ln.s0.V, ln.s1.V, ln.s0.gradient.norm(), ln.s1.gradient.norm()},
                    false);
                if (r.path) r.path->push_back({hit, direction(hit), ln.cur.s + (hit - x).norm()});
                finish(ln, hit);
                continue;
            }
            // A step that does not climb has met a local maximum of the interpolated field
            // (the continuous field has none; the discrete one can, within a cell of ∂S):
            // the line ends there instead of oscillating across it.
            const bool stalled = !(ln.s1.V > ln.s0.V + stall_rise_);
            if (stalled || next.direction.isZero() || ++ln.steps >= options_.max_steps ||
                next.s >= max_length) {
                finish(ln, stalled || next.direction.isZero() ? x : ln.x1);
                continue;
            }
            if (r.path) r.path->push_back(next);
            ln.cur = next;
            ln.s0 = ln.s1;
            const double grow = err > 0 ? 0.9 * step_factor(tol / err) : 4.0;
            ln.h = std::clamp(ln.h_try * std::min(4.0, grow), h_min, h_max);
        }
    }
}

Vec2 FieldLineTracer::to_potential(const Vec2& p, double target) const {
    Vec2 out;
    const Request r{p, std::min(target, V_S), nullptr};
    if (options_.integrator != Integrator::adaptive) return march(r);
    march_adaptive({&r, 1}, {&out, 1});
    return out;
}

void FieldLineTracer::to_potential(std::span<const Vec2> points, std::span<const double> targets,
                                   std::span<Vec2> out) const {
    std::vector<Request> requests(points.size());
    for (size_t k = 0; k < points.size(); ++k)
        requests[k] = {points[k], std::min(targets[k], V_S), nullptr};
    if (options_.integrator != Integrator::adaptive) {
        for (size_t k = 0; k < requests.size(); ++k) out[k] = march(requests[k]);
        return;
    }
    march_adaptive(requests, out);
}

void FieldLineTracer::to_focus(const Vec2& p, std::vector<PathPoint>& path) const {
    path.clear();
    const Request r{p, V_S - 1e-10 * (V_S - V_R), &path};
    if (options_.integrator != Integrator::adaptive) {
        march(r);
        return;
    }
    Vec2 end;
    march_adaptive({&r, 1}, {&end, 1});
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

void FieldLineTracer::end_on_boundary(std::vector<PathPoint>& path, const BoundaryLocator& boundary,
                                      double reach) {
    if (path.empty()) return;
    // Each step is followed on its Hermite curve in a few chords: adaptive steps can be
    // several cells long and bend.
    constexpr int chords = 4;
    for (size_t k = 0; k + 1 < path.size(); ++k) {
        const PathPoint& a = path[k];
        const PathPoint& b = path[k + 1];
        Vec2 c0 = a.x;
        double s0 = a.s;
        for (int m = 1; m <= chords; ++m) {
            const double tau = static_cast<double>(m) / chords;
            const Vec2 c1 = m == chords ? b.x : hermite(a, b, tau);
            const double len = (c1 - c0).norm();
            if (const auto t = boundary.first_crossing(c0, c1)) {
                const Vec2 hit = c0 + *t * (c1 - c0);
                const Vec2 dir = len > 0 ? Vec2((c1 - c0) / len) : a.direction;
                path.resize(k + 1);
                path.push_back({hit, dir, s0 + *t * len});
                return;
            }
            c0 = c1;
            s0 += len;
        }
        // Keep the recorded arc length consistent with the chords measured here.
        path[k + 1].s = path[k].s + (s0 - a.s);
    }
    const PathPoint& e = path.back();
    if (e.direction.isZero()) return;
    const Vec2 far = e.x + reach * e.direction;
    if (const auto t = boundary.first_crossing(e.x, far))
        path.push_back({e.x + *t * (far - e.x), e.direction, e.s + *t * reach});
}

} // namespace bubbles::warp
