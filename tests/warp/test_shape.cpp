#include "warp/shape.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <numbers>

using namespace bubbles::warp;

namespace {

Polygon circle(Vec2 c, double r, int n) {
    Polygon p;
    for (int k = 0; k < n; ++k) {
        const double t = 2 * std::numbers::pi * k / n;
        p.emplace_back(c.x() + r * std::cos(t), c.y() + r * std::sin(t));
    }
    return p;
}

} // namespace

TEST(Shape, FewerThanThreePointsIsRefused) {
    auto s = Shape::make({{0, 0}, {10, 0}});
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().code, ErrorCode::too_few_points);
    // Duplicates do not count as points.
    auto d = Shape::make({{0, 0}, {10, 0}, {10, 0}, {0, 0}});
    ASSERT_FALSE(d.ok());
    EXPECT_EQ(d.error().code, ErrorCode::too_few_points);
}

TEST(Shape, ZeroAreaIsRefused) {
    auto s = Shape::make({{0, 0}, {10, 0}, {20, 0}});
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().code, ErrorCode::zero_area);
}

TEST(Shape, SelfIntersectionIsRefused) {
    auto bowtie = Shape::make({{0, 0}, {10, 10}, {10, 0}, {0, 10}});
    ASSERT_FALSE(bowtie.ok());
    EXPECT_EQ(bowtie.error().code, ErrorCode::self_intersection);
    EXPECT_NE(bowtie.error().message.find("crosses"), std::string::npos);
    // A spike that folds back along its own edge.
    auto spike = Shape::make({{0, 0}, {10, 0}, {20, 0}, {10, 0.0}, {10, 10}});
    ASSERT_FALSE(spike.ok());
}

TEST(Shape, NonFiniteIsRefused) {
    for (double bad :
         {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
        auto s = Shape::make({{0, 0}, {10, 0}, {bad, 10}});
        ASSERT_FALSE(s.ok());
        EXPECT_EQ(s.error().code, ErrorCode::non_finite);
    }
}

TEST(Shape, MustLieInsideR) {
    const Rect R = Rect::from_size(100, 100);
    auto out = Shape::make_inside(circle({90, 50}, 20, 32), R);
    ASSERT_FALSE(out.ok());
    EXPECT_EQ(out.error().code, ErrorCode::shape_outside_rect);
    auto in = Shape::make_inside(circle({50, 50}, 20, 32), R);
    EXPECT_TRUE(in.ok());
    auto bad_rect = Shape::make_inside(circle({50, 50}, 20, 32), Rect{0, 0, -5, 10});
    ASSERT_FALSE(bad_rect.ok());
    EXPECT_EQ(bad_rect.error().code, ErrorCode::bad_rect);
}

TEST(Shape, OrientationIsNormalisedCounterClockwise) {
    Polygon p = circle({50, 50}, 20, 16);
    std::reverse(p.begin(), p.end());
    auto s = Shape::make(p);
    ASSERT_TRUE(s.ok());
    EXPECT_GT(signed_area(s->points()), 0);
    EXPECT_NEAR(s->area(), std::numbers::pi * 400, 0.03 * std::numbers::pi * 400);
}

TEST(Shape, ConvexityTest) {
    EXPECT_TRUE(Shape::make(circle({0, 0}, 10, 24))->is_convex());
    EXPECT_FALSE(Shape::make({{0, 0}, {10, 0}, {10, 10}, {5, 3}, {0, 10}})->is_convex());
    const Rect R = Rect::from_size(800, 600);
    EXPECT_TRUE(demo_shape("blob", R).is_convex());
    EXPECT_FALSE(demo_shape("kidney", R).is_convex());
    EXPECT_FALSE(demo_shape("star", R).is_convex());
}

TEST(Shape, ArcLengthResamplingIsEvenAndKeepsTheCurve) {
    const Shape square = *Shape::make({{0, 0}, {100, 0}, {100, 100}, {0, 100}});
    const Shape r = square.resampled(40);
    ASSERT_EQ(r.size(), 40u);
    EXPECT_NEAR(r.perimeter(), 400, 1e-9);
    for (size_t k = 0; k < r.size(); ++k) {
        const double edge = (r.points()[(k + 1) % r.size()] - r.points()[k]).norm();
        EXPECT_NEAR(edge, 10, 1e-9);
        EXPECT_NEAR(distance_to_boundary(square.points(), r.points()[k]), 0, 1e-9);
    }
    const Shape by_spacing = square.resampled_by_spacing(5);
    EXPECT_EQ(by_spacing.size(), 80u);
}

TEST(Shape, CentroidOfASymmetricShape) {
    const Shape s = *Shape::make(circle({30, 40}, 10, 64));
    EXPECT_NEAR(s.centroid().x(), 30, 1e-9);
    EXPECT_NEAR(s.centroid().y(), 40, 1e-9);
}
