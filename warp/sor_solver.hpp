#pragma once

#include "potential_solver.hpp"

namespace bubbles::warp {

class SorSolver final : public PotentialSolver {
public:
    SolveStats solve(const Shape& S, const FieldSystem& system, std::vector<double>& u,
                     double tolerance, int max_iterations) override;
};

} // namespace bubbles::warp
