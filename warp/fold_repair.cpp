#include "fold_repair.hpp"

#include <cmath>

namespace bubbles::warp {

FoldRepair settle_folds(int W, int H, const Rect& R, std::vector<Vec2>& warped,
                        const std::function<Slide(size_t)>& slide) {
    FoldRepair out;
    if (W < 2 || H < 2 || warped.size() != static_cast<size_t>(W) * H) return out;
    // Below -fold a triangle counts as folded; a repaired one is brought to +fold, clear of
    // rounding.
    const double fold = fold_threshold(W, H, R);
    auto twice_area = [&](const Triangle& t) {
        return cross(warped[t[1]] - warped[t[0]], warped[t[2]] - warped[t[0]]);
    };
    out.folds_before = folded_grid_triangles(W, H, R, warped);
    if (out.folds_before == 0) return out;
    const std::vector<Triangle> triangles = grid_triangles(W, H);

    const std::vector<Vec2> original = warped;
    // Each vertex's slide, asked once; the signed distance it has slid so far (positive
    // towards S).
    std::vector<Slide> limits(warped.size());
    std::vector<uint8_t> asked(warped.size(), 0);
    std::vector<double> slid(warped.size(), 0.0);
    auto limits_of = [&](size_t k) -> const Slide& {
        if (!asked[k]) {
            Slide s = slide(k);
            const double n = s.towards_focus.norm();
            if (is_finite(s.towards_focus) && n > 0 && std::isfinite(s.inwards + s.outwards)) {
                s.towards_focus /= n;
                s.inwards = std::max(0.0, s.inwards);
                s.outwards = std::max(0.0, s.outwards);
            } else {
                s = Slide{};
            }
            limits[k] = s;
            asked[k] = 1;
        }
        return limits[k];
    };

    constexpr int max_sweeps = 64;
    for (int sweep = 0; sweep < max_sweeps; ++sweep) {
        bool any = false;
        for (const Triangle& t : triangles) {
            const double a = twice_area(t);
            if (a >= -fold) continue;
            any = true;
            // The vertex that needs the shortest slide to bring the triangle to +fold: the
            // area is linear in one vertex's position, a + λ·cross(q − p, n).
            double best = 0;
            int best_vertex = -1;
            for (int j = 0; j < 3; ++j) {
                const size_t v = static_cast<size_t>(t[j]);
                const Slide& limit = limits_of(v);
                const Vec2& n = limit.towards_focus;
                if (n.isZero()) continue;
                const Vec2& p = warped[t[(j + 1) % 3]];
                const Vec2& q = warped[t[(j + 2) % 3]];
                const double g = cross(q - p, n);
                if (!(std::abs(g) > 1e-300)) continue;
                const double lambda = (fold - a) / g;
                const double total = slid[v] + lambda;
                if (total > limit.inwards || -total > limit.outwards) continue;
                if (best_vertex < 0 || std::abs(lambda) < std::abs(best)) {
                    best = lambda;
                    best_vertex = static_cast<int>(v);
                }
            }
            if (best_vertex < 0) continue;
            const size_t v = static_cast<size_t>(best_vertex);
            const Vec2 moved = R.clamp(warped[v] + best * limits[v].towards_focus);
            slid[v] += best;
            warped[v] = moved;
        }
        if (!any) break;
    }
    out.folds_after = folded_grid_triangles(W, H, R, warped);
    for (size_t k = 0; k < warped.size(); ++k) {
        const double d = (warped[k] - original[k]).norm();
        if (d > 0) {
            ++out.vertices_moved;
            out.largest_move = std::max(out.largest_move, d);
        }
    }
    return out;
}

} // namespace bubbles::warp
