#include "warp/curve_ops.hpp"

#include <gtest/gtest.h>
#include <limits>

using namespace bubbles::warp;

namespace {
const Rect R = Rect::from_size(800, 600);
}

TEST(FreeformEdit, ZeroDragChangesNothing) {
    const Shape S = demo_shape("kidney", R);
    const Vec2 L0(400, 80);
    const Polygon preview = freeform_preview(S, L0, L0);
    ASSERT_EQ(preview.size(), S.size());
    for (size_t k = 0; k < preview.size(); ++k) EXPECT_EQ(preview[k], S.points()[k]);
    auto committed = freeform_commit(S, L0, L0, R);
    ASSERT_TRUE(committed.ok());
    EXPECT_EQ(committed->points(), S.points());
}

TEST(FreeformEdit, EquationFiveMovesNearbyPointsMost) {
    const Shape S = demo_shape("blob", R);
    // Grab the curve at its top and pull it up by 30 px.
    const Vec2 top = *std::min_element(S.points().begin(), S.points().end(),
                                       [](const Vec2& a, const Vec2& b) { return a.y() < b.y(); });
    const Vec2 drag(0, -30);
    const Polygon moved = freeform_preview(S, top, top + drag);
    for (size_t k = 0; k < moved.size(); ++k) {
        const Vec2 d = moved[k] - S.points()[k];
        const double expected = std::exp(-(S.points()[k] - top).squaredNorm() / (2 * 30.0 * 30.0));
        EXPECT_NEAR(d.y(), -30 * expected, 1e-9);
        EXPECT_NEAR(d.x(), 0, 1e-12);
    }
    auto committed = freeform_commit(S, top, top + drag, R);
    ASSERT_TRUE(committed.ok());
    EXPECT_GT(committed->area(), S.area());
    // Resampled at the original spacing.
    const double spacing = S.perimeter() / S.size();
    EXPECT_NEAR(committed->perimeter() / committed->size(), spacing, 0.2 * spacing);
}

TEST(FreeformEdit, ASelfIntersectingResultIsRefused) {
    // Equation 5 moves points smoothly and without folding, but straight edges between
    // sparse points can still cross: here a notch vertex 2 px above the bottom edge is
    // pulled 12 px down, through that edge.
    const Shape notch = *Shape::make({{100, 100}, {500, 100}, {500, 300}, {300, 102}, {100, 300}});
    auto r = freeform_commit(notch, {300, 102}, {300, 90}, R);
    ASSERT_FALSE(r.ok()) << "the notch was pulled through the bottom edge";
    EXPECT_EQ(r.error().code, ErrorCode::self_intersection) << r.error().message;
}

TEST(FreeformEdit, LeavingRIsRefused) {
    const Shape S = demo_shape("blob", R);
    const Vec2 top = S.points()[S.size() / 4];
    auto r = freeform_commit(S, top, top + Vec2(0, 500), R);
    ASSERT_FALSE(r.ok());
}

TEST(FreeformEdit, NonFiniteDragIsRefused) {
    const Shape S = demo_shape("blob", R);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(freeform_commit(S, {nan, 0}, {1, 1}, R).ok());
    for (const Vec2& p : freeform_preview(S, {nan, 0}, {1, 1})) EXPECT_TRUE(is_finite(p));
}

TEST(RectangleAlignment, SStaysInPlaceAndRGrowsAroundIt) {
    const Shape S = demo_shape("star", R);
    const BubbleGeometry g = *BubbleGeometry::make(800, 600, S);
    const Alignment a{120, -40, 0.5, 0.6};
    auto aligned = align_rectangle(g, a);
    ASSERT_TRUE(aligned.ok());
    // On the table (local frame) S is where it was.
    for (size_t k = 0; k < S.size(); ++k) {
        const Vec2 before = g.content_to_local.apply(S.points()[k]);
        const Vec2 after = aligned->content_to_local.apply(aligned->S.points()[k]);
        EXPECT_LE((before - after).norm(), 1e-6);
    }
    EXPECT_TRUE(aligned->S.inside(aligned->R));
    EXPECT_LE(aligned->R.x0, 0);
    EXPECT_GE(aligned->R.x1, 800);
    // Zooming the content down by half makes S twice as large in content pixels.
    EXPECT_NEAR(aligned->S.area(), 4 * S.area(), 1e-6 * S.area());
}

TEST(RectangleAlignment, BadValuesAreRefused) {
    const BubbleGeometry g = *BubbleGeometry::make(800, 600, demo_shape("blob", R));
    EXPECT_FALSE(align_rectangle(g, {0, 0, 0, 0}).ok());
    EXPECT_FALSE(align_rectangle(g, {std::numeric_limits<double>::infinity(), 0, 1, 0}).ok());
}

TEST(FocusChange, ContentSlidesByTheDrag) {
    const BubbleGeometry g = *BubbleGeometry::make(800, 600, demo_shape("blob", R));
    const BubbleGeometry f = change_focus(g, {100, 100}, {130, 90});
    EXPECT_NEAR(f.focus_offset.x(), 30, 1e-12);
    EXPECT_NEAR(f.focus_offset.y(), -10, 1e-12);
    EXPECT_EQ(f.surface_point({200, 200}), Vec2(170, 210));
    // The warp does not change: S and R are untouched.
    EXPECT_EQ(f.S.points(), g.S.points());
    const BubbleGeometry far = change_focus(g, {0, 0}, {1e9, 0});
    EXPECT_LE(far.focus_offset.x(), 800);
}

TEST(PotentialVariation, ScalesWithinLimits) {
    EXPECT_NEAR(*vary_delta(0.3, 2, min_V_delta, max_V_delta), 0.6, 1e-12);
    EXPECT_EQ(*vary_delta(0.3, 1e-12, min_V_delta, max_V_delta), min_V_delta);
    EXPECT_FALSE(vary_delta(0.3, -1, min_V_delta, max_V_delta).ok());
    EXPECT_FALSE(
        vary_delta(0.3, std::numeric_limits<double>::quiet_NaN(), min_V_delta, max_V_delta).ok());
}
