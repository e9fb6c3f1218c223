// The discretised potential field: its boundary treatment and both solvers on it.
#include "warp/multigrid_solver.hpp"
#include "warp/potential_field.hpp"
#include "warp/sor_solver.hpp"

#include <gtest/gtest.h>
#include <numbers>

using namespace bubbles::warp;

namespace {

std::vector<double> solve(const Shape& S, const GridGeometry& g,
                          SolverKind kind = SolverKind::fast) {
    const FieldSystem system(S, g);
    std::vector<double> u(g.size(), 0.0);
    auto solver = make_solver(kind);
    const SolveStats st = solver->solve(S, system, u, 1e-11, 100000);
    EXPECT_LE(st.relative_residual, 1e-11);
    return PotentialField(system, u).values();
}

Shape circle(Vec2 c, double r) {
    Polygon p;
    for (int k = 0; k < 128; ++k) {
        const double t = 2 * std::numbers::pi * k / 128;
        p.emplace_back(c.x() + r * std::cos(t), c.y() + r * std::sin(t));
    }
    return *Shape::make(p);
}

} // namespace

TEST(PotentialField, ShapesThroughGridNodesAreNoSpecialCase) {
    // 1-px cells, so the shapes' edges and corners lie exactly on grid lines and nodes.
    // Moving S by a hair must move the field by a hair. The one exception is a convex
    // corner of S that sits on a node: the hair decides whether that node is in S or just
    // outside it, where the five-point stencil does not see S diagonally, so the node
    // changes by a few percent of V_S and its neighbours by less.
    const GridGeometry g(100, 75, Rect::from_size(99, 74));
    struct Case {
        Polygon outline;
        double bound;
    };
    const Case cases[] = {
        {{{50, 10}, {75, 37}, {50, 64}, {25, 37}}, 1e-3}, // edges through nodes
        {{{30, 20}, {70, 20}, {70, 50}, {30, 50}}, 0.1},  // and corners on them
    };
    for (const Case& c : cases) {
        const Shape S = *Shape::make(c.outline);
        const auto exact = solve(S, g);
        for (const Vec2& hair : {Vec2(1e-7, 1e-7), Vec2(-1e-7, -1e-7), Vec2(1e-7, -1e-7)}) {
            const auto nudged = solve(S.translated(hair), g);
            double worst = 0;
            for (size_t k = 0; k < exact.size(); ++k)
                worst = std::max(worst, std::abs(exact[k] - nudged[k]));
            EXPECT_LT(worst, c.bound * (V_S - V_R));
        }
    }
}

TEST(PotentialField, FocusBoundaryIsResolvedBelowACell) {
    // Slide a circle towards a probe point by quarter cells: with ∂S at sub-cell accuracy
    // the potential there rises at every step (a staircase boundary would stand still
    // between whole cells).
    const GridGeometry g(100, 75, Rect::from_size(800, 600));
    const Vec2 probe(460, 300);
    double last = -1;
    for (int q = 0; q <= 8; ++q) {
        const Shape S = circle({400 + q * g.hx / 4, 300}, 40);
        const FieldSystem system(S, g);
        std::vector<double> u(g.size(), 0.0);
        MultigridSolver().solve(S, system, u, 1e-11, 1000);
        const double V = PotentialField(system, u).potential(probe);
        EXPECT_GT(V, last + 1e-6 * (V_S - V_R)) << "shift " << q << "/4 cell";
        last = V;
    }
}

TEST(PotentialField, BothSolversFindTheSameDiscreteField) {
    const GridGeometry g(80, 60, Rect::from_size(800, 600));
    const Shape S = demo_shape("kidney", Rect::from_size(800, 600));
    const auto fast = solve(S, g, SolverKind::fast);
    const auto paper = solve(S, g, SolverKind::paper);
    for (size_t k = 0; k < fast.size(); ++k) EXPECT_NEAR(fast[k], paper[k], 1e-8);
}

TEST(PotentialField, InterpolantReachesVSOnTheFocusBoundary) {
    const Rect R = Rect::from_size(800, 600);
    const GridGeometry g(100, 75, R);
    for (const char* name : {"blob", "kidney", "star"}) {
        const Shape S = demo_shape(name, R);
        const FieldSystem system(S, g);
        std::vector<double> u(g.size(), 0.0);
        MultigridSolver().solve(S, system, u, 1e-10, 1000);
        const PotentialField field(system, u);
        // At every vertex of ∂S the extended potential is V_S to within a quarter of what
        // it changes across one cell there: the focus boundary the tracer sees lies within
        // a quarter cell of the real one.
        for (const Vec2& p : S.points()) {
            const FieldSample s = field.sample(p);
            EXPECT_LE(std::abs(s.V - V_S), 0.25 * s.gradient.norm() * g.hx) << name;
        }
    }
}
