#include "assignment.hpp"

#include <algorithm>
#include <limits>

namespace bubbles::sensing {

std::vector<int> assign_min_cost(const std::vector<std::vector<double>>& cost, double forbidden) {
    const int rows = int(cost.size());
    const int cols = rows ? int(cost[0].size()) : 0;
    std::vector<int> out(size_t(rows), -1);
    if (rows == 0 || cols == 0) return out;
    // A square problem of size n: every row gets a column, the dummy ones and the forbidden
    // pairs at a cost so high that any assignment avoiding them is cheaper.
    const int n = std::max(rows, cols);
    double big = 1;
    for (const auto& r : cost)
        for (double c : r)
            if (c < forbidden) big = std::max(big, std::abs(c));
    big = big * (n + 1) * 4;
    const auto at = [&](int r, int c) {
        if (r >= rows || c >= cols) return big;
        return cost[size_t(r)][size_t(c)] < forbidden ? cost[size_t(r)][size_t(c)] : big;
    };
    // Potentials u (rows), v (columns); p[c] the row given column c (1-based, 0: none).
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> u(size_t(n) + 1, 0), v(size_t(n) + 1, 0);
    std::vector<int> p(size_t(n) + 1, 0), way(size_t(n) + 1, 0);
    for (int r = 1; r <= n; ++r) {
        p[0] = r;
        int c0 = 0;
        std::vector<double> least(size_t(n) + 1, inf);
        std::vector<bool> used(size_t(n) + 1, false);
        do {
            used[size_t(c0)] = true;
            const int r0 = p[size_t(c0)];
            double delta = inf;
            int c1 = 0;
            for (int c = 1; c <= n; ++c) {
                if (used[size_t(c)]) continue;
                const double reduced = at(r0 - 1, c - 1) - u[size_t(r0)] - v[size_t(c)];
                if (reduced < least[size_t(c)]) {
                    least[size_t(c)] = reduced;
                    way[size_t(c)] = c0;
                }
                if (least[size_t(c)] < delta) {
                    delta = least[size_t(c)];
                    c1 = c;
                }
            }
            for (int c = 0; c <= n; ++c) {
                if (used[size_t(c)]) {
                    u[size_t(p[size_t(c)])] += delta;
                    v[size_t(c)] -= delta;
                } else {
                    least[size_t(c)] -= delta;
                }
            }
            c0 = c1;
        } while (p[size_t(c0)] != 0);
        do {
            const int c1 = way[size_t(c0)];
            p[size_t(c0)] = p[size_t(c1)];
            c0 = c1;
        } while (c0 != 0);
    }
    for (int c = 1; c <= n; ++c) {
        const int r = p[size_t(c)] - 1;
        if (r < rows && c - 1 < cols && cost[size_t(r)][size_t(c - 1)] < forbidden)
            out[size_t(r)] = c - 1;
    }
    return out;
}

} // namespace bubbles::sensing
