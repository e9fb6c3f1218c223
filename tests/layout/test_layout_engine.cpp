#include "compositor/layout/room_finder.hpp"
#include "layout_test_support.hpp"

#include <gtest/gtest.h>

using namespace bubbles;
using namespace bubbles::layout;
using namespace bubbles::layout::testing;

namespace {

const warp::Rect table{0, 0, 1920, 1080};

double max_extent(const Polygon& outline) {
    const warp::Rect b = warp::bounding_box(outline);
    return std::max(b.width(), b.height());
}

} // namespace

TEST(ObstacleField, ContoursLeaveFreeSurfaceToTheRight) {
    // An obstacle with a free hole in it, at half the table's resolution.
    const auto mask = mask_file(table, 960, 540, {{200, 200, 800, 700}}, "ring");
    sensing::ObstacleMask holed = mask;
    cv::rectangle(holed.pixels, cv::Point(200, 200), cv::Point(300, 250), cv::Scalar(0),
                  cv::FILLED);
    const ObstacleField field(holed, 8);
    ASSERT_EQ(field.contours().size(), 2u);
    int outer = 0, hole = 0;
    for (const Polygon& c : field.contours()) (warp::signed_area(c) > 0 ? outer : hole)++;
    EXPECT_EQ(outer, 1);
    EXPECT_EQ(hole, 1);
    // The outer contour sits the margin outside the obstacle.
    for (const Polygon& c : field.contours())
        if (warp::signed_area(c) > 0) {
            const warp::Rect b = warp::bounding_box(c);
            EXPECT_NEAR(b.x0, 192, 3);
            EXPECT_NEAR(b.x1, 808, 3);
        }
    EXPECT_EQ(field.depth({100, 100}), 0);
    EXPECT_GT(field.depth({250, 450}), 50);
    // Nearest free surface from just inside the left edge is to the left.
    const Vec2 e = field.escape({230, 450});
    EXPECT_LT(e.x(), -0.9);
}

TEST(LayoutEngine, ABubblePlacedOnAnObstacleIsOffItWithinTwoSeconds) {
    const auto mask = mask_file(table, 640, 360, {{600, 300, 1300, 800}}, "block");
    for (const char* shape : {"blob", "kidney", "star"}) {
        SCOPED_TRACE(shape);
        LayoutEngine engine;
        engine.set_table(table);
        engine.set_obstacles(std::make_shared<ObstacleField>(mask, engine.params().margin));
        const Polygon outline = bubble_outline(shape, 400, 300);
        ASSERT_TRUE(engine.set_body(1, outline, {{800, 450}, 0}));
        ASSERT_GE(obstacle_overlap(engine.outline(1), mask), 2);
        double t = 0;
        while (t < 2.0 && obstacle_overlap(engine.outline(1), mask) > 1) {
            for (int i = 0; i < 12; ++i) engine.step();
            t += 12 * engine.params().step;
        }
        EXPECT_LE(obstacle_overlap(engine.outline(1), mask), 1.0) << "after " << t << " s";
        EXPECT_LT(t, 2.0);
        settle(engine, 10);
        EXPECT_TRUE(engine.at_rest());
        EXPECT_LE(obstacle_overlap(engine.outline(1), mask), 1.0);
    }
}

TEST(LayoutEngine, AtRestNoBubbleOverlapsAnObstacleOrAnother) {
    // A cluttered table: a book, a cup, a strip of shadow, at a camera's resolution.
    const auto mask = mask_file(
        table, 640, 480, {{300, 250, 700, 650}, {1300, 150, 1450, 300}, {1000, 700, 1920, 800}},
        "clutter");
    LayoutEngine engine;
    engine.set_table(table);
    engine.set_obstacles(std::make_shared<ObstacleField>(mask, engine.params().margin));
    const char* shapes[] = {"blob", "kidney", "star"};
    // Eight bubbles dropped on top of each other and of the clutter.
    for (uint32_t id = 1; id <= 8; ++id) {
        const Polygon o = bubble_outline(shapes[id % 3], 300 + 20 * id, 220 + 10 * id);
        ASSERT_TRUE(engine.set_body(id, o, {{500.0 + 90 * id, 400.0 + 30 * (id % 3)}, 0}));
    }
    const double t = settle(engine, 30);
    draw_layout("layout-clutter", mask, engine, {1, 2, 3, 4, 5, 6, 7, 8});
    EXPECT_TRUE(engine.at_rest()) << "still moving after " << t << " s";
    for (uint32_t a = 1; a <= 8; ++a) {
        const Polygon oa = engine.outline(a);
        EXPECT_LE(obstacle_overlap(oa, mask), 1.0) << "bubble " << a;
        for (const Vec2& p : oa) EXPECT_TRUE(table.contains(p, 1.0)) << "bubble " << a;
        for (uint32_t b = a + 1; b <= 8; ++b)
            EXPECT_LE(bubble_overlap(oa, engine.outline(b)), 1.0) << a << " and " << b;
    }
}

