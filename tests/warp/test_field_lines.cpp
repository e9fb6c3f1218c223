// Field lines: the special places the issue names, stagnation at R's corners, flat water
// deep in a concavity, and steps that land inside S.
#include "warp_test_support.hpp"

#include <numbers>

using namespace bubbles::warp;
using namespace bubbles::warp::testing;

namespace {

Shape circle(Vec2 c, double r) {
    Polygon p;
    for (int k = 0; k < 96; ++k) {
        const double t = 2 * std::numbers::pi * k / 96;
        p.emplace_back(c.x() + r * std::cos(t), c.y() + r * std::sin(t));
    }
    return *Shape::make(p);
}

} // namespace

TEST(FieldLines, LeaveRsCornersAlongTheBisector) {
    // A circle in the middle of a square: by symmetry the line from each corner is the
    // diagonal, although the gradient vanishes at the corner itself.
    const Rect R = Rect::from_size(600, 600);
    WarpParams p = fast_params();
    p.field_M = p.field_N = 81;
    p.grid_W = p.grid_H = 21;
    const Warp w = compute_or_fail(circle({300, 300}, 150), p, R);
    const Vec2 corners[] = {w.mesh.warped(0, 0), w.mesh.warped(20, 0), w.mesh.warped(20, 20),
                            w.mesh.warped(0, 20)};
    const Vec2 from[] = {{0, 0}, {600, 0}, {600, 600}, {0, 600}};
    for (int k = 0; k < 4; ++k) {
        const Vec2 moved = corners[k] - from[k];
        EXPECT_GT(moved.norm(), 10) << "corner " << k << " did not move";
        EXPECT_NEAR(std::abs(moved.x()), std::abs(moved.y()), 1e-3 * moved.norm())
            << "corner " << k;
    }
}

TEST(FieldLines, ReachSFromDeepInAConcavity) {
    // The kidney's bay: the potential there is nearly flat, yet every line from it ends on
    // ∂S, and no step that lands inside S carries the end point in with it.
    const Shape S = demo_shape("kidney", test_rect);
    const Warp w = compute_or_fail(S, fast_params());
    const FieldLineTracer tracer(*w.field, pipeline_defaults(SolverKind::fast).trace);
    const double cell = test_rect.width() / (fast_params().field_M - 1);
    std::vector<PathPoint> path;
    int traced = 0;
    for (double x = 560; x <= 640; x += 10) {
        for (double y = 270; y <= 330; y += 10) {
            const Vec2 p(x, y);
            if (S.contains(p)) continue;
            tracer.to_focus(p, path);
            ++traced;
            EXPECT_LE(distance_to_boundary(S.points(), path.back().x), 0.25 * cell)
                << x << "," << y;
            EXPECT_GT(path.back().s, 0);
        }
    }
    EXPECT_GT(traced, 20);
}

TEST(FieldLines, DistanceModeEndsOnTheRecordedLine) {
    // The mapped point of equation 4 lies on the traced line at distance D_M from S.
    const Shape S = demo_shape("blob", test_rect);
    const Warp w = compute_or_fail(S, fast_params());
    const FieldLineTracer tracer(*w.field, pipeline_defaults(SolverKind::fast).trace);
    std::vector<PathPoint> path;
    tracer.to_focus({20, 20}, path);
    ASSERT_GE(path.size(), 2u);
    for (size_t k = 1; k < path.size(); ++k) EXPECT_GT(path[k].s, path[k - 1].s);
    const double end = path.back().s;
    EXPECT_NEAR((FieldLineTracer::point_at(path, end) - path.back().x).norm(), 0, 1e-9);
    EXPECT_NEAR((FieldLineTracer::point_at(path, 0) - Vec2(20, 20)).norm(), 0, 1e-9);
    // Arc length agrees with the polyline's length to well under a pixel.
    double chord = 0;
    for (size_t k = 1; k < path.size(); ++k) chord += (path[k].x - path[k - 1].x).norm();
    EXPECT_NEAR(chord, end, 0.5);
}

TEST(FieldLines, EndOnBoundaryPutsTheEndOnSsOutline) {
    // The field reaches V_S only within a fraction of a cell of ∂S; ended on the outline,
    // every line from a ring of starting points stops on the polygon itself, and its length
    // is the distance along the line to it.
    for (const char* name : {"blob", "kidney", "star"}) {
        const Shape S = demo_shape(name, test_rect);
        const Warp w = compute_or_fail(S, fast_params());
        const FieldLineTracer tracer(*w.field, pipeline_defaults(SolverKind::fast).trace);
        const BoundaryLocator boundary(S.points());
        const double cell = test_rect.width() / (fast_params().field_M - 1);
        std::vector<PathPoint> path;
        double field_off = 0;
        int traced = 0;
        for (int k = 0; k < 72; ++k) {
            const double t = 2 * std::numbers::pi * k / 72;
            const Vec2 p =
                test_rect.clamp(test_rect.center() + Vec2(390 * std::cos(t), 290 * std::sin(t)));
            tracer.to_focus(p, path);
            field_off = std::max(field_off, distance_to_boundary(S.points(), path.back().x));
            FieldLineTracer::end_on_boundary(path, boundary, 3 * cell);
            ++traced;
            EXPECT_LT(distance_to_boundary(S.points(), path.back().x), 1e-6) << name << " " << k;
            for (size_t j = 1; j < path.size(); ++j) {
                EXPECT_GE(path[j].s, path[j - 1].s) << name;
                if (j + 1 < path.size()) {
                    EXPECT_FALSE(S.contains(path[j].x)) << name;
                }
            }
        }
        EXPECT_EQ(traced, 72);
        // Without it the ends would lie off the outline by about this much.
        EXPECT_GT(field_off, 0.05) << name;
    }
}

TEST(FieldLines, BoundaryLocatorFindsTheFirstCrossing) {
    const Shape square = *Shape::make({{0, 0}, {10, 0}, {10, 10}, {0, 10}});
    const BoundaryLocator b(square.points());
    EXPECT_NEAR(b.first_crossing({-5, 5}, {15, 5}).value(), 0.25, 1e-12);
    EXPECT_NEAR(b.first_crossing({15, 5}, {5, 5}).value(), 0.5, 1e-12);
    EXPECT_FALSE(b.first_crossing({2, 2}, {8, 8}).has_value()); // inside throughout
    EXPECT_FALSE(b.first_crossing({-5, -5}, {-1, 20}).has_value());
    EXPECT_NEAR(b.first_crossing({5, -1}, {5, 0}).value(), 1.0, 1e-12); // touching
    EXPECT_TRUE(b.contains({5, 5}));
    EXPECT_FALSE(b.contains({11, 5}));
}
