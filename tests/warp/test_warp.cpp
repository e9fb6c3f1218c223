#include "warp_test_support.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>

using namespace bubbles::warp;
using namespace bubbles::warp::testing;

namespace {

const char* const shape_names[] = {"blob", "kidney", "star"};

} // namespace

TEST(Warp, PointsInsideSKeepTheirPlace) {
    for (const char* name : shape_names) {
        const Shape S = demo_shape(name, test_rect);
        for (ContextMode mode :
             {ContextMode::potential, ContextMode::distance, ContextMode::convex}) {
            const Warp w =
                compute_or_fail(S, fast_params(mode, mode == ContextMode::potential ? 0.2 : 40));
            const auto content = w.mesh.content_points();
            int inside = 0;
            for (size_t k = 0; k < content.size(); ++k) {
                if (!S.contains(content[k])) continue;
                ++inside;
                EXPECT_EQ(w.mesh.warped()[k], content[k]) << name;
            }
            EXPECT_GT(inside, 100) << name;
        }
    }
}

TEST(Warp, ContinuousAcrossTheFocusBoundary) {
    // On a fine warping grid, vertices just outside ∂S move by little more than their distance
    // to it: the displacement goes to zero at ∂S, so focus and context meet without a seam.
    WarpParams p = fast_params(ContextMode::potential, 0.2);
    p.grid_W = 161;
    p.grid_H = 121;
    for (const char* name : shape_names) {
        const Shape S = demo_shape(name, test_rect);
        const Warp w = compute_or_fail(S, p);
        const auto content = w.mesh.content_points();
        int near = 0;
        for (size_t k = 0; k < content.size(); ++k) {
            if (S.contains(content[k])) continue;
            const double d = distance_to_boundary(S.points(), content[k]);
            if (d > 3) continue;
            ++near;
            EXPECT_LE((w.mesh.warped()[k] - content[k]).norm(), d + 0.5) << name << " d=" << d;
        }
        EXPECT_GT(near, 20) << name;
    }
}

namespace {

// The paper's table-1 fields and grids, each shape as given and moved by one field cell
// (warp-bench's cold and warm cases): the number of folded triangles of each warp.
void expect_no_folds_on_every_benchmark_grid(double V_delta) {
    for (auto [M, N] : {std::pair{80, 60}, {100, 75}, {120, 90}, {160, 120}}) {
        for (auto [W, H] : {std::pair{20, 15}, {40, 30}, {60, 45}}) {
            for (const char* name : shape_names) {
                WarpParams p = fast_params(ContextMode::potential, V_delta);
                p.field_M = M;
                p.field_N = N;
                p.grid_W = W;
                p.grid_H = H;
                const Shape S = demo_shape(name, test_rect);
                const Shape moved = S.translated({test_rect.width() / (M - 1), 0});
                for (const Shape* shape : {&S, &moved}) {
                    const Warp w = compute_or_fail(*shape, p);
                    EXPECT_EQ(w.mesh.flipped_triangles(), 0)
                        << name << (shape == &moved ? " moved" : "") << " V_delta=" << V_delta
                        << " field " << M << "x" << N << " grid " << W << "x" << H;
                }
            }
        }
    }
}

} // namespace

TEST(Warp, NoInvertedTrianglesInPotentialMode) {
    for (double v : {0.05, 0.2, 1.0, 5.0}) expect_no_folds_on_every_benchmark_grid(v);
}

TEST(Warp, NoFoldsAtTheDefaultOnEveryBenchmarkGrid) {
    expect_no_folds_on_every_benchmark_grid(WarpParams{}.V_delta);
}

TEST(Warp, NoInvertedTrianglesInDistanceMode) {
    // Lines end on ∂S itself, and vertices of the narrowest rings' folded sliver triangles
    // slide along their lines (settle_folds). The star still folds below about 640 px: the
    // distance to S along the lines peaks sharply across the bundle of lines that runs into
    // each bay, so the far context lands on curves with notches narrower than a content
    // pixel, which no practical mesh follows (docs/warp.md, "Known limits").
    const std::pair<const char*, std::vector<double>> cases[] = {
        {"blob", {20, 40, 80, 160, 320, 640}},
        {"kidney", {20, 40, 80, 160, 320, 640}},
        {"star", {640, 1280}}};
    for (const auto& [name, widths] : cases) {
        const Shape S = demo_shape(name, test_rect);
        for (double d : widths) {
            const Warp dist = compute_or_fail(S, fast_params(ContextMode::distance, d));
            EXPECT_EQ(dist.mesh.flipped_triangles(), 0) << name << " distance D_delta=" << d;
        }
    }
}

TEST(Warp, HugeVDeltaGivesBackTheRectangle) {
    for (const char* name : shape_names) {
        const Warp w =
            compute_or_fail(demo_shape(name, test_rect), fast_params(ContextMode::potential, 1e6));
        const auto content = w.mesh.content_points();
        for (size_t k = 0; k < content.size(); ++k)
            ASSERT_LE((w.mesh.warped()[k] - content[k]).norm(), 0.5) << name;
    }
}

