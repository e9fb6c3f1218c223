#include "field_system.hpp"

#include <algorithm>
#include <cmath>

namespace bubbles::warp {

namespace {
constexpr double min_theta = 1e-3; // keeps 1/θ finite for nodes lying on ∂S
}

void FieldSystem::rebuild(const Shape& S, const GridGeometry& grid) {
    grid_ = grid;
    broken_.clear();
    special_[0].clear();
    special_[1].clear();
    cuts_.clear();
    disagree_.clear();
    const int M = grid.M, N = grid.N;
    const size_t n = grid.size();
    cx_ = 1 / (grid.hx * grid.hx);
    cy_ = 1 / (grid.hy * grid.hy);
    kind_.assign(n, NodeKind::unknown);
    cut_flags_.assign(n, 0);
    auto add_cut = [&](int node, Direction d, double theta) {
        cuts_.push_back({node, d, std::max(min_theta, theta)});
        cut_flags_[node] |= static_cast<uint8_t>(1u << d);
    };

    // Rows: classify nodes by crossing parity and record the horizontal links ∂S cuts.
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
            // A link owns the crossings in (x_i, x_i+1]: one exactly on a node cuts the
            // links on both sides of it, so no link between S and the rest goes uncut.
            if (next < count && i + 1 < M && xs[next] <= grid.x(i + 1))
                add_cut(idx, east, (xs[next] - x) / grid.hx);
            if (next > 0 && i > 0 && xs[next - 1] > grid.x(i - 1))
                add_cut(idx, west, (x - xs[next - 1]) / grid.hx);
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
            // Rows and columns classify a node alike except by rounding right at a vertex
            // of S; only there can a vertical link join S without a cut.
            if ((next % 2 == 1) != (kind_[idx] == NodeKind::focus)) disagree_.push_back(idx);
            if (next < count && j + 1 < N && ys[next] <= grid.y(j + 1))
                add_cut(idx, north, (ys[next] - y) / grid.hy);
            if (next > 0 && j > 0 && ys[next - 1] > grid.y(j - 1))
                add_cut(idx, south, (y - ys[next - 1]) / grid.hy);
        }
    }
    for (int i = 0; i < M; ++i) {
        kind_[grid.index(i, 0)] = NodeKind::border;
        kind_[grid.index(i, N - 1)] = NodeKind::border;
    }
    for (int j = 0; j < N; ++j) {
        kind_[grid.index(0, j)] = NodeKind::border;
        kind_[grid.index(M - 1, j)] = NodeKind::border;
    }

    // The regular five-point stencil on every unknown (a border neighbour at a full cell
    // counts like any other), then the corrections where a link is cut or meets S.
    const double d0 = 2 * cx_ + 2 * cy_;
    diag_.resize(n);
    inv_diag_.resize(n);
    rhs_.resize(n);
    unknown_.resize(n);
    const double inv_d0 = 1 / d0;
    for (size_t k = 0; k < n; ++k) {
        const double u = kind_[k] == NodeKind::unknown ? 1.0 : 0.0;
        diag_[k] = u * d0;
        inv_diag_[k] = u * inv_d0;
        rhs_[k] = 0;
        unknown_[k] = u;
    }
    const int step[4] = {1, -1, M, -M};
    const double coef[4] = {cx_, cx_, cy_, cy_};
    for (const Cut& c : cuts_) {
        if (kind_[c.node] != NodeKind::unknown) continue;
        diag_[c.node] += coef[c.direction] * (1 / c.theta - 1);
        rhs_[c.node] += coef[c.direction] / c.theta * V_S;
        const int nb = c.node + step[c.direction];
        if (kind_[nb] == NodeKind::unknown) broken_.push_back({c.node, nb, coef[c.direction]});
    }
    // Uncut links to a Dirichlet node. To ∂R: nothing to add while V_R is 0. To S: only
    // around the nodes that rows and columns classify differently.
    static_assert(V_R == 0, "a nonzero V_R needs its border terms in rhs_");
    std::vector<int>& check = disagree_;
    const size_t candidates = check.size();
    for (size_t k = 0; k < candidates; ++k)
        for (int d = 0; d < 4; ++d) check.push_back(check[k] + step[d]);
    std::sort(check.begin(), check.end());
    check.erase(std::unique(check.begin(), check.end()), check.end());
    for (const int idx : check) {
        if (idx < 0 || static_cast<size_t>(idx) >= n || kind_[idx] != NodeKind::unknown) continue;
        for (int d = 0; d < 4; ++d) {
            if (cut_flags_[idx] & (1u << d)) continue;
            if (kind_[idx + step[d]] == NodeKind::focus) rhs_[idx] += coef[d] * V_S;
        }
    }
    for (const Cut& c : cuts_)
        if (kind_[c.node] == NodeKind::unknown) inv_diag_[c.node] = 1 / diag_[c.node];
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

