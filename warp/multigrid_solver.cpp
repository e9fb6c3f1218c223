#include "multigrid_solver.hpp"

#include "sor_solver.hpp"

#include <algorithm>
#include <cmath>

namespace bubbles::warp {

namespace {

constexpr int coarsest_nodes = 5;
constexpr int coarsest_sweeps = 12;
constexpr double warm_enough = 2e-5;
// Relaxation sweeps before and after the coarse correction in the V-cycles of full
// multigrid. Full multigrid with V(1,1) cycles left its error mostly in smooth modes, which
// the residual underweights, and needed one more V-cycle after it; V(2,2) cycles cost less
// than that cycle and land closer to the reference (warp-bench: largest error 0.0111 field
// cells instead of 0.0113, at 10–15 % less solve time).
constexpr int full_multigrid_sweeps = 2;

MultigridSolver::Axis make_axis(int fine_n, double fine_h, int coarse_n, double coarse_h) {
    MultigridSolver::Axis a;
    a.cell.resize(fine_n);
    a.weight.resize(fine_n);
    for (int i = 0; i < fine_n; ++i) {
        const double t = i * fine_h / coarse_h;
        const int c = std::clamp(static_cast<int>(std::floor(t)), 0, coarse_n - 2);
        a.cell[i] = c;
        a.weight[i] = std::clamp(t - c, 0.0, 1.0);
    }
    // The fine nodes feeding coarse node c lie in its two cells, so they are consecutive;
    // at a ratio of about 2 there are at most 5 of them.
    a.first.assign(static_cast<size_t>(coarse_n), fine_n);
    a.taps_weight.assign(static_cast<size_t>(coarse_n), {});
    for (int i = 0; i < fine_n; ++i) {
        a.first[a.cell[i]] = std::min(a.first[a.cell[i]], i);
        a.first[a.cell[i] + 1] = std::min(a.first[a.cell[i] + 1], i);
    }
    for (int c = 0; c < coarse_n; ++c)
        a.first[c] = std::clamp(a.first[c], 0, std::max(0, fine_n - MultigridSolver::Axis::taps));
    for (int i = 0; i < fine_n; ++i) {
        const int c = a.cell[i];
        a.taps_weight[c][std::clamp(i - a.first[c], 0, MultigridSolver::Axis::taps - 1)] +=
            1 - a.weight[i];
        a.taps_weight[c + 1][std::clamp(i - a.first[c + 1], 0, MultigridSolver::Axis::taps - 1)] +=
            a.weight[i];
    }
    return a;
}

double dot(const std::vector<double>& a, const std::vector<double>& b) {
    double s = 0;
    for (size_t k = 0; k < a.size(); ++k) s += a[k] * b[k];
    return s;
}

} // namespace

std::string_view solver_name(SolverKind kind) {
    return kind == SolverKind::paper ? "paper" : "fast";
}

double norm2(const std::vector<double>& v) {
    return std::sqrt(dot(v, v));
}

std::unique_ptr<PotentialSolver> make_solver(SolverKind kind) {
    if (kind == SolverKind::paper) return std::make_unique<SorSolver>();
    return std::make_unique<MultigridSolver>();
}

void MultigridSolver::prepare(const Shape& S, const FieldSystem& fine) {
    const GridGeometry& g0 = fine.grid();
    const bool same = !levels_.empty() && levels_[0].grid.M == g0.M && levels_[0].grid.N == g0.N &&
                      levels_[0].grid.R.x0 == g0.R.x0 && levels_[0].grid.R.y0 == g0.R.y0 &&
                      levels_[0].grid.R.x1 == g0.R.x1 && levels_[0].grid.R.y1 == g0.R.y1;
    if (!same) {
        levels_.clear();
        GridGeometry g = g0;
        while (true) {
            Level level;
            level.grid = g;
            level.b.assign(g.size(), 0);
            level.e.assign(g.size(), 0);
            level.r.assign(g.size(), 0);
            level.x.assign(g.size(), 0);
            levels_.push_back(std::move(level));
            if (g.M <= coarsest_nodes || g.N <= coarsest_nodes) break;
            g = GridGeometry((g.M + 1) / 2, (g.N + 1) / 2, g.R);
        }
        for (size_t l = 0; l + 1 < levels_.size(); ++l) {
            const GridGeometry& f = levels_[l].grid;
            const GridGeometry& c = levels_[l + 1].grid;
            levels_[l].to_coarse_x = make_axis(f.M, f.hx, c.M, c.hx);
            levels_[l].to_coarse_y = make_axis(f.N, f.hy, c.N, c.hy);
            levels_[l].restrict_scale = (f.hx * f.hy) / (c.hx * c.hy);
            levels_[l].half.assign(static_cast<size_t>(f.N) * c.M, 0);
        }
        const size_t n = g0.size();
        r_.assign(n, 0);
        z_.assign(n, 0);
        p_.assign(n, 0);
        ap_.assign(n, 0);
    }
    levels_[0].system = &fine;
    for (size_t l = 1; l < levels_.size(); ++l) {
        levels_[l].owned.rebuild(S, levels_[l].grid);
        levels_[l].system = &levels_[l].owned;
    }
}

// r_c = scale · Pᵀ r_f, along x into fine rows × coarse columns, then along y.
void MultigridSolver::restrict_residual(size_t l) {
    Level& f = levels_[l];
    Level& c = levels_[l + 1];
    const int Mf = f.grid.M, Nf = f.grid.N, Mc = c.grid.M, Nc = c.grid.N;
    const Axis& ax = f.to_coarse_x;
    const Axis& ay = f.to_coarse_y;
    for (int j = 0; j < Nf; ++j) {
        const double* rf = &f.r[static_cast<size_t>(j) * Mf];
        double* h = &f.half[static_cast<size_t>(j) * Mc];
        for (int ci = 0; ci < Mc; ++ci) {
            const double* r = rf + ax.first[ci];
            const auto& w = ax.taps_weight[ci];
            h[ci] = (w[0] * r[0] + w[1] * r[1]) + (w[2] * r[2] + w[3] * r[3]) +
                    (w[4] * r[4] + w[5] * r[5]);
        }
    }
    for (int cj = 0; cj < Nc; ++cj) {
        double* out = &c.b[static_cast<size_t>(cj) * Mc];
        std::fill(out, out + Mc, 0.0);
        for (int t = 0; t < Axis::taps; ++t) {
            const double w = ay.taps_weight[cj][t] * f.restrict_scale;
            if (w == 0) continue;
            const double* h = &f.half[static_cast<size_t>(ay.first[cj] + t) * Mc];
            for (int ci = 0; ci < Mc; ++ci) out[ci] += w * h[ci];
        }
    }
    c.system->mask(c.b.data());
}

// e_f += P e_c on the unknowns: along y into fine rows × coarse columns, then along x.
void MultigridSolver::prolong_correction(size_t l) {
    Level& f = levels_[l];
    const Level& c = levels_[l + 1];
    const int Mf = f.grid.M, Nf = f.grid.N, Mc = c.grid.M;
    const Axis& ax = f.to_coarse_x;
    const Axis& ay = f.to_coarse_y;
    const auto& kinds = f.system->kinds();
    for (int j = 1; j < Nf - 1; ++j) {
        const double ty = ay.weight[j];
        const double* row0 = &c.e[static_cast<size_t>(ay.cell[j]) * Mc];
        const double* row1 = row0 + Mc;
        double* h = &f.half[static_cast<size_t>(j) * Mc];
        for (int ci = 0; ci < Mc; ++ci) h[ci] = (1 - ty) * row0[ci] + ty * row1[ci];
        double* e = &f.e[static_cast<size_t>(j) * Mf];
        const NodeKind* k = &kinds[static_cast<size_t>(j) * Mf];
        for (int i = 1; i < Mf - 1; ++i) {
            const double tx = ax.weight[i];
            const double v = (1 - tx) * h[ax.cell[i]] + tx * h[ax.cell[i] + 1];
            e[i] += k[i] == NodeKind::unknown ? v : 0.0;
        }
    }
}

// Full multigrid for a cold start: solve the coarsest problem, then on each finer level
// start from the interpolated coarser solution and improve it with one V(2,2) cycle. Each
// level is the same continuous problem, so this lands near discretisation accuracy for
// about the cost of two V-cycles.
void MultigridSolver::full_multigrid(std::vector<double>& u) {
    const size_t last = levels_.size() - 1;
    for (size_t l = last + 1; l-- > 0;) {
        Level& level = levels_[l];
        const FieldSystem& sys = *level.system;
        const std::vector<double>& b = sys.rhs();
        if (l == last) {
            std::fill(level.x.begin(), level.x.end(), 0.0);
            for (int k = 0; k < coarsest_sweeps; ++k) {
                sys.relax_colour(level.x.data(), b.data(), 0);
                sys.relax_colour(level.x.data(), b.data(), 1);
            }
            continue;
        }
        // Interpolate the coarse potential V (not u, which is 0 inside S) and keep the unknowns.
        Level& coarse = levels_[l + 1];
        const auto& ck = coarse.system->kinds();
        for (size_t k = 0; k < coarse.x.size(); ++k)
            coarse.r[k] = ck[k] == NodeKind::focus    ? V_S
                          : ck[k] == NodeKind::border ? V_R
                                                      : coarse.x[k];
        const int Mf = level.grid.M, Nf = level.grid.N, Mc = coarse.grid.M;
        const auto& fk = sys.kinds();
        for (int j = 0; j < Nf; ++j) {
            const int cj = level.to_coarse_y.cell[j];
            const double ty = level.to_coarse_y.weight[j];
            for (int i = 0; i < Mf; ++i) {
                const int n = j * Mf + i;
                if (fk[n] != NodeKind::unknown) {
                    level.x[n] = 0;
                    continue;
                }
                const int ci = level.to_coarse_x.cell[i];
                const double tx = level.to_coarse_x.weight[i];
                const double* row0 = &coarse.r[cj * Mc + ci];
                const double* row1 = row0 + Mc;
                level.x[n] = (1 - ty) * ((1 - tx) * row0[0] + tx * row0[1]) +
                             ty * ((1 - tx) * row1[0] + tx * row1[1]);
            }
        }
        sys.residual(level.x.data(), b.data(), level.b.data());
        std::fill(level.e.begin(), level.e.end(), 0.0);
        vcycle(l, full_multigrid_sweeps);
        for (size_t k = 0; k < level.x.size(); ++k) level.x[k] += level.e[k];
    }
    u = levels_[0].x;
}

void MultigridSolver::vcycle(size_t l, int sweeps) {
    Level& level = levels_[l];
    const FieldSystem& sys = *level.system;
    if (l + 1 == levels_.size()) {
        for (int k = 0; k < coarsest_sweeps; ++k) {
            sys.relax_colour(level.e.data(), level.b.data(), 0);
            sys.relax_colour(level.e.data(), level.b.data(), 1);
            sys.relax_colour(level.e.data(), level.b.data(), 1);
            sys.relax_colour(level.e.data(), level.b.data(), 0);
        }
        return;
    }
    for (int k = 0; k < sweeps; ++k) {
        sys.relax_colour(level.e.data(), level.b.data(), 0);
        sys.relax_colour(level.e.data(), level.b.data(), 1);
    }
    sys.residual(level.e.data(), level.b.data(), level.r.data());
    restrict_residual(l);
    std::fill(levels_[l + 1].e.begin(), levels_[l + 1].e.end(), 0.0);
    vcycle(l + 1, sweeps);
    prolong_correction(l);
    for (int k = 0; k < sweeps; ++k) {
        sys.relax_colour(level.e.data(), level.b.data(), 1);
        sys.relax_colour(level.e.data(), level.b.data(), 0);
    }
}

void MultigridSolver::precondition(const std::vector<double>& r, std::vector<double>& z) {
    Level& top = levels_[0];
    top.b = r;
    std::fill(top.e.begin(), top.e.end(), 0.0);
    vcycle(0);
    z = top.e;
}

SolveStats MultigridSolver::solve(const Shape& S, const FieldSystem& system, std::vector<double>& u,
                                  double tolerance, int max_iterations) {
    prepare(S, system);
    system.mask(u.data());
    const std::vector<double>& b = system.rhs();
    const double b_norm = std::max(norm2(b), 1e-300);
    SolveStats stats;
    stats.relative_residual = system.residual_norm(u.data(), b.data(), r_.data()) / b_norm;
    // A previous field is a good start only after a small edit; after a larger one (or from
    // nothing) full multigrid gets closer, for about the cost of two V-cycles.
    if (stats.relative_residual > warm_enough) {
        full_multigrid(u);
        stats.relative_residual = system.residual_norm(u.data(), b.data(), r_.data()) / b_norm;
    }
    // Plain V-cycles on the residual equation, while the residual is above the tolerance
    // (after full multigrid it usually is not). Should a cycle cut the residual by less
    // than this, conjugate gradients with the same cycle as preconditioner take over (they
    // cannot stall on a mode the cycle handles badly).
    constexpr double stall = 0.3;
    while (stats.relative_residual > tolerance && stats.iterations < max_iterations) {
        precondition(r_, z_);
        for (size_t k = 0; k < u.size(); ++k) u[k] += z_[k];
        const double before = stats.relative_residual;
        stats.relative_residual = system.residual_norm(u.data(), b.data(), r_.data()) / b_norm;
        ++stats.iterations;
        if (stats.relative_residual > stall * before) {
            conjugate_gradients(system, u, b_norm, tolerance, max_iterations, stats);
            break;
        }
    }
    return stats;
}

void MultigridSolver::conjugate_gradients(const FieldSystem& system, std::vector<double>& u,
                                          double b_norm, double tolerance, int max_iterations,
                                          SolveStats& stats) {
    precondition(r_, z_);
    p_ = z_;
    double rz = dot(r_, z_);
    while (stats.relative_residual > tolerance && stats.iterations < max_iterations) {
        system.apply(p_.data(), ap_.data());
        const double pap = dot(p_, ap_);
        if (!(pap > 0)) break; // the residual is already at rounding level
        const double alpha = rz / pap;
        for (size_t k = 0; k < u.size(); ++k) {
            u[k] += alpha * p_[k];
            r_[k] -= alpha * ap_[k];
        }
        ++stats.iterations;
        stats.relative_residual = norm2(r_) / b_norm;
        if (stats.relative_residual <= tolerance) break;
        precondition(r_, z_);
        const double rz_next = dot(r_, z_);
        const double beta = rz_next / rz;
        rz = rz_next;
        for (size_t k = 0; k < u.size(); ++k) p_[k] = z_[k] + beta * p_[k];
    }
}

} // namespace bubbles::warp
