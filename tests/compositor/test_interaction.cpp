// The interaction layer: the pie menu opened at empty table, modes reached by its paths and
// by marking gestures, and modes doing what they name, checked on screen as well as in the
// state, with the mouse (a virtual pointer) and a laser (a played script).
#include "interaction_helpers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace bubbles::test {
namespace {

TEST(PieMenu, ARightClickAtEmptyTableDrawsItAndAClickFarOutsideRemovesItChangingNothing) {
    Table t;
    start_foot(t);
    const auto before = t.s.settled_screenshot("menu-before");
    ASSERT_TRUE(before);
    const json list_before = t.s.list();
    const json menu = open_menu(t);
    ASSERT_TRUE(menu.is_object());
    EXPECT_EQ(menu["items"].size(), 8u);
    // Facing the bottom edge, the nearest to where it was opened.
    EXPECT_NEAR(menu["up"].get<double>(), -M_PI / 2, 1e-9);
    const auto shown = t.s.screenshot("menu-top-level");
    ASSERT_TRUE(shown);
    const Point centre{menu["x"].get<double>(), menu["y"].get<double>()};
    const double disc = M_PI * 150 * 150;
    EXPECT_GT(differing(*before, *shown, centre, 150), int(0.6 * disc)) << "no menu drawn";
    // A click far outside: the menu goes, and nothing else changes (no focus, no click in
    // foot, no bubble moved).
    ASSERT_EQ(t.s.pointer("move 1750 980 press 272 release 272").status, 0);
    ASSERT_TRUE(wait_until([&] { return !pointer_state(t.s, "mouse").contains("menu"); }, 10));
    const auto after = t.s.settled_screenshot("menu-dismissed");
    ASSERT_TRUE(after);
    EXPECT_LT(differing(*before, *after, centre, 150), int(0.01 * disc)) << "the menu stayed";
    EXPECT_EQ(mode_of(t.s, "mouse"), "navigate");
    const json list_after = t.s.list();
    ASSERT_EQ(list_after.size(), list_before.size());
    EXPECT_EQ(list_after[0]["pose"], list_before[0]["pose"]);
}

TEST(PieMenu, DeleteIsReachedByItsPathAndByItsMarkAndDeletesTheClickedBubble) {
    // A held press draws the menu after ten seconds, not 300 ms: the mark below is not raced
    // by the timer on a loaded machine.
    Table t("layout off\nedge-scroll off\nmenu-delay 10000\n");
    start_foot(t);
    // By the menu path: open, point at Delete.
    choose(t, open_menu(t), "Delete");
    ASSERT_TRUE(wait_until([&] { return mode_of(t.s, "mouse") == "delete"; }, 10));
    // Back to navigate, and then by a mark: press, move towards Delete, release at once.
    choose(t, open_menu(t), "Navigate");
    ASSERT_TRUE(wait_until([&] { return mode_of(t.s, "mouse") == "navigate"; }, 10));
    const json before_mark = interaction(t.s);
    // Delete is the third of eight items from the one straight up: to the right.
    const Point toward{t.empty.first + 80, t.empty.second};
    ASSERT_EQ(t.s.pointer("move " + at(t.empty) + " press 273 move " + at(toward) + " release 273")
                  .status,
              0);
    ASSERT_TRUE(wait_until([&] { return mode_of(t.s, "mouse") == "delete"; }, 10));
    const json after_mark = interaction(t.s);
    EXPECT_EQ(after_mark["marks"], before_mark["marks"].get<int>() + 1);
    EXPECT_EQ(after_mark["menus_drawn"], before_mark["menus_drawn"]) << "a mark drew the menu";
    // In delete mode a click on the bubble deletes it: it is gone from the list and the
    // table shows the background where it was.
    const Point centre = centroid_table(t.bubble);
    const auto shown = t.s.settled_screenshot("delete-before");
    ASSERT_TRUE(shown);
    ASSERT_EQ(t.s.pointer("move " + at(centre) + " press 272 release 272").status, 0);
    ASSERT_TRUE(t.s.wait_list([](const json& l) { return l.empty(); }, 10)) << t.s.list().dump();
    const auto gone = t.s.settled_screenshot("delete-after");
    ASSERT_TRUE(gone);
    // Looked at left of and above the pointer, whose cursor and badge hang below right.
    const int x = int(centre.first) - 60, y = int(centre.second) - 40;
    EXPECT_NE(shown->at(x, y), 0x202830u);
    EXPECT_EQ(gone->at(x, y), 0x202830u);
}

// A press held still at empty table: after the delay the menu is drawn, and let go at its
// centre it stays to be pointed at.
TEST(PieMenu, APressHeldStillDrawsTheMenuOnceTheDelayIsOver) {
    Table t("layout off\nedge-scroll off\nmenu-delay 200\n");
    const json before = interaction(t.s);
    ASSERT_EQ(t.s.pointer("move " + at(t.empty) + " press 273").status, 0);
    ASSERT_TRUE(wait_until(
        [&] {
            const json p = pointer_state(t.s, "mouse");
            return p.is_object() && p.contains("menu") && p["menu"]["shown"] == true;
        },
        10))
        << interaction(t.s).dump();
    EXPECT_EQ(interaction(t.s)["menus_drawn"], before["menus_drawn"].get<int>() + 1);
    ASSERT_EQ(t.s.pointer("release 273").status, 0);
    const json menu = pointer_state(t.s, "mouse")["menu"];
    ASSERT_TRUE(menu.is_object()) << interaction(t.s).dump();
    EXPECT_TRUE(menu["shown"]);
    EXPECT_EQ(interaction(t.s)["marks"], before["marks"]);
}

TEST(PieMenu, ASubmenuOpensInPlaceAndMoveDragsTheBubbleOnScreen) {
    Table t;
    start_foot(t);
    const auto table_shot = t.s.settled_screenshot("menu-transform-before");
    ASSERT_TRUE(table_shot);
    const json top = open_menu(t);
    const auto top_shot = t.s.screenshot("menu-transform-top");
    ASSERT_TRUE(top_shot);
    choose(t, top, "Transform");
    const json sub = wait_menu_at(t, "Transform");
    ASSERT_TRUE(sub.is_object());
    EXPECT_EQ(sub["items"], json({"Move", "Rotate", "Scale", "Push"}));
    EXPECT_EQ(sub["x"], top["x"]);
    // Drawn in the same place, with other items: it differs from the table and from the top
    // level where it shows.
    const auto sub_shot = t.s.settled_screenshot("menu-transform");
    ASSERT_TRUE(sub_shot);
    const Point centre{sub["x"].get<double>(), sub["y"].get<double>()};
    const double disc = M_PI * 150 * 150;
    EXPECT_GT(differing(*table_shot, *sub_shot, centre, 150), int(0.6 * disc))
        << "no submenu drawn";
    EXPECT_GT(differing(*top_shot, *sub_shot, centre, 150), int(0.01 * disc))
        << "the submenu shows the top level's items";
    choose(t, sub, "Move");
    ASSERT_TRUE(wait_until([&] { return mode_of(t.s, "mouse") == "move"; }, 10));
    // Drag the bubble 300 px right: its pose follows, and its pixels with it.
    const Point from = centroid_table(t.bubble);
    const auto before = t.s.settled_screenshot("move-before");
    ASSERT_TRUE(before);
    std::ostringstream drag;
    drag << "move " << at(from) << " press 272";
    for (int i = 1; i <= 10; ++i) drag << " move " << from.first + 30 * i << " " << from.second;
    drag << " release 272";
    ASSERT_EQ(t.s.pointer(drag.str()).status, 0);
    const auto moved = t.s.wait_list(
        [&](const json& l) {
            return l.size() == 1 && std::abs(l[0]["pose"]["x"].get<double>() -
                                             t.bubble["pose"]["x"].get<double>() - 300) < 1;
        },
        10);
    ASSERT_TRUE(moved) << t.s.list().dump();
    EXPECT_NEAR((*moved)[0]["pose"]["y"].get<double>(), t.bubble["pose"]["y"].get<double>(), 1);
    const auto after = t.s.settled_screenshot("move-after");
    ASSERT_TRUE(after);
    // Where the bubble's left part was is background now; where its right edge goes, content.
    const json& b = t.bubble["bounds"];
    const int left = int(b["x"].get<double>() + 40), y = int(from.second);
    EXPECT_NE(before->at(left, y), 0x202830u);
    EXPECT_EQ(after->at(left, y), 0x202830u);
    const int right = int(b["x"].get<double>() + b["width"].get<double>() + 200);
    EXPECT_EQ(before->at(right, y), 0x202830u);
    EXPECT_NE(after->at(right, y), 0x202830u);
}

TEST(PieMenu, ALaserHasAMenuAndAModeOfItsOwnBesideTheMouse) {
    Table t;
    start_foot(t);
    // The mouse goes into move mode.
    choose(t, open_menu(t), "Transform");
    const json transform = wait_menu_at(t, "Transform");
    ASSERT_TRUE(transform.is_object());
    choose(t, transform, "Move");
    ASSERT_TRUE(wait_until([&] { return mode_of(t.s, "mouse") == "move"; }, 10));
    // A laser triggers at empty table near the top edge and marks towards Delete there: its
    // menu faces the top edge, so Delete lies the other way round.
    const Point e{1500, 120};
    const double up = M_PI / 2, a = up + 2 * 2 * M_PI / 8; // Delete, the third of eight
    const Point toward{e.first + 80 * std::cos(a), e.second + 80 * std::sin(a)};
    const std::string script = t.s.runtime_dir + "/mark.csv";
    std::ofstream(script) << "t_ms,laser,x,y,button\n0,1," << e.first << "," << e.second
                          << ",0\n40,1," << e.first << "," << e.second << ",1\n80,1,"
                          << toward.first << "," << toward.second << ",1\n120,1," << toward.first
                          << "," << toward.second << ",0\n2000,1," << toward.first << ","
                          << toward.second << ",0\n";
    const CommandResult played = t.s.run(bubblectl() + " laser play " + script);
    ASSERT_EQ(played.status, 0) << played.err;
    ASSERT_TRUE(wait_until([&] { return mode_of(t.s, "laser-1") == "delete"; }, 10))
        << interaction(t.s).dump();
    EXPECT_EQ(mode_of(t.s, "mouse"), "move");
    EXPECT_EQ(t.s.list().size(), 1u) << "the laser's trigger deleted something";
}

TEST(Modes, RotateTurnsTheBubbleByTheAngleTheDragSweeps) {
    Table t;
    start_gtk(t);
    set_mode(t, "Transform/Rotate", "rotate");
    const Point c = centroid_table(t.bubble);
    const auto before = t.s.settled_screenshot("rotate-before");
    std::vector<Point> arc;
    for (int i = 0; i <= 12; ++i)
        arc.push_back(
            {c.first + 150 * std::cos(i * M_PI / 24), c.second + 150 * std::sin(i * M_PI / 24)});
    drag(t, arc); // a quarter turn, clockwise on screen
    const auto turned = t.s.wait_list(
        [&](const json& l) {
            return l.size() == 1 &&
                   std::abs(l[0]["pose"]["rotation"].get<double>() - M_PI / 2) < 0.1;
        },
        10);
    ASSERT_TRUE(turned) << t.s.list().dump();
    const auto after = t.s.settled_screenshot("rotate-after");
    ASSERT_TRUE(before && after);
    EXPECT_GT(changed_share(*before, *after, t.bubble), 0.3);
    // Undo takes back the whole drag, not just its last motion.
    const CommandResult undone = t.s.run(bubblectl() + " undo " + std::to_string(t.id));
    ASSERT_EQ(undone.status, 0) << undone.err;
    const auto back = t.s.wait_list(
        [&](const json& l) {
            return l.size() == 1 && std::abs(l[0]["pose"]["rotation"].get<double>()) < 1e-9;
        },
        10);
    EXPECT_TRUE(back) << t.s.list()[0]["pose"].dump();
}

TEST(Modes, ScaleGrowsTheBubbleAsTheDragLeavesItsCentre) {
    Table t;
    start_gtk(t);
    set_mode(t, "Transform/Scale", "scale");
    const Point c = centroid_table(t.bubble);
    const auto before = t.s.settled_screenshot("scale-before");
    std::vector<Point> out;
    for (int i = 0; i <= 10; ++i) out.push_back({c.first + 100 + 5 * i, c.second});
    drag(t, out);
    const auto grown = t.s.wait_list(
        [&](const json& l) {
            return l.size() == 1 && std::abs(l[0]["pose"]["scale"].get<double>() - 1.5) < 0.05;
        },
        10);
    ASSERT_TRUE(grown) << t.s.list().dump();
    const auto after = t.s.settled_screenshot("scale-after");
    ASSERT_TRUE(before && after);
    EXPECT_GT(changed_share(*before, *after, (*grown)[0]), 0.3);
}

TEST(Modes, CloneDragsACopyOutWhereTheDragEnds) {
    Table t;
    start_gtk(t);
    set_mode(t, "Clone", "clone");
    const Point c = centroid_table(t.bubble);
    const Point to{c.first, c.second + 330};
    const auto before = t.s.settled_screenshot("clone-before");
    drag(t, {c, {c.first, c.second + 100}, {c.first, c.second + 200}, to});
    const auto two = t.s.wait_list([](const json& l) { return l.size() == 2; }, 10);
    ASSERT_TRUE(two) << t.s.list().dump();
    const Point copy = centroid_table((*two)[1]);
    EXPECT_NEAR(copy.first, to.first, 10);
    EXPECT_NEAR(copy.second, to.second, 10);
    const auto after = t.s.settled_screenshot("clone-after");
    ASSERT_TRUE(before && after);
    // The copy's content shows where the table was bare.
    EXPECT_GT(differing(*before, *after, {to.first - 60, to.second - 40}, 30), 1500);
}

TEST(Modes, FocusAndPotentialChangeTheWarpOnScreen) {
    Table t;
    start_gtk(t);
    const Point c = centroid_table(t.bubble);
    set_mode(t, "View/Focus", "focus");
    auto before = t.s.settled_screenshot("focus-before");
    drag(t, {c, {c.first - 40, c.second}, {c.first - 80, c.second}});
    const auto slid = t.s.wait_list(
        [&](const json& l) {
            return l.size() == 1 && std::abs(l[0]["focus"][0].get<double>() -
                                             t.bubble["focus"][0].get<double>() + 80) < 2;
        },
        10);
    ASSERT_TRUE(slid) << t.s.list().dump();
    auto after = t.s.settled_screenshot("focus-after");
    ASSERT_TRUE(before && after);
    EXPECT_GT(changed_share(*before, *after, t.bubble), 0.05);
    set_mode(t, "View/Potential", "potential");
    before = after;
    const double v0 = (*slid)[0]["vdelta"].get<double>();
    drag(t, {c, {c.first, c.second + 50}, {c.first, c.second + 100}});
    const auto varied = t.s.wait_list(
        [&](const json& l) {
            return l.size() == 1 &&
                   std::abs(l[0]["vdelta"].get<double>() - v0 * std::exp(-100.0 / 150)) < 0.01 * v0;
        },
        10);
    ASSERT_TRUE(varied) << t.s.list().dump() << " from " << v0;
    after = t.s.settled_screenshot("potential-after");
    ASSERT_TRUE(after);
    // V_delta about halved changes 24 % of the bubble's box.
    EXPECT_GT(changed_share(*before, *after, t.bubble), 0.1);
}

TEST(Modes, APushedBubbleFliesOffWithTheFlick) {
    Table t("edge-scroll off\n"); // the layout engine on: it carries the flick on
    start_gtk(t);
    set_mode(t, "Transform/Push", "push");
    const Point c = centroid_table(t.bubble);
    const double x0 = t.bubble["pose"]["x"].get<double>();
    drag(t, {c, {c.first + 30, c.second}, {c.first + 60, c.second}, {c.first + 90, c.second}});
    const auto flown = t.s.wait_list(
        [&](const json& l) { return l.size() == 1 && l[0]["pose"]["x"].get<double>() > x0 + 60; },
        10);
    ASSERT_TRUE(flown) << t.s.list().dump();
    // On screen: where the bubble's left part was is bare table once it has come to rest.
    const json& box = t.bubble["bounds"];
    const int x = int(box["x"].get<double>()) + 30, y = int(c.second);
    const auto rest = t.s.wait_list(
        [&](const json& l) { return l.size() == 1 && l[0]["bounds"]["x"].get<double>() > x + 5; },
        10);
    ASSERT_TRUE(rest) << t.s.list()[0]["bounds"].dump();
    const auto after = t.s.settled_screenshot("push-after");
    ASSERT_TRUE(after);
    EXPECT_EQ(after->at(x, y), 0x202830u);
}

TEST(Modes, TwoPointersInTwoModesWorkOnTwoBubblesAtOnce) {
    Table t;
    start_foot(t);
    Process& app = t.s.spawn(tool("GTK_BUTTONS", "gtk-buttons"));
    const auto two = t.s.wait_list(
        [](const json& l) {
            return l.size() == 2 && l[0]["outline"].is_array() && l[1]["outline"].is_array();
        },
        30);
    ASSERT_TRUE(two) << t.s.compositor().err() << app.err();
    const json foot = (*two)[0]["app_id"] == "foot" ? (*two)[0] : (*two)[1];
    const json gtk = (*two)[0]["app_id"] == "foot" ? (*two)[1] : (*two)[0];
    set_mode(t, "Transform/Move", "move");
    // The mouse takes foot's bubble and holds it, half way through a drag...
    const Point f = centroid_table(foot);
    ASSERT_EQ(
        t.s.pointer("move " + at(f) + " press 272 move " + at({f.first, f.second - 60})).status, 0);
    // ...while a laser, in delete mode by its own mark, deletes the GTK bubble.
    const Point e{1500, 120}, g = centroid_table(gtk);
    const double a = M_PI / 2 + 2 * 2 * M_PI / 8;
    const Point toward{e.first + 80 * std::cos(a), e.second + 80 * std::sin(a)};
    const std::string script = t.s.runtime_dir + "/delete.csv";
    std::ofstream(script) << "t_ms,laser,x,y,button\n0,1," << e.first << "," << e.second
                          << ",0\n40,1," << e.first << "," << e.second << ",1\n80,1,"
                          << toward.first << "," << toward.second << ",1\n120,1," << toward.first
                          << "," << toward.second << ",0\n200,1," << g.first << "," << g.second
                          << ",0\n240,1," << g.first << "," << g.second << ",1\n280,1," << g.first
                          << "," << g.second << ",0\n";
    ASSERT_EQ(t.s.run(bubblectl() + " laser play " + script).status, 0);
    ASSERT_TRUE(t.s.wait_list([](const json& l) { return l.size() == 1; }, 10))
        << t.s.list().dump() << interaction(t.s).dump();
    EXPECT_EQ(mode_of(t.s, "laser-1"), "delete");
    EXPECT_TRUE(pointer_state(t.s, "mouse")["gesture"]) << "the mouse's drag was lost";
    // The mouse lets go where it is: foot's bubble moved up by 60 px, and is still there.
    ASSERT_EQ(t.s.pointer("move " + at({f.first, f.second - 60}) + " release 272").status, 0);
    const auto moved = t.s.wait_list(
        [&](const json& l) {
            return l.size() == 1 && l[0]["app_id"] == "foot" &&
                   std::abs(l[0]["pose"]["y"].get<double>() - foot["pose"]["y"].get<double>() +
                            60) < 1;
        },
        10);
    ASSERT_TRUE(moved) << t.s.list().dump();
    const auto shot = t.s.settled_screenshot("two-pointers");
    ASSERT_TRUE(shot);
    // Where the GTK bubble was, the table is bare.
    EXPECT_EQ(shot->at(int(g.first) - 60, int(g.second) - 40), 0x202830u);
}

TEST(Modes, AClosedCurveTracedOnABareTableBecomesABubbleOfThatArea) {
    Table t;
    ASSERT_TRUE(t.s.started()) << t.s.compositor().err();
    const auto before = t.s.settled_screenshot("trace-before");
    // On a bare table a drag of the mouse traces: a circle of radius 150 about the centre.
    std::vector<Point> circle;
    for (int i = 0; i <= 72; ++i)
        circle.push_back(
            {960 + 150 * std::cos(i * M_PI / 36), 540 + 150 * std::sin(i * M_PI / 36)});
    drag(t, circle);
    const auto made = t.s.wait_list([](const json& l) { return l.size() == 1; }, 10);
    ASSERT_TRUE(made) << t.s.compositor().err();
    const double area = polygon_area((*made)[0]["shape_table"]);
    EXPECT_NEAR(area / (M_PI * 150 * 150), 1.0, 0.05);
    // With no content waiting for a bubble, the new one is a light: white where the table was.
    const auto after = t.s.settled_screenshot("trace-after");
    ASSERT_TRUE(before && after);
    EXPECT_EQ(before->at(900, 500), 0x202830u);
    EXPECT_GT(after->at(900, 500) & 0xff, 0xe0u);
    EXPECT_EQ(mode_of(t.s, "mouse"), "navigate");
}

TEST(Modes, AFreeformDragCommitsWhatBubblectlEditDoesWithTheSamePoints) {
    Table t;
    start_gtk(t);
    set_mode(t, "Shape/Freeform", "freeform");
    // Take S's outline at its rightmost point and pull it 40 px further right.
    const Point l0 = right_of_shape(t.bubble);
    const Point lt{l0.first + 40, l0.second};
    const auto before = t.s.settled_screenshot("freeform-before");
    drag(t, {l0,
             {l0.first + 10, l0.second},
             {l0.first + 20, l0.second},
             {l0.first + 30, l0.second},
             lt});
    const auto edited = t.s.wait_list(
        [&](const json& l) { return l.size() == 1 && l[0]["shape"] != t.bubble["shape"]; }, 10);
    ASSERT_TRUE(edited) << t.s.list().dump();
    const auto after = t.s.settled_screenshot("freeform-after");
    ASSERT_TRUE(before && after);
    // Its outline 40 px further out changes 8 % of the box.
    EXPECT_GT(changed_share(*before, *after, t.bubble), 0.04);
    // Undone, and done again by bubblectl with the same two points: the same shape.
    const std::string ctl = bubblectl(), id = std::to_string(t.id);
    ASSERT_EQ(t.s.run(ctl + " undo " + id).status, 0);
    ASSERT_TRUE(
        t.s.wait_list([&](const json& l) { return l[0]["shape"] == t.bubble["shape"]; }, 10));
    const CommandResult edit = t.s.run(ctl + " edit " + id + " " + at(l0) + " " + at(lt));
    ASSERT_EQ(edit.status, 0) << edit.err;
    const json again = t.s.list();
    ASSERT_EQ(again[0]["shape"].size(), (*edited)[0]["shape"].size());
    for (size_t i = 0; i < again[0]["shape"].size(); ++i)
        for (int k = 0; k < 2; ++k)
            EXPECT_NEAR(again[0]["shape"][i][k].get<double>(),
                        (*edited)[0]["shape"][i][k].get<double>(), 1e-6);
}

} // namespace
} // namespace bubbles::test