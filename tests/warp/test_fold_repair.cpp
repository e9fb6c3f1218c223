// settle_folds: vertices of folded triangles slide along their lines within their limits.
#include "warp_test_support.hpp"

using namespace bubbles::warp;
using namespace bubbles::warp::testing;

namespace {

const Rect unit_rect = Rect::from_size(2, 2);

// A 3×3 grid over 2×2 whose centre has been pushed past its right neighbour.
std::vector<Vec2> folded_grid() {
    std::vector<Vec2> g;
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) g.emplace_back(i, j);
    g[4] = {2.3, 1.0};
    return g;
}

int folds(const std::vector<Vec2>& g) {
    return WarpMesh(3, 3, unit_rect, g).flipped_triangles();
}

} // namespace

TEST(FoldRepair, AFoldFreeMeshIsLeftAlone) {
    std::vector<Vec2> g;
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) g.emplace_back(i, j);
    const auto before = g;
    int asked = 0;
    const FoldRepair r = settle_folds(3, 3, unit_rect, g, [&](size_t) {
        ++asked;
        return Slide{{1, 0}, 1, 1};
    });
    EXPECT_EQ(r.folds_before, 0);
    EXPECT_EQ(r.vertices_moved, 0);
    EXPECT_EQ(asked, 0);
    EXPECT_EQ(g, before);
}

TEST(FoldRepair, SlidesAFoldedVertexBackAlongItsLine) {
    std::vector<Vec2> g = folded_grid();
    ASSERT_GT(folds(g), 0);
    const FoldRepair r = settle_folds(3, 3, unit_rect, g, [](size_t k) {
        if (k != 4) return Slide{}; // only the centre may move, along x
        return Slide{{-1, 0}, 2, 0};
    });
    EXPECT_GT(r.folds_before, 0);
    EXPECT_EQ(r.folds_after, 0);
    EXPECT_EQ(folds(g), 0);
    EXPECT_EQ(r.vertices_moved, 1);
    EXPECT_NEAR(g[4].y(), 1.0, 1e-12) << "it stays on its line";
    EXPECT_LT(g[4].x(), 2.0);
    EXPECT_GT(g[4].x(), 0.0);
    EXPECT_LE(r.largest_move, 2.0 + 1e-12);
}

TEST(FoldRepair, NeverSlidesFurtherThanAllowed) {
    std::vector<Vec2> g = folded_grid();
    const FoldRepair r = settle_folds(3, 3, unit_rect, g, [](size_t k) {
        if (k != 4) return Slide{};
        return Slide{{-1, 0}, 0.2, 0}; // not far enough to undo the fold
    });
    EXPECT_GT(r.folds_after, 0);
    EXPECT_EQ(r.folds_after, folds(g));
    EXPECT_LE((g[4] - Vec2(2.3, 1.0)).norm(), 0.2 + 1e-12);
    // Limits that are not numbers keep the vertex in place.
    std::vector<Vec2> h = folded_grid();
    settle_folds(3, 3, unit_rect, h, [](size_t) {
        return Slide{{-1, 0}, std::numeric_limits<double>::quiet_NaN(), 1};
    });
    EXPECT_EQ(h, folded_grid());
}

TEST(FoldRepair, TheWarpReportsWhatItSettled) {
    // The narrowest distance-mode ring on the blob folds as the mapping computes it; the
    // mesh that comes out does not, and no vertex slid more than a tenth of a cell.
    const Warp w =
        compute_or_fail(demo_shape("blob", test_rect), fast_params(ContextMode::distance, 20));
    EXPECT_GT(w.stats.folds.folds_before, 0);
    EXPECT_EQ(w.stats.folds.folds_after, 0);
    EXPECT_EQ(w.mesh.flipped_triangles(), 0);
    EXPECT_GT(w.stats.folds.vertices_moved, 0);
    EXPECT_LE(w.stats.folds.largest_move, 0.1 * test_rect.width() / 39 + 1e-9);
}
