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
    const int step[4] = {1, -1, M, -M};
    const Direction back[4] = {west, east, south, north};
    for (int j = 1; j < N - 1; ++j) {
        for (int i = 1; i < M - 1; ++i) {
            const int k = g.index(i, j);
            if (system.kind(k) != NodeKind::focus) continue;
            double sum = 0, weight = 0;
            for (int d = 0; d < 4; ++d) {
                const int nb = k + step[d];
                if (system.kind(nb) != NodeKind::unknown) continue;
                // The crossing as seen from the outer node, looking back at this one.
                const double theta = system.crossing(nb, back[d]);
                if (theta >= 1) continue;
                const double t = std::max(theta, min_extrapolation_theta);
                sum += theta * (values_[nb] + (V_S - values_[nb]) / t);
                weight += theta;
            }
            if (weight > 0) E[k] = sum / weight;
        }
    }
    nodes_.resize(n);
    for (int j = 0; j < N; ++j) {
        for (int i = 0; i < M; ++i) {
            const int k = g.index(i, j);
            const int ie = std::min(i + 1, M - 1), iw = std::max(i - 1, 0);
            const int jn = std::min(j + 1, N - 1), js = std::max(j - 1, 0);
            nodes_[k] = {E[k], (E[g.index(ie, j)] - E[g.index(iw, j)]) / ((ie - iw) * g.hx),
                         (E[g.index(i, jn)] - E[g.index(i, js)]) / ((jn - js) * g.hy)};
        }
    }
}

} // namespace bubbles::warp
