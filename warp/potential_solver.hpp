// Solvers for the FieldSystem, behind one interface so the warp can run either:
//   paper — successive over-relaxation with Chebyshev acceleration, as in paper section
//           4.1; kept as the reference and as the benchmark's baseline.
//   fast  — geometric multigrid whose coarse levels re-discretise S (full multigrid from
//           cold, the previous field when warm), backed by multigrid-preconditioned
//           conjugate gradients.
#pragma once

#include "field_system.hpp"

#include <memory>
#include <string_view>

namespace bubbles::warp {

enum class SolverKind { paper, fast };

std::string_view solver_name(SolverKind kind);

struct SolveStats {
    int iterations = 0;
    double relative_residual = 0; // ‖b − A u‖ / ‖b‖
};

class PotentialSolver {
public:
    virtual ~PotentialSolver() = default;
    // u holds the initial guess on entry (any values; those off the unknowns are ignored)
    // and the solution on return, 0 off the unknowns. Stops when the relative residual is
    // at most tolerance or after max_iterations.
    virtual SolveStats solve(const Shape& S, const FieldSystem& system, std::vector<double>& u,
                             double tolerance, int max_iterations) = 0;
};

std::unique_ptr<PotentialSolver> make_solver(SolverKind kind);

double norm2(const std::vector<double>& v);

} // namespace bubbles::warp
