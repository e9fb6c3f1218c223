#include "compositor/layout/convex_pieces.hpp"
#include "layout_test_support.hpp"

#include <gtest/gtest.h>

using namespace bubbles;
using namespace bubbles::layout;
using namespace bubbles::layout::testing;

namespace {

bool is_convex(const Polygon& p) {
    for (size_t i = 0; i < p.size(); ++i) {
        const Vec2 &a = p[i], &b = p[(i + 1) % p.size()], &c = p[(i + 2) % p.size()];
        if (warp::cross(b - a, c - b) < -1e-9) return false;
    }
    return true;
}

void expect_decomposition(const Polygon& outline) {
    const std::vector<Polygon> pieces = convex_pieces(outline, 8, 1e-6);
    ASSERT_FALSE(pieces.empty());
    double area = 0;
    for (const Polygon& p : pieces) {
        EXPECT_LE(p.size(), 8u);
        EXPECT_GE(p.size(), 3u);
        EXPECT_TRUE(is_convex(p));
        EXPECT_GT(warp::signed_area(p), 0);
        area += warp::signed_area(p);
    }
    EXPECT_NEAR(area, std::abs(warp::signed_area(outline)),
                1e-6 * std::abs(warp::signed_area(outline)));
    // Every point of the polygon lies in a piece, and no point outside it does.
    const warp::Rect box = warp::bounding_box(outline);
    int checked = 0;
    for (double y = box.y0 + 0.37; y < box.y1; y += 7.3)
        for (double x = box.x0 + 0.61; x < box.x1; x += 7.3) {
            const Vec2 p(x, y);
            if (warp::distance_to_boundary(outline, p) < 0.01) continue;
            bool in_piece = false;
            for (const Polygon& piece : pieces) in_piece |= warp::polygon_contains(piece, p);
            ASSERT_EQ(in_piece, warp::polygon_contains(outline, p)) << x << "," << y;
            ++checked;
        }
    EXPECT_GT(checked, 100);
}

} // namespace

TEST(ConvexPieces, CoverTheWarpOutlinesOfEveryDemoShape) {
    for (const char* shape : {"blob", "kidney", "star"}) {
        SCOPED_TRACE(shape);
        const Polygon outline = simplify_outline(bubble_outline(shape, 400, 300), 0.5, 1.0, 64);
        EXPECT_LE(outline.size(), 64u);
        expect_decomposition(outline);
    }
}

TEST(ConvexPieces, CoverAConcaveStarInEitherOrientation) {
    Polygon star;
    for (int i = 0; i < 14; ++i) {
        const double a = i * M_PI / 7, r = i % 2 ? 40 : 100;
        star.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    expect_decomposition(star);
    std::reverse(star.begin(), star.end());
    expect_decomposition(star);
}

TEST(ConvexPieces, ADegeneratePolygonHasNone) {
    EXPECT_TRUE(convex_pieces({{0, 0}, {10, 0}}, 8, 1).empty());
    EXPECT_TRUE(convex_pieces({{0, 0}, {10, 0}, {20, 0}}, 8, 1).empty());
    EXPECT_TRUE(convex_pieces({{0, 0}, {1, 0}, {NAN, 1}}, 8, 1).empty());
}

TEST(ConvexPieces, SimplificationKeepsTheOutlineWithinItsTolerance) {
    const Polygon outline = bubble_outline("kidney", 800, 600);
    const Polygon simple = simplify_outline(outline, 0.5, 1.0, 64);
    ASSERT_GE(simple.size(), 8u);
    EXPECT_LE(simple.size(), 64u);
    double worst = 0;
    for (const Vec2& p : outline) worst = std::max(worst, warp::distance_to_boundary(simple, p));
    // Squeezing a long outline into 64 vertices costs a few units at most.
    EXPECT_LT(worst, 4.0);
}