template <bool Residual>
double FieldSystem::apply_affine(const double* u, const double* b, double* out) const {
    const int M = grid_.M, N = grid_.N;
    const double* diag = diag_.data();
    const double* unknown = unknown_.data();
    // The squared norm of the result comes with it; two partial sums keep the loop free of
    // one long dependency chain.
    double sum0 = 0, sum1 = 0;
    std::fill(out, out + M, 0.0);
    for (int j = 1; j < N - 1; ++j) {
        const int row = j * M;
        out[row] = 0;
        int n = row + 1;
        const int end = row + M - 1;
        const auto value = [&](int k) {
            const double Au = unknown[k] * (diag[k] * u[k] - neighbour_sum(u, k));
            if constexpr (Residual)
                return b[k] - Au;
            else
                return Au;
        };
        for (; n + 1 < end; n += 2) {
            const double v0 = value(n), v1 = value(n + 1);
            out[n] = v0;
            out[n + 1] = v1;
            sum0 += v0 * v0;
            sum1 += v1 * v1;
        }
        for (; n < end; ++n) {
            const double v = value(n);
            out[n] = v;
            sum0 += v * v;
        }
        out[end] = 0;
    }
    std::fill(out + (N - 1) * M, out + N * M, 0.0);
    const double sign = Residual ? -1.0 : 1.0;
    double sum = sum0 + sum1;
    for (const Link& l : broken_) {
        const double before = out[l.node];
        out[l.node] += sign * l.coef * u[l.neighbour];
        sum += out[l.node] * out[l.node] - before * before;
    }
    return std::max(sum, 0.0);
}

void FieldSystem::apply(const double* u, double* out) const {
    apply_affine<false>(u, nullptr, out);
}

void FieldSystem::residual(const double* u, const double* b, double* r) const {
    apply_affine<true>(u, b, r);
}

double FieldSystem::residual_norm(const double* u, const double* b, double* r) const {
    return std::sqrt(apply_affine<true>(u, b, r));
}

void FieldSystem::relax_colour(double* u, const double* b, int colour, double omega) const {
    const int M = grid_.M, N = grid_.N;
    const auto& special = special_[colour];
    std::vector<double>& before = special_before_;
    before.clear();
    for (const SpecialNode& s : special) before.push_back(u[s.node]);
    // inv_diag_ and b are 0 off the unknowns, so those nodes stay at 0. Plain Gauss–Seidel
    // (multigrid's smoother) gets a loop of its own without the over-relaxation.
    const double* inv = inv_diag_.data();
    if (omega == 1.0) {
        for (int j = 1; j < N - 1; ++j) {
            const int row = j * M;
            for (int n = row + 1 + ((j + 1 + colour) & 1); n < row + M - 1; n += 2)
                u[n] = (b[n] + neighbour_sum(u, n)) * inv[n];
        }
    } else {
        for (int j = 1; j < N - 1; ++j) {
            const int row = j * M;
            for (int n = row + 1 + ((j + 1 + colour) & 1); n < row + M - 1; n += 2)
                u[n] += omega * ((b[n] + neighbour_sum(u, n)) * inv[n] - u[n]);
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
    for (size_t k = 0; k < n; ++k) v[k] = unknown_[k] != 0 ? v[k] : 0.0;
}

} // namespace bubbles::warp
