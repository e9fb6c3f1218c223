// A solved potential field V over R, with the continuous interpolant the field-line tracer
// follows. Inside S next to ∂S the nodes carry ghost values extrapolated linearly through
// the sub-cell crossing, so the interpolated potential reaches V_S on ∂S itself and not on
// the next grid node; gradients are central differences of that extended field.
#pragma once

#include "field_system.hpp"

namespace bubbles::warp {

struct FieldSample {
    double V = 0;
    Vec2 gradient = Vec2::Zero();
};

class PotentialField {
public:
    PotentialField() = default;
    // u: the solver's solution (0 off the unknowns).
    PotentialField(const FieldSystem& system, const std::vector<double>& u) { assign(system, u); }
    // Rebuilds in place, reusing the storage.
    void assign(const FieldSystem& system, const std::vector<double>& u);

    const GridGeometry& grid() const { return grid_; }
    bool empty() const { return nodes_.empty(); }
    // V at every node: V_S inside S, V_R on ∂R, the solution between.
    const std::vector<double>& values() const { return values_; }

    FieldSample sample(const Vec2& p) const {
        const GridGeometry& g = grid_;
        const double fx = (p.x() - g.R.x0) * inv_hx_, fy = (p.y() - g.R.y0) * inv_hy_;
        const int i = std::clamp(static_cast<int>(fx), 0, g.M - 2);
        const int j = std::clamp(static_cast<int>(fy), 0, g.N - 2);
        const double tx = std::clamp(fx - i, 0.0, 1.0), ty = std::clamp(fy - j, 0.0, 1.0);
        const Node* a = &nodes_[j * g.M + i];
        const Node* c = a + g.M;
        const double w00 = (1 - tx) * (1 - ty), w10 = tx * (1 - ty), w01 = (1 - tx) * ty,
                     w11 = tx * ty;
        FieldSample s;
        s.V = w00 * a[0].E + w10 * a[1].E + w01 * c[0].E + w11 * c[1].E;
        s.gradient = {w00 * a[0].gx + w10 * a[1].gx + w01 * c[0].gx + w11 * c[1].gx,
                      w00 * a[0].gy + w10 * a[1].gy + w01 * c[0].gy + w11 * c[1].gy};
        return s;
    }
    double potential(const Vec2& p) const { return sample(p).V; }

private:
    struct Node {
        double E, gx, gy;
    };
    GridGeometry grid_;
    double inv_hx_ = 1, inv_hy_ = 1;
    std::vector<double> values_;
    std::vector<double> extended_;
    std::vector<double> ghost_sum_, ghost_weight_; // scratch, all zero between assign()s
    std::vector<int> ghosts_, second_;             // scratch: the two layers of ghost nodes
    std::vector<Node> nodes_;
};

} // namespace bubbles::warp
