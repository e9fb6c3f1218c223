#include "field_system.hpp"

#include <algorithm>

namespace bubbles::warp {

namespace {
constexpr double min_theta = 1e-3; // keeps 1/θ finite for nodes lying on ∂S
}

void FieldSystem::rebuild(const Shape& S, const GridGeometry& grid) {
    grid_ = grid;
    broken_.clear();
    special_[0].clear();
    special_[1].clear();
    const int M = grid.M, N = grid.N;
    const size_t n = grid.size();
    cx_ = 1 / (grid.hx * grid.hx);
    cy_ = 1 / (grid.hy * grid.hy);
    kind_.assign(n, NodeKind::unknown);
    diag_.assign(n, 0);
    inv_diag_.assign(n, 0);
    rhs_.assign(n, 0);
    unknown_.assign(n, 0);
    for (auto& t : theta_) t.assign(n, no_crossing);

    // Rows: classify nodes by crossing parity and record the horizontal link crossings.
    rows_.compute(S.points(), ScanlineCrossings::Axis::rows, grid.R.y0, grid.hy, N);
    for (int j = 0; j < N; ++j) {
        const double* xs = rows_.begin(j);
        const size_t count = rows_.size(j);
        size_t next = 0; // first crossing strictly right of the current node
        for (int i = 0; i < M; ++i) {
            const double x = grid.x(i);
            while (next < count && xs[next] <= x) ++next;
            const int idx = grid.index(i, j);
            if (next % 2 == 1) kind_[idx] = NodeKind::focus;
            if (next < count && i + 1 < M && xs[next] < grid.x(i + 1))
                theta_[east][idx] = std::max(min_theta, ((xs[next] - x) / grid.hx));
            if (next > 0 && i > 0 && xs[next - 1] > grid.x(i - 1))
                theta_[west][idx] = std::max(min_theta, ((x - xs[next - 1]) / grid.hx));
        }
    }
    columns_.compute(S.points(), ScanlineCrossings::Axis::columns, grid.R.x0, grid.hx, M);
    for (int i = 0; i < M; ++i) {
        const double* ys = columns_.begin(i);
        const size_t count = columns_.size(i);
        size_t next = 0;
        for (int j = 0; j < N; ++j) {
            const double y = grid.y(j);
            while (next < count && ys[next] <= y) ++next;
            const int idx = grid.index(i, j);
            if (next < count && j + 1 < N && ys[next] < grid.y(j + 1))
                theta_[north][idx] = std::max(min_theta, ((ys[next] - y) / grid.hy));
            if (next > 0 && j > 0 && ys[next - 1] > grid.y(j - 1))
                theta_[south][idx] = std::max(min_theta, ((y - ys[next - 1]) / grid.hy));
        }
    }
    for (int j = 0; j < N; ++j) {
        for (int i = 0; i < M; ++i) {
            if (i == 0 || j == 0 || i == M - 1 || j == N - 1)
                kind_[grid.index(i, j)] = NodeKind::border;
        }
    }

    const int step[4] = {1, -1, M, -M};
    const double coef[4] = {cx_, cx_, cy_, cy_};
    for (int j = 1; j < N - 1; ++j) {
        for (int i = 1; i < M - 1; ++i) {
            const int idx = grid.index(i, j);
            if (kind_[idx] != NodeKind::unknown) continue;
            double d = 0, b = 0;
            for (int dir = 0; dir < 4; ++dir) {
                const int nb = idx + step[dir];
                const double theta = theta_[dir][idx];
                if (theta < 1.0) {
                    d += coef[dir] / theta;
                    b += coef[dir] / theta * V_S;
                    if (kind_[nb] == NodeKind::unknown) broken_.push_back({idx, nb, coef[dir]});
                } else if (kind_[nb] == NodeKind::border) {
                    d += coef[dir];
                    b += coef[dir] * V_R;
                } else if (kind_[nb] == NodeKind::focus) {
                    d += coef[dir];
                    b += coef[dir] * V_S;
                } else {
                    d += coef[dir];
                }
            }
            diag_[idx] = d;
            inv_diag_[idx] = 1 / d;
            unknown_[idx] = 1;
            rhs_[idx] = b;
        }
    }
    std::sort(broken_.begin(), broken_.end(),
              [](const Link& a, const Link& b) { return a.node < b.node; });
    for (size_t k = 0; k < broken_.size();) {
        size_t e = k;
        while (e < broken_.size() && broken_[e].node == broken_[k].node) ++e;
        const int node = broken_[k].node;
        const int colour = (node % M + node / M) % 2;
        special_[colour].push_back({node, k, e});
        k = e;
    }
}

// out = offset + sign · A u, over the whole grid in one branch-free pass: unknown_ is 0 off
// the unknowns, and offset (b, or nothing) is 0 there too.
void FieldSystem::apply_affine(const double* u, const double* offset, double sign,
                               double* out) const {
    const int M = grid_.M, N = grid_.N;
    std::fill(out, out + M, 0.0);
    for (int j = 1; j < N - 1; ++j) {
        const int row = j * M;
        out[row] = 0;
        for (int i = 1; i < M - 1; ++i) {
            const int n = row + i;
            const double Au = unknown_[n] * (diag_[n] * u[n] - neighbour_sum(u, n));
            out[n] = (offset ? offset[n] : 0.0) + sign * Au;
        }
        out[row + M - 1] = 0;
    }
    std::fill(out + (N - 1) * M, out + N * M, 0.0);
    for (const Link& l : broken_) out[l.node] += sign * l.coef * u[l.neighbour];
}

void FieldSystem::apply(const double* u, double* out) const {
    apply_affine(u, nullptr, 1, out);
}

void FieldSystem::residual(const double* u, const double* b, double* r) const {
    apply_affine(u, b, -1, r);
}

void FieldSystem::relax_colour(double* u, const double* b, int colour, double omega) const {
    const int M = grid_.M, N = grid_.N;
    const auto& special = special_[colour];
    std::vector<double>& before = special_before_;
    before.clear();
    for (const SpecialNode& s : special) before.push_back(u[s.node]);
    for (int j = 1; j < N - 1; ++j) {
        const int row = j * M;
        for (int i = 1 + ((j + 1 + colour) & 1); i < M - 1; i += 2) {
            const int n = row + i;
            // inv_diag_ and b are 0 off the unknowns, so those nodes stay at 0.
            const double gs = (b[n] + neighbour_sum(u, n)) * inv_diag_[n];
            u[n] += omega * (gs - u[n]);
        }
    }
    // Redo the nodes whose uniform update used a coupling through S that A does not have.
    for (size_t k = 0; k < special.size(); ++k) {
        const SpecialNode& s = special[k];
        double sum = b[s.node] + neighbour_sum(u, s.node);
        for (size_t l = s.first; l < s.last; ++l) sum -= broken_[l].coef * u[broken_[l].neighbour];
        u[s.node] = before[k] + omega * (sum * inv_diag_[s.node] - before[k]);
    }
}

void FieldSystem::mask(double* v) const {
    const size_t n = grid_.size();
    for (size_t k = 0; k < n; ++k)
        if (kind_[k] != NodeKind::unknown) v[k] = 0;
}

} // namespace bubbles::warp
