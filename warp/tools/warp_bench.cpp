// warp-bench: timing and accuracy of the warp for the paper's table-1 configurations.
//
// For every field × grid × shape, both solvers, cold and warm (after S moved by one field
// cell): the median solve and trace times, and the largest distance of a warped vertex from
// a reference warp (SOR to a 1e-10 residual, RK4 at 0.02 cells) in field cells, with the
// number of folded triangles.
#include "warp/shape.hpp"
#include "warp/warp.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

using namespace bubbles::warp;

namespace {

struct Row {
    std::string field, grid, shape, solver, start;
    double solve_ms, trace_ms, total_ms, max_err_cells;
    int flipped, iterations;
};

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[v.size() / 2];
}

Warp must(Result<Warp> r) {
    if (!r) {
        std::fprintf(stderr, "warp-bench: %s\n", r.error().message.c_str());
        std::exit(1);
    }
    return std::move(r).value();
}

WarpParams reference_params(WarpParams p) {
    p.solver = SolverKind::paper;
    p.tolerance = 1e-10;
    p.max_iterations = 1000000;
    p.trace.integrator = Integrator::rk4;
    p.trace.step_cells = 0.02;
    p.trace.max_steps = 1000000;
    return p;
}

double max_error_cells(const WarpMesh& a, const WarpMesh& ref, const GridGeometry& g) {
    double worst = 0;
    for (size_t k = 0; k < a.warped().size(); ++k) {
        const Vec2 d = a.warped()[k] - ref.warped()[k];
        worst = std::max(worst, std::hypot(d.x() / g.hx, d.y() / g.hy));
    }
    return worst;
}

} // namespace

int main(int argc, char** argv) {
    bool json = false, quick = false;
    for (int k = 1; k < argc; ++k) {
        if (!std::strcmp(argv[k], "--json"))
            json = true;
        else if (!std::strcmp(argv[k], "--quick"))
            quick = true;
        else if (!std::strcmp(argv[k], "--help")) {
            std::puts("usage: warp-bench [--json] [--quick]\n"
                      "  Times both warp solvers on the paper's table-1 configurations.\n"
                      "  --quick  one configuration, few repetitions (a smoke run)");
            return 0;
        } else {
            std::fprintf(stderr, "warp-bench: unknown option '%s'\n", argv[k]);
            return 2;
        }
    }
    const std::vector<std::pair<int, int>> fields =
        quick ? std::vector<std::pair<int, int>>{{100, 75}}
              : std::vector<std::pair<int, int>>{{80, 60}, {100, 75}, {120, 90}, {160, 120}};
    const std::vector<std::pair<int, int>> grids =
        quick ? std::vector<std::pair<int, int>>{{40, 30}}
              : std::vector<std::pair<int, int>>{{20, 15}, {40, 30}, {60, 45}};
    const std::vector<std::string> shapes = {"blob", "kidney", "star"};
    const Rect R = Rect::from_size(800, 600);
    // The paper's solver runs on turns 0, 8, …, 40: six repetitions to the fast one's 41.
    const int fast_reps = quick ? 5 : 41, paper_every = quick ? fast_reps : 8;

    std::vector<Row> rows;
    for (const auto& [M, N] : fields) {
        for (const auto& [W, H] : grids) {
            for (const std::string& name : shapes) {
                const Shape S = demo_shape(name, R);
                WarpParams base;
                base.field_M = M;
                base.field_N = N;
                base.grid_W = W;
                base.grid_H = H;
                const GridGeometry g(M, N, R);
                const Shape moved = S.translated({g.hx, 0});
                Warper ref_warper;
                const Warp ref_cold = must(ref_warper.compute(S, R, reference_params(base)));
                ref_warper.reset();
                const Warp ref_warm = must(ref_warper.compute(moved, R, reference_params(base)));
                // The four cases take turns, so that the machine's drift over a run
                // (which on a shared two-core machine is larger than the margins measured
                // here) weighs on both solvers alike; the paper's solver, being slower,
                // runs on every paper_every-th turn.
                struct Case {
                    SolverKind kind;
                    const char* start;
                    WarpParams params;
                    std::unique_ptr<Warper> warper; // a Warper does not move
                    std::vector<double> solve, trace, total;
                    std::optional<Warp> last;
                };
                std::vector<Case> cases;
                for (SolverKind kind : {SolverKind::paper, SolverKind::fast})
                    for (const char* start : {"cold", "warm"})
                        cases.push_back({kind,
                                         start,
                                         pipeline_defaults(kind, base),
                                         std::make_unique<Warper>(),
                                         {},
                                         {},
                                         {},
                                         {}});
                for (int r = 0; r < fast_reps; ++r) {
                    for (Case& c : cases) {
                        if (c.kind == SolverKind::paper && r % paper_every != 0) continue;
                        const bool warm = !std::strcmp(c.start, "warm");
                        c.warper->reset();
                        if (warm) must(c.warper->compute(S, R, c.params));
                        c.last.emplace(must(c.warper->compute(warm ? moved : S, R, c.params)));
                        c.solve.push_back(c.last->stats.solve_ms);
                        c.trace.push_back(c.last->stats.trace_ms);
                        c.total.push_back(c.last->stats.solve_ms + c.last->stats.trace_ms);
                    }
                }
                for (const Case& c : cases) {
                    const Warp& ref = !std::strcmp(c.start, "warm") ? ref_warm : ref_cold;
                    rows.push_back({std::to_string(M) + "x" + std::to_string(N),
                                    std::to_string(W) + "x" + std::to_string(H), name,
                                    std::string(solver_name(c.kind)), c.start, median(c.solve),
                                    median(c.trace), median(c.total),
                                    max_error_cells(c.last->mesh, ref.mesh, g),
                                    c.last->mesh.flipped_triangles(), c.last->stats.iterations});
                }
            }
        }
    }

    if (json) {
        nlohmann::ordered_json out = nlohmann::ordered_json::array();
        for (const Row& r : rows) {
            out.push_back({{"field", r.field},
                           {"grid", r.grid},
                           {"shape", r.shape},
                           {"solver", r.solver},
                           {"start", r.start},
                           {"solve_ms", r.solve_ms},
                           {"trace_ms", r.trace_ms},
                           {"total_ms", r.total_ms},
                           {"max_err_cells", r.max_err_cells},
                           {"flipped", r.flipped},
                           {"iterations", r.iterations}});
        }
        std::cout << out.dump(1) << "\n";
        return 0;
    }
    std::printf("%-8s %-6s %-7s %-6s %-5s %9s %9s %9s %8s %4s %5s\n", "field", "grid", "shape",
                "solver", "start", "solve_ms", "trace_ms", "total_ms", "err", "flip", "iters");
    for (const Row& r : rows)
        std::printf("%-8s %-6s %-7s %-6s %-5s %9.3f %9.3f %9.3f %8.4f %4d %5d\n", r.field.c_str(),
                    r.grid.c_str(), r.shape.c_str(), r.solver.c_str(), r.start.c_str(), r.solve_ms,
                    r.trace_ms, r.total_ms, r.max_err_cells, r.flipped, r.iterations);
    return 0;
}
