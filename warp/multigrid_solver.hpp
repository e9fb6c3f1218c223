#pragma once

#include "potential_solver.hpp"

#include <array>

namespace bubbles::warp {

// Geometric multigrid: full multigrid from cold, then V-cycles, with conjugate gradients
// (the V-cycle as preconditioner) taking over should the cycles stall. The coarse
// grids are not nested in the fine one (field sizes need not be 2^k + 1): each spans R
// with about half the nodes, re-discretises S with its own sub-cell crossings, and is
// reached by bilinear interpolation and its transpose.
class MultigridSolver final : public PotentialSolver {
public:
    SolveStats solve(const Shape& S, const FieldSystem& system, std::vector<double>& u,
                     double tolerance, int max_iterations) override;

    // The 1-D linear interpolation between a coarse and a fine axis; the 2-D transfers are
    // its tensor product, applied one axis at a time.
    struct Axis {
        std::vector<int> cell;      // per fine node: coarse cell index
        std::vector<double> weight; // per fine node: position in that cell, 0..1
        // The transpose, per coarse node c: it gathers from the fine nodes first[c] …
        // first[c] + taps − 1 with these weights (zero where a node does not contribute).
        static constexpr int taps = 6;
        std::vector<int> first;
        std::vector<std::array<double, taps>> taps_weight;
    };
    struct Level {
        GridGeometry grid;
        FieldSystem owned; // coarse levels; level 0 uses the caller's system
        const FieldSystem* system = nullptr;
        std::vector<double> b, e, r;   // residual equation of the V-cycle
        std::vector<double> x;         // full-multigrid solution of this level's own problem
        Axis to_coarse_x, to_coarse_y; // transfer to the next coarser level
        double restrict_scale = 1;
        std::vector<double> half; // fine rows × coarse columns, between the two axes
    };

private:
    void prepare(const Shape& S, const FieldSystem& fine);
    void precondition(const std::vector<double>& r, std::vector<double>& z);
    // sweeps: red–black relaxation sweeps before and after the coarse correction, each level.
    void vcycle(size_t level, int sweeps = 1);
    void restrict_residual(size_t level);
    void prolong_correction(size_t level);
    void full_multigrid(std::vector<double>& u);
    void conjugate_gradients(const FieldSystem& system, std::vector<double>& u, double b_norm,
                             double tolerance, int max_iterations, SolveStats& stats);

    std::vector<Level> levels_;
    std::vector<double> r_, z_, p_, ap_;
};

} // namespace bubbles::warp
