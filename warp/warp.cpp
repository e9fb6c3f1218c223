#include "warp.hpp"

#include "context_projection.hpp"
#include "fold_repair.hpp"

#include <chrono>
#include <cmath>

namespace bubbles::warp {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

Error bad(const std::string& message) {
    return Error{ErrorCode::bad_parameter, message};
}

constexpr int max_field_nodes = 2048;
constexpr int max_grid_vertices = 1024;

// The paper's special case for convex S: move P along the ray from the centre of mass c,
// measuring its distance to ∂S along that ray. For shapes that are not star-shaped around c
// the outermost crossing is used, so the result stays continuous.
Vec2 convex_warp(const Shape& S, const Vec2& c, const Vec2& P, double D_delta, double& depth) {
    depth = 0;
    const Polygon& pts = S.points();
    const Vec2 d = P - c;
    double t_best = -1;
    for (size_t k = 0; k < pts.size(); ++k) {
        const Vec2& a = pts[k];
        const Vec2 e = pts[(k + 1) % pts.size()] - a;
        const double denom = cross(d, e);
        if (std::abs(denom) < 1e-15) continue;
        const double t = cross(a - c, e) / denom; // along c → P
        const double u = cross(a - c, d) / denom; // along the edge
        if (t >= 0 && t <= 1 && u >= 0 && u <= 1) t_best = std::max(t_best, t);
    }
    if (t_best < 0) return P;
    const Vec2 B = c + t_best * d;
    const double D_PS = (P - B).norm();
    if (!(D_PS > 0)) return P;
    depth = project_distance(D_PS, D_delta);
    return B + (P - B) * (depth / D_PS);
}

} // namespace

std::string_view context_mode_name(ContextMode mode) {
    switch (mode) {
    case ContextMode::potential:
        return "potential";
    case ContextMode::distance:
        return "distance";
    case ContextMode::convex:
        return "convex";
    }
    return "potential";
}

std::optional<ContextMode> parse_context_mode(std::string_view name) {
    if (name == "potential") return ContextMode::potential;
    if (name == "distance") return ContextMode::distance;
    if (name == "convex") return ContextMode::convex;
    return std::nullopt;
}

std::optional<SolverKind> parse_solver(std::string_view name) {
    if (name == "paper") return SolverKind::paper;
    if (name == "fast") return SolverKind::fast;
    return std::nullopt;
}

std::optional<Error> WarpParams::check() const {
    if (field_M < 5 || field_N < 5 || field_M > max_field_nodes || field_N > max_field_nodes)
        return bad("field must be between 5x5 and " + std::to_string(max_field_nodes) + "x" +
                   std::to_string(max_field_nodes) + " nodes");
    if (grid_W < 2 || grid_H < 2 || grid_W > max_grid_vertices || grid_H > max_grid_vertices)
        return bad("grid must be between 2x2 and " + std::to_string(max_grid_vertices) + "x" +
                   std::to_string(max_grid_vertices) + " vertices");
    if (!std::isfinite(V_delta) || !(V_delta > 0)) return bad("vdelta must be a finite number > 0");
    if (!std::isfinite(D_delta) || !(D_delta > 0)) return bad("ddelta must be a finite number > 0");
    if (!std::isfinite(tolerance) || !(tolerance > 0)) return bad("tolerance must be > 0");
    if (max_iterations < 1) return bad("max_iterations must be >= 1");
    if (!(trace.step_cells > 0) || !(trace.tolerance_cells > 0) || !(trace.max_step_cells > 0) ||
        !std::isfinite(trace.step_cells + trace.tolerance_cells + trace.max_step_cells) ||
        trace.max_steps < 1)
        return bad("trace options must be finite and > 0");
    return std::nullopt;
}

WarpParams pipeline_defaults(SolverKind solver, WarpParams base) {
    base.solver = solver;
    if (solver == SolverKind::paper) {
        base.tolerance = 1e-6;
        base.trace.integrator = Integrator::euler;
        base.trace.step_cells = 0.25;
    } else {
        base.tolerance = 3e-5;
        base.trace.integrator = Integrator::adaptive;
    }
    return base;
}

std::vector<uint8_t> vertices_inside(const Shape& S, const Rect& R, int W, int H) {
    std::vector<uint8_t> inside(static_cast<size_t>(W) * H, 0);
    ScanlineCrossings rows;
    rows.compute(S.points(), ScanlineCrossings::Axis::rows, R.y0, R.height() / (H - 1), H);
    for (int j = 0; j < H; ++j) {
        const double* xs = rows.begin(j);
        const size_t count = rows.size(j);
        size_t next = 0;
        for (int i = 0; i < W; ++i) {
            const double x = R.x0 + R.width() * i / (W - 1);
            while (next < count && xs[next] <= x) ++next;
            inside[static_cast<size_t>(j) * W + i] = next % 2;
        }
    }
    return inside;
}

Warper::Warper() {
    solvers_[0] = make_solver(SolverKind::paper);
    solvers_[1] = make_solver(SolverKind::fast);
}

Warper::~Warper() = default;

void Warper::reset() {
    have_last_ = false;
}