TEST(LayoutEngine, GroupedBubblesEndWithinTheirBondLength) {
    LayoutEngine engine;
    engine.set_table(table);
    ASSERT_TRUE(engine.set_body(1, bubble_outline("blob", 300, 200), {{300, 300}, 0}));
    ASSERT_TRUE(engine.set_body(2, bubble_outline("kidney", 300, 200), {{1500, 800}, 0}));
    ASSERT_TRUE(engine.set_body(3, bubble_outline("star", 200, 200), {{300, 850}, 0}));
    settle(engine, 5);
    const double apart = engine.distance(1, 2);
    ASSERT_GT(apart, 500);
    engine.group({1, 2});
    EXPECT_EQ(engine.group_of(1), std::vector<uint32_t>{2});
    settle(engine, 30);
    EXPECT_TRUE(engine.at_rest());
    EXPECT_LE(engine.distance(1, 2), engine.params().bond_length + 1);
    EXPECT_GT(engine.distance(1, 2), 0); // gathered, not overlapping
    // The bubble outside the group stayed where it was.
    EXPECT_NEAR(engine.pose(3).position.x(), 300, 1);
    EXPECT_NEAR(engine.pose(3).position.y(), 850, 1);
    // Ungrouped, a push takes one away and nothing pulls it back.
    engine.ungroup(1);
    EXPECT_TRUE(engine.group_of(2).empty());
    engine.push(2, {1500, 0});
    settle(engine, 30);
    EXPECT_GT(engine.distance(1, 2), 200);
}

TEST(LayoutEngine, APushedBubbleStopsAtTheTableEdge) {
    LayoutEngine engine;
    engine.set_table(table);
    const Polygon outline = bubble_outline("blob", 300, 200);
    ASSERT_TRUE(engine.set_body(1, outline, {{960, 540}, 0}));
    settle(engine, 2);
    for (const Vec2& v : {Vec2(1e5, 0), Vec2(0, -1e5), Vec2(-1e5, 3e4), Vec2(2e4, 2e4)}) {
        engine.push(1, v);
        EXPECT_NEAR(engine.velocity(1).norm(), engine.params().max_speed, 1);
        for (int i = 0; i < 1200 && !engine.at_rest(); ++i) {
            engine.step();
            for (const Vec2& p : engine.outline(1)) ASSERT_TRUE(table.contains(p, 1.0));
        }
        EXPECT_TRUE(engine.at_rest());
    }
}

TEST(LayoutEngine, APushedBubbleNeverTunnelsThroughATenPixelObstacle) {
    // A wall ten pixels thick across the whole table, at full resolution.
    const auto mask = mask_file(table, 1920, 1080, {{1200, 0, 1210, 1080}}, "wall");
    LayoutEngine engine;
    engine.set_table(table);
    engine.set_obstacles(std::make_shared<ObstacleField>(mask, 0));
    const Polygon small = bubble_outline("star", 60, 60);
    ASSERT_LT(max_extent(small), 70);
    for (int trial = 0; trial < 6; ++trial) {
        ASSERT_TRUE(engine.set_body(1, small, {{1100, 200.0 + 120 * trial}, 0}));
        engine.teleport(1, {{1100, 200.0 + 120 * trial}, 0});
        engine.push(1, {1e6, (trial - 3) * 1e5});
        for (int i = 0; i < 600 && !engine.at_rest(); ++i) {
            engine.step();
            for (const Vec2& p : engine.outline(1)) ASSERT_LT(p.x(), 1201) << "trial " << trial;
        }
    }
}

