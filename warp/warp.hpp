// The whole mapping M of paper 4.1: solve the potential field for (S, R), trace every
// warping-grid vertex of R \ S along its field line, and place it by the hyperbolic
// projection of its potential difference (equation 3) or of its distance to S along the
// line (equation 4). Points inside S keep their place. For convex shapes the field lines
// may be replaced by rays through S's centre of mass (the paper's special case).
#pragma once

#include "error.hpp"
#include "field_lines.hpp"
#include "fold_repair.hpp"
#include "potential_field.hpp"
#include "potential_solver.hpp"
#include "shape.hpp"
#include "warp_mesh.hpp"

#include <memory>
#include <string_view>

namespace bubbles::warp {

enum class ContextMode { potential, distance, convex };

std::string_view context_mode_name(ContextMode mode);
std::optional<ContextMode> parse_context_mode(std::string_view name);
std::optional<SolverKind> parse_solver(std::string_view name);

struct WarpParams {
    int field_M = 100, field_N = 75; // potential field nodes
    int grid_W = 40, grid_H = 30;    // warping grid vertices
    ContextMode mode = ContextMode::potential;
    double V_delta = 0.12; // equation 3, in the units of V_S and V_R
    double D_delta = 40;   // equation 4, content pixels
    SolverKind solver = SolverKind::fast;
    // Relative residual the solver stops at, and the tracer; pipeline_defaults() gives the
    // values each solver is meant to run with.
    double tolerance = 1e-6;
    int max_iterations = 100000;
    TraceOptions trace;

    // Checks every number; the error names the parameter.
    std::optional<Error> check() const;
    bool operator==(const WarpParams&) const = default;
};

// The tolerance and tracer that go with a solver: SOR + Euler as in the paper, or
// multigrid + adaptive Runge–Kutta.
WarpParams pipeline_defaults(SolverKind solver, WarpParams base = {});

struct WarpStats {
    double solve_ms = 0; // discretisation, solve, field assembly
    double trace_ms = 0; // every warping-grid vertex
    int iterations = 0;
    double relative_residual = 0;
    bool warm = false; // started from the previous field
    FoldRepair folds;  // the mesh's folds before and after settle_folds
};

struct Warp {
    Shape S;
    WarpMesh mesh;
    std::shared_ptr<const PotentialField> field; // null in convex mode
    WarpStats stats;
};

// Keeps the solvers and the last field, so a small edit is solved warm from the field
// before it.
class Warper {
public:
    Warper();
    ~Warper();
    Result<Warp> compute(const Shape& S, const Rect& R, const WarpParams& params);
    // Forget the last field (the next solve starts cold).
    void reset();

private:
    std::unique_ptr<PotentialSolver> solvers_[2];
    // Kept between computations so that a recomputation allocates nothing.
    FieldSystem system_;
    std::vector<double> u_;
    // Fields handed out in results; one that no result holds any more is refilled.
    std::vector<std::shared_ptr<PotentialField>> fields_;
    std::shared_ptr<PotentialField> last_field_;
    bool have_last_ = false; // last_field_ holds the last solution (for a warm start)
    // Scratch of the tracing pass.
    std::vector<PathPoint> path_;
    std::vector<size_t> batch_vertex_;
    std::vector<Vec2> batch_start_, batch_end_;
    std::vector<double> batch_target_;
    std::vector<double> ring_depth_;
};

// Marks which vertices of a W×H grid over R lie inside S, row by row.
std::vector<uint8_t> vertices_inside(const Shape& S, const Rect& R, int W, int H);

} // namespace bubbles::warp
