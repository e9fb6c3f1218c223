#include "potential_field.hpp"

namespace bubbles::warp {

namespace {
// Extrapolating over a crossing very close to the outer node amplifies the solution's error
// by 1/θ; below this the crossing counts as this far.
constexpr double min_extrapolation_theta = 0.1;
} // namespace

void PotentialField::assign(const FieldSystem& system, const std::vector<double>& u) {
    grid_ = system.grid();
    inv_hx_ = 1 / grid_.hx;
    inv_hy_ = 1 / grid_.hy;
    const GridGeometry& g = grid_;
    const int M = g.M, N = g.N;
    const size_t n = g.size();
    values_.resize(n);
    for (size_t k = 0; k < n; ++k) {
        switch (system.kind(static_cast<int>(k))) {
        case NodeKind::unknown:
            values_[k] = std::isfinite(u[k]) ? std::clamp(u[k], V_R, V_S) : V_R;
            break;
        case NodeKind::focus:
            values_[k] = V_S;
            break;
        case NodeKind::border:
            values_[k] = V_R;
            break;
        }
    }
    extended_ = values_;
    std::vector<double>& E = extended_;
    // Each cut link from an outer node into S extrapolates that node's value through the
    // crossing to the inner node; an inner node with several takes their θ-weighted mean
    // (a crossing right next to the outer node extrapolates least reliably).
    ghost_sum_.resize(n, 0.0);
    ghost_weight_.resize(n, 0.0);
    const int step[4] = {1, -1, M, -M};
    for (const FieldSystem::Cut& c : system.cuts()) {
        const int inner = c.node + step[c.direction];
        if (system.kind(c.node) != NodeKind::unknown || system.kind(inner) != NodeKind::focus)
            continue;
        const double t = std::max(c.theta, min_extrapolation_theta);
        ghost_sum_[inner] += c.theta * (values_[c.node] + (V_S - values_[c.node]) / t);
        ghost_weight_[inner] += c.theta;
    }
    // First layer: the inner ends of the cuts (marked with weight −1 once done).
    ghosts_.clear();
    for (const FieldSystem::Cut& c : system.cuts()) {
        const int inner = c.node + step[c.direction];
        if (!(ghost_weight_[inner] > 0)) continue;
        E[inner] = ghost_sum_[inner] / ghost_weight_[inner];
        ghost_sum_[inner] = 0;
        ghost_weight_[inner] = -1;
        ghosts_.push_back(inner);
    }
    // Second layer: nodes of S next to a first-layer ghost continue its trend one more
    // cell. Without them a cut cell would mix extrapolated values with plain V_S at the
    // node diagonal to its outer one, and the interpolant would reach V_S well inside S.
    second_.clear();
    for (const int gnode : ghosts_) {
        for (int d = 0; d < 4; ++d) {
            const int nb = gnode + step[d];
            if (system.kind(nb) != NodeKind::focus || ghost_weight_[nb] < 0) continue;
            if (ghost_weight_[nb] == 0) second_.push_back(nb);
            ghost_sum_[nb] += 2 * E[gnode] - E[gnode - step[d]];
            ghost_weight_[nb] += 1;
        }
    }
    for (const int nb : second_) E[nb] = std::max(V_S, ghost_sum_[nb] / ghost_weight_[nb]);
    // The scratch stays all zero between uses.
    for (const int nb : second_) ghost_sum_[nb] = ghost_weight_[nb] = 0;
    for (const int gnode : ghosts_) ghost_weight_[gnode] = 0;
    // Central differences inside, one-sided on ∂R.
    nodes_.resize(n);
    const double ix2 = 1 / (2 * g.hx), iy2 = 1 / (2 * g.hy), ix = 1 / g.hx, iy = 1 / g.hy;
    for (int j = 0; j < N; ++j) {
        const double* e = &E[static_cast<size_t>(j) * M];
        const double* up = j + 1 < N ? e + M : e;
        const double* down = j > 0 ? e - M : e;
        const double sy = (j + 1 < N && j > 0) ? iy2 : iy;
        Node* out = &nodes_[static_cast<size_t>(j) * M];
        out[0] = {e[0], (e[1] - e[0]) * ix, (up[0] - down[0]) * sy};
        for (int i = 1; i < M - 1; ++i)
            out[i] = {e[i], (e[i + 1] - e[i - 1]) * ix2, (up[i] - down[i]) * sy};
        out[M - 1] = {e[M - 1], (e[M - 1] - e[M - 2]) * ix, (up[M - 1] - down[M - 1]) * sy};
    }
}

} // namespace bubbles::warp