TEST(LayoutEngine, APinnedBubbleStaysAndADraggedOneIsNotFought) {
    LayoutEngine engine;
    engine.set_table(table);
    const Polygon outline = bubble_outline("blob", 300, 200);
    ASSERT_TRUE(engine.set_body(1, outline, {{600, 500}, 0}));
    ASSERT_TRUE(engine.set_body(2, outline, {{1400, 500}, 0}));
    engine.set_pinned(1, true);
    EXPECT_TRUE(engine.pinned(1));
    engine.push(2, {-3000, 0});
    settle(engine, 10);
    EXPECT_EQ(engine.pose(1).position, Vec2(600, 500));
    EXPECT_LE(bubble_overlap(engine.outline(1), engine.outline(2)), 1.0);
    EXPECT_LT(engine.pose(2).position.x(), 1100); // it came over and stopped at the pin

    // Dragged right through the other bubble's place: the drag wins, the other gives way.
    engine.set_pinned(1, false);
    const Vec2 other = engine.pose(2).position;
    for (int i = 0; i <= 120; ++i) {
        engine.drag(1, {{600 + 6.0 * i, 500}, 0});
        engine.step();
        EXPECT_NEAR(engine.pose(1).position.x(), 600 + 6.0 * i, 0.01);
    }
    engine.release(1);
    settle(engine, 10);
    EXPECT_GT((engine.pose(2).position - other).norm(), 50);
    EXPECT_LE(bubble_overlap(engine.outline(1), engine.outline(2)), 1.0);
}

TEST(LayoutEngine, TheSameInputsGiveTheSameLayout) {
    const auto mask = mask_file(table, 640, 360, {{700, 300, 1100, 700}}, "determinism");
    const auto run = [&] {
        LayoutEngine engine;
        engine.set_table(table);
        engine.set_obstacles(std::make_shared<ObstacleField>(mask, 8));
        for (uint32_t id = 1; id <= 5; ++id)
            engine.set_body(id, bubble_outline(id % 2 ? "blob" : "star", 300, 220),
                            {{700.0 + 60 * id, 500}, 0});
        engine.group({1, 2});
        engine.push(3, {900, -400});
        for (int i = 0; i < 600; ++i) engine.step();
        std::vector<Vec2> poses;
        for (uint32_t id = 1; id <= 5; ++id) poses.push_back(engine.pose(id).position);
        return poses;
    };
    EXPECT_EQ(run(), run());
}

TEST(LayoutEngine, ANewMaskTakesEffectAtTheNextStep) {
    LayoutEngine engine;
    engine.set_table(table);
    ASSERT_TRUE(engine.set_body(1, bubble_outline("kidney", 300, 200), {{960, 540}, 0}));
    settle(engine, 3);
    ASSERT_TRUE(engine.at_rest());
    const auto mask = mask_file(table, 640, 360, {{800, 400, 1100, 700}}, "new");
    engine.set_obstacles(std::make_shared<ObstacleField>(mask, 8));
    EXPECT_FALSE(engine.at_rest());
    settle(engine, 10);
    EXPECT_LE(obstacle_overlap(engine.outline(1), mask), 1.0);
    engine.set_obstacles(nullptr);
    EXPECT_EQ(engine.obstacles(), nullptr);
}

TEST(RoomFinder, FindsWhereTheWholeOutlineFits) {
    const Polygon box{{0, 0}, {400, 0}, {400, 300}, {0, 300}}; // the body's origin at a corner
    const RoomFinder empty(table, nullptr, {});
    const auto centre = empty.roomiest(box);
    ASSERT_TRUE(centre);
    EXPECT_NEAR(centre->x() + 200, 960, 17);
    EXPECT_NEAR(centre->y() + 150, 540, 17);

    // The left half taken by a bubble, a block on the right: room is left only top right.
    const auto mask = mask_file(table, 640, 360, {{960, 500, 1920, 1080}}, "room");
    const ObstacleField field(mask, 8);
    const RoomFinder finder(table, &field, {{{0, 0}, {950, 0}, {950, 1080}, {0, 1080}}});
    const auto spot = finder.nearest(box, {0, 0});
    ASSERT_TRUE(spot);
    EXPECT_GE(spot->x(), 950);
    EXPECT_LE(spot->x() + 400, 1920);
    EXPECT_LE(spot->y() + 300, 500);
    const auto roomy = finder.roomiest(box);
    ASSERT_TRUE(roomy);
    EXPECT_GE(roomy->x(), 950);
    EXPECT_LE(roomy->y() + 300, 500);
    // Too big for any free place.
    EXPECT_FALSE(finder.nearest({{0, 0}, {1000, 0}, {1000, 600}, {0, 600}}, {0, 0}));
}