TEST(Warp, TinyVDeltaClipsToS) {
    // Between the star's arms the potential is so flat that a difference of 1e-4 still lies
    // several pixels from ∂S; the star needs V_delta = 1e-6 to shrink to the 1-px band.
    for (const char* name : shape_names) {
        const Shape S = demo_shape(name, test_rect);
        const double band = 1.0;
        const double V_delta = std::string(name) == "star" ? 1e-6 : 1e-4;
        const Warp w = compute_or_fail(S, fast_params(ContextMode::potential, V_delta));
        for (const Vec2& q : w.mesh.warped()) {
            const bool ok = S.contains(q) || distance_to_boundary(S.points(), q) <= band;
            ASSERT_TRUE(ok) << name << " (" << q.x() << ", " << q.y() << ") is "
                            << distance_to_boundary(S.points(), q) << " px outside S";
        }
    }
}

TEST(Warp, ContextWidthIsConstrainedInDistanceMode) {
    const Shape S = demo_shape("kidney", test_rect);
    const double D_delta = 30;
    const Warp w = compute_or_fail(S, fast_params(ContextMode::distance, D_delta));
    for (const Vec2& q : w.mesh.warped())
        if (!S.contains(q)) {
            EXPECT_LE(distance_to_boundary(S.points(), q), D_delta + 0.5);
        }
}

TEST(Warp, InverseOfForwardIsIdentity) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> ux(0, 800), uy(0, 600);
    for (const char* name : shape_names) {
        for (ContextMode mode : {ContextMode::potential, ContextMode::distance}) {
            if (mode == ContextMode::distance && std::string(name) == "star")
                continue; // folds at 320
            const Warp w =
                compute_or_fail(demo_shape(name, test_rect),
                                fast_params(mode, mode == ContextMode::potential ? 0.05 : 320));
            const InverseLookup inverse(w.mesh);
            int checked = 0;
            for (int k = 0; k < 3000; ++k) {
                const Vec2 p(ux(rng), uy(rng));
                const auto uv = w.mesh.forward(p);
                ASSERT_TRUE(uv.has_value());
                const auto back = inverse.content_at(*uv);
                ASSERT_TRUE(back.has_value()) << name;
                EXPECT_LE((*back - p).norm(), 0.01)
                    << name << " at (" << p.x() << ", " << p.y() << ")";
                ++checked;
            }
            EXPECT_EQ(checked, 3000);
        }
    }
}

TEST(Warp, InverseIsOutsideOffTheBubble) {
    const Warp w =
        compute_or_fail(demo_shape("blob", test_rect), fast_params(ContextMode::potential, 0.05));
    const InverseLookup inverse(w.mesh);
    EXPECT_FALSE(inverse.content_at({2, 2}).has_value()); // a corner of R, far outside ∂C₂
    EXPECT_FALSE(inverse.content_at({-100, 300}).has_value());
    EXPECT_FALSE(inverse.content_at({std::numeric_limits<double>::quiet_NaN(), 3}).has_value());
    const auto centre = inverse.content_at({400, 300});
    ASSERT_TRUE(centre.has_value());
    EXPECT_NEAR(centre->x(), 400, 1e-6);
    EXPECT_NEAR(centre->y(), 300, 1e-6);
}

TEST(Warp, OutlineIsTheWarpedBorderOfR) {
    const Warp w = compute_or_fail(demo_shape("star", test_rect), fast_params());
    const Polygon outline = w.mesh.outline();
    EXPECT_EQ(outline.size(), static_cast<size_t>(2 * (40 - 1) + 2 * (30 - 1)));
    EXPECT_GT(signed_area(outline), 0);
    EXPECT_TRUE(Shape::make(outline).ok()) << "the outline must be a simple polygon";
}

TEST(Warp, BothSolversAgree) {
    const Shape S = demo_shape("kidney", test_rect);
    Warper warper;
    const Warp fast = *warper.compute(S, test_rect, pipeline_defaults(SolverKind::fast));
    WarpParams ref = pipeline_defaults(SolverKind::paper);
    ref.tolerance = 1e-10;
    warper.reset();
    const Warp paper = *warper.compute(S, test_rect, ref);
    const auto& a = fast.field->values();
    const auto& b = paper.field->values();
    double worst = 0;
    for (size_t k = 0; k < a.size(); ++k) {
        EXPECT_GE(a[k], V_R);
        EXPECT_LE(a[k], V_S);
        worst = std::max(worst, std::abs(a[k] - b[k]));
    }
    EXPECT_LT(worst, 1e-4);
}

TEST(Warp, WarmStartAfterAMoveMatchesACold) {
    const Shape S = demo_shape("star", test_rect);
    const Shape moved = S.translated({8, 0});
    Warper warm;
    ASSERT_TRUE(warm.compute(S, test_rect, fast_params()).ok());
    const Warp a = *warm.compute(moved, test_rect, fast_params());
    EXPECT_TRUE(a.stats.warm);
    const Warp b = compute_or_fail(moved, fast_params());
    EXPECT_FALSE(b.stats.warm);
    for (size_t k = 0; k < a.mesh.warped().size(); ++k)
        EXPECT_LE((a.mesh.warped()[k] - b.mesh.warped()[k]).norm(), 0.4);
}

