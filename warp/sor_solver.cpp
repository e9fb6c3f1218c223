// Successive over-relaxation with Chebyshev acceleration (odd–even ordering), the solver
// the paper names; the schedule for ω follows the classic Numerical Recipes formulation.
#include "sor_solver.hpp"

#include <cmath>
#include <numbers>

namespace bubbles::warp {

SolveStats SorSolver::solve(const Shape&, const FieldSystem& system, std::vector<double>& u,
                            double tolerance, int max_iterations) {
    const GridGeometry& g = system.grid();
    system.mask(u.data());
    const std::vector<double>& b = system.rhs();
    const double b_norm = std::max(norm2(b), 1e-300);
    // Spectral radius of the Jacobi iteration on the rectangle.
    const double a = g.hy * g.hy, c = g.hx * g.hx;
    const double rho_jacobi =
        (a * std::cos(std::numbers::pi / (g.M - 1)) + c * std::cos(std::numbers::pi / (g.N - 1))) /
        (a + c);
    const double rho2 = rho_jacobi * rho_jacobi;
    std::vector<double> r(u.size());
    SolveStats stats;
    double omega = 1.0;
    const int check_every = 8;
    for (int it = 1; it <= max_iterations; ++it) {
        for (int colour = 0; colour < 2; ++colour) {
            system.relax_colour(u.data(), b.data(), colour, omega);
            omega = (it == 1 && colour == 0) ? 1 / (1 - rho2 / 2) : 1 / (1 - rho2 * omega / 4);
        }
        stats.iterations = it;
        if (it % check_every == 0 || it == max_iterations) {
            stats.relative_residual = system.residual_norm(u.data(), b.data(), r.data()) / b_norm;
            if (stats.relative_residual <= tolerance) break;
        }
    }
    return stats;
}

} // namespace bubbles::warp