Result<Warp> Warper::compute(const Shape& S, const Rect& R, const WarpParams& params) {
    if (auto err = params.check()) return *err;
    if (auto err = check_inside(S, R)) return *err;

    Warp out{S, {}, nullptr, {}};
    const int W = params.grid_W, H = params.grid_H;
    const bool use_field = params.mode != ContextMode::convex;

    auto t0 = Clock::now();
    if (use_field) {
        const GridGeometry grid(params.field_M, params.field_N, R);
        system_.rebuild(S, grid);
        const GridGeometry& last = last_field_ ? last_field_->grid() : grid;
        const bool warm = have_last_ && last_field_ && last.M == grid.M && last.N == grid.N &&
                          last.R.x0 == R.x0 && last.R.y0 == R.y0 && last.R.x1 == R.x1 &&
                          last.R.y1 == R.y1;
        if (warm)
            u_ = last_field_->values();
        else
            u_.assign(grid.size(), 0.0);
        PotentialSolver& solver = *solvers_[params.solver == SolverKind::paper ? 0 : 1];
        const SolveStats st = solver.solve(S, system_, u_, params.tolerance, params.max_iterations);
        // A field still held by an earlier result is left alone; the others are reused
        // (held here, and perhaps as last_field_, they have a use count of at most 2).
        std::shared_ptr<PotentialField> field;
        for (auto& f : fields_) {
            if (f.use_count() <= (f == last_field_ ? 2 : 1)) {
                field = f;
                break;
            }
        }
        if (!field) {
            field = std::make_shared<PotentialField>();
            if (fields_.size() < 4) fields_.push_back(field);
        }
        field->assign(system_, u_);
        last_field_ = field;
        have_last_ = true;
        out.field = field;
        out.stats.iterations = st.iterations;
        out.stats.relative_residual = st.relative_residual;
        out.stats.warm = warm;
    }
    out.stats.solve_ms = ms_since(t0);

    t0 = Clock::now();
    const std::vector<uint8_t> inside = vertices_inside(S, R, W, H);
    std::vector<Vec2> warped(static_cast<size_t>(W) * H);
    // Convex mode: each vertex's distance from S along its ray (equation 4).
    std::vector<double>& ring_depth = ring_depth_;
    ring_depth.assign(warped.size(), 0.0);
    const Vec2 centre = S.centroid();
    std::optional<FieldLineTracer> tracer;
    if (use_field) tracer.emplace(*out.field, params.trace);
    std::optional<BoundaryLocator> boundary; // distance mode ends its lines on ∂S itself
    if (params.mode == ContextMode::distance) boundary.emplace(S.points());
    const double reach =
        3 * std::max(R.width() / (params.field_M - 1), R.height() / (params.field_N - 1));
    std::vector<PathPoint>& path = path_;
    // Potential mode traces every line in one batch (see FieldLineTracer); these collect it.
    std::vector<size_t>& batch_vertex = batch_vertex_;
    std::vector<Vec2>& batch_start = batch_start_;
    std::vector<Vec2>& batch_end = batch_end_;
    std::vector<double>& batch_target = batch_target_;
    batch_vertex.clear();
    batch_start.clear();
    batch_target.clear();
    for (int j = 0; j < H; ++j) {
        for (int i = 0; i < W; ++i) {
            const size_t k = static_cast<size_t>(j) * W + i;
            const Vec2 P(R.x0 + R.width() * i / (W - 1), R.y0 + R.height() * j / (H - 1));
            Vec2 Q = P;
            if (!inside[k]) {
                switch (params.mode) {
                case ContextMode::potential: {
                    const double V_P = out.field->potential(P);
                    const double V_M = project_potential(V_S, V_P, params.V_delta);
                    if (V_M > V_P) {
                        batch_vertex.push_back(k);
                        batch_start.push_back(P);
                        batch_target.push_back(V_M);
                    }
                    break;
                }
                case ContextMode::distance: {
                    tracer->to_focus(P, path);
                    FieldLineTracer::end_on_boundary(path, *boundary, reach);
                    const double D_PS = path.back().s;
                    const double D_M = project_distance(D_PS, params.D_delta);
                    Q = FieldLineTracer::point_at(path, D_PS - D_M);
                    break;
                }
                case ContextMode::convex:
                    Q = convex_warp(S, centre, P, params.D_delta, ring_depth[k]);
                    break;
                }
            }
            warped[k] = is_finite(Q) ? R.clamp(Q) : P;
        }
    }
    if (!batch_vertex.empty()) {
        batch_end.resize(batch_vertex.size());
        tracer->to_potential(batch_start, batch_target, batch_end);
        for (size_t b = 0; b < batch_vertex.size(); ++b) {
            const Vec2& Q = batch_end[b];
            if (is_finite(Q)) warped[batch_vertex[b]] = R.clamp(Q);
        }
    }
    // Vertices slide along their field lines (in convex mode, their rays), a tenth of a
    // grid cell at most, never into S nor beyond the ring's outer limit (V_S − V_Δ, or D_Δ
    // from S); those in S stay.
    const double max_move = 0.1 * std::min(R.width() / (W - 1), R.height() / (H - 1));
    out.stats.folds = settle_folds(W, H, R, warped, [&](size_t k) {
        Slide s;
        if (inside[k]) return s;
        const Vec2& Q = warped[k];
        const double from_S = distance_to_boundary(S.points(), Q);
        s.inwards = std::min(max_move, 0.5 * from_S);
        if (!use_field) {
            s.towards_focus = centre - Q;
            s.outwards = std::min(max_move, params.D_delta - ring_depth[k]);
            return s;
        }
        const FieldSample f = out.field->sample(Q);
        s.towards_focus = f.gradient;
        if (params.mode == ContextMode::distance) {
            // The ring's width as it shows: D_Δ from S.
            s.outwards = std::clamp(params.D_delta - from_S, 0.0, max_move);
        } else {
            // Equation 3 keeps every point above V_S − V_Δ.
            const double slope = f.gradient.norm();
            const double room = f.V - (V_S - params.V_delta);
            s.outwards = slope > 0 ? std::min(max_move, room / slope) : 0.0;
        }
        return s;
    });
    out.mesh = WarpMesh(W, H, R, std::move(warped));
    out.stats.trace_ms = ms_since(t0);
    return out;
}

} // namespace bubbles::warp