TEST(Warp, ConvexModeMovesAlongRaysFromTheCentre) {
    const Shape S = demo_shape("blob", test_rect);
    const Warp w = compute_or_fail(S, fast_params(ContextMode::convex, 40));
    EXPECT_EQ(w.field, nullptr);
    const Vec2 c = S.centroid();
    const auto content = w.mesh.content_points();
    for (size_t k = 0; k < content.size(); ++k) {
        const Vec2 a = content[k] - c, b = w.mesh.warped()[k] - c;
        if (a.norm() < 1) continue;
        EXPECT_NEAR(cross(a, b) / (a.norm() * b.norm()), 0, 1e-9);
        EXPECT_LE(b.norm(), a.norm() + 1e-9);
    }
}

TEST(Warp, BadParametersAreErrorsNotNumbers) {
    const Shape S = demo_shape("blob", test_rect);
    Warper w;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    for (double v : {0.0, -1.0, nan, inf}) {
        WarpParams p = fast_params();
        p.V_delta = v;
        EXPECT_FALSE(w.compute(S, test_rect, p).ok());
        p = fast_params(ContextMode::distance);
        p.D_delta = v;
        EXPECT_FALSE(w.compute(S, test_rect, p).ok());
    }
    WarpParams p = fast_params();
    p.field_M = 2;
    EXPECT_EQ(w.compute(S, test_rect, p).error().code, ErrorCode::bad_parameter);
    p = fast_params();
    p.grid_W = 1;
    EXPECT_EQ(w.compute(S, test_rect, p).error().code, ErrorCode::bad_parameter);
    EXPECT_EQ(w.compute(S, Rect::from_size(100, 100), fast_params()).error().code,
              ErrorCode::shape_outside_rect);
    EXPECT_EQ(w.compute(S, Rect{0, 0, nan, 600}, fast_params()).error().code, ErrorCode::bad_rect);
}

TEST(Warp, EveryOutputIsFinite) {
    // Extreme but valid inputs: a sliver of a shape, tiny and huge deltas, a tiny field.
    const Shape sliver = *Shape::make({{100, 300}, {700, 299}, {700, 301.5}});
    for (double v : {1e-9, 1e-4, 1.0, 1e12}) {
        for (ContextMode mode :
             {ContextMode::potential, ContextMode::distance, ContextMode::convex}) {
            WarpParams p = fast_params(mode, v);
            p.field_M = 7;
            p.field_N = 5;
            const Warp w = compute_or_fail(sliver, p);
            for (const Vec2& q : w.mesh.warped()) ASSERT_TRUE(is_finite(q));
        }
    }
}

TEST(Warp, RandomShapesAndParametersGiveFiniteMeshesOrErrors) {
    // Random star-shaped outlines anywhere in R (some of them touching or leaving it) and
    // random parameters over their whole valid range: a result is always finite, the
    // inverse lookup never returns a non-finite point, and bad input is an error.
    std::mt19937 rng(2024);
    std::uniform_real_distribution<double> unit(0, 1);
    int computed = 0;
    for (int trial = 0; trial < 60; ++trial) {
        const int n = 3 + static_cast<int>(unit(rng) * 60);
        const Vec2 c(unit(rng) * 800, unit(rng) * 600);
        const double r = 5 + unit(rng) * 300;
        Polygon pts;
        for (int k = 0; k < n; ++k) {
            const double t = 2 * std::numbers::pi * k / n;
            const double rr = r * (0.3 + 0.7 * unit(rng));
            pts.emplace_back(c.x() + rr * std::cos(t), c.y() + rr * std::sin(t));
        }
        auto S = Shape::make(pts);
        if (!S) continue;
        WarpParams p = fast_params(static_cast<ContextMode>(trial % 3), 1);
        p.V_delta = std::pow(10.0, -6 + 12 * unit(rng));
        p.D_delta = std::pow(10.0, -2 + 5 * unit(rng));
        p.field_M = 5 + static_cast<int>(unit(rng) * 120);
        p.field_N = 5 + static_cast<int>(unit(rng) * 90);
        p.grid_W = 2 + static_cast<int>(unit(rng) * 50);
        p.grid_H = 2 + static_cast<int>(unit(rng) * 40);
        Warper w;
        auto result = w.compute(*S, test_rect, p);
        if (!result) {
            EXPECT_EQ(result.error().code, ErrorCode::shape_outside_rect) << result.error().message;
            continue;
        }
        ++computed;
        for (const Vec2& q : result->mesh.warped()) ASSERT_TRUE(is_finite(q)) << "trial " << trial;
        const InverseLookup inverse(result->mesh);
        for (int k = 0; k < 50; ++k) {
            const auto xy = inverse.content_at({unit(rng) * 900 - 50, unit(rng) * 700 - 50});
            if (xy) {
                ASSERT_TRUE(is_finite(*xy));
            }
        }
    }
    EXPECT_GT(computed, 10);
}
