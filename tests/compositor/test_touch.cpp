// Touch points as pointers of their own (played through `bubblectl touch play`, a touch
// screen of the compositor's making): a long touch at empty table opens the pie menu, a tap
// chooses, and two fingers in two modes work on two bubbles at once.
#include "interaction_helpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace bubbles::test {
namespace {

struct TouchRow {
    int t_ms, touch;
    Point at;
    bool down;
};

void play(Table& t, const std::vector<TouchRow>& rows, const std::string& name) {
    const std::string path = t.s.runtime_dir + "/" + name + ".csv";
    std::ofstream out(path);
    out << "t_ms,touch,x,y,down\n";
    for (const auto& r : rows)
        out << r.t_ms << "," << r.touch << "," << r.at.first << "," << r.at.second << ","
            << (r.down ? 1 : 0) << "\n";
    out.close();
    const CommandResult played = t.s.run(bubblectl() + " touch play " + path);
    ASSERT_EQ(played.status, 0) << played.err;
}

// The finger's open menu, once drawn at the level `path`; null (and a failure) otherwise.
json touch_menu(Table& t, const std::string& who, const std::string& path) {
    json menu;
    EXPECT_TRUE(wait_until(
        [&] {
            const json p = pointer_state(t.s, who);
            if (!p.is_object() || !p.contains("menu") || !p["menu"]["shown"] ||
                p["menu"]["path"] != path)
                return false;
            menu = p["menu"];
            return true;
        },
        10))
        << who << " has no menu at '" << path << "': " << interaction(t.s).dump();
    return menu;
}

// A long touch at `at` opens the finger's menu; taps go down its path to the mode.
void touch_mode(Table& t, int finger, Point at, const std::vector<std::string>& path,
                const std::string& mode) {
    const std::string who = "touch-" + std::to_string(finger);
    play(t, {{0, finger, at, true}, {800, finger, at, true}, {850, finger, at, false}},
         who + "-hold");
    std::string level;
    for (const std::string& label : path) {
        const json menu = touch_menu(t, who, level);
        ASSERT_TRUE(menu.is_object());
        const auto p = item_point(menu, label);
        ASSERT_TRUE(p) << label << " is not in " << menu.dump();
        play(t, {{0, finger, *p, true}, {60, finger, *p, false}}, who + "-tap");
        level += (level.empty() ? "" : "/") + label;
    }
    ASSERT_TRUE(wait_until([&] { return mode_of(t.s, who) == mode; }, 10))
        << interaction(t.s).dump();
}

TEST(Touch, ALongTouchAtEmptyTableOpensTheMenuAndATapChoosesAMode) {
    Table t;
    start_foot(t);
    const auto before = t.s.settled_screenshot("touch-before");
    ASSERT_TRUE(before);
    touch_mode(t, 0, t.empty, {"Delete"}, "delete");
    EXPECT_EQ(mode_of(t.s, "mouse"), "none") << "the mouse was given a mode";
    // A tap on the bubble deletes it; the table shows where it was.
    const Point c = centroid_table(t.bubble);
    play(t, {{0, 0, c, true}, {60, 0, c, false}}, "delete-tap");
    ASSERT_TRUE(t.s.wait_list([](const json& l) { return l.empty(); }, 10)) << t.s.list().dump();
    const auto after = t.s.settled_screenshot("touch-after");
    ASSERT_TRUE(after);
    const int x = int(c.first) - 60, y = int(c.second) - 40;
    EXPECT_NE(before->at(x, y), 0x202830u);
    EXPECT_EQ(after->at(x, y), 0x202830u);
}

TEST(Touch, AShortTouchAtEmptyTableOpensNoMenu) {
    Table t;
    start_foot(t);
    play(t, {{0, 0, t.empty, true}, {100, 0, t.empty, false}}, "short");
    // Once the finger is up no menu can open any more: then none may be open.
    ASSERT_TRUE(wait_until(
        [&] {
            const json p = pointer_state(t.s, "touch-0");
            return p.is_object() && p["touching"] == false;
        },
        10))
        << interaction(t.s).dump();
    EXPECT_FALSE(pointer_state(t.s, "touch-0").contains("menu")) << interaction(t.s).dump();
    EXPECT_EQ(interaction(t.s)["menus_opened"], 0) << interaction(t.s).dump();
}

TEST(Touch, TwoFingersInTwoModesWorkOnTwoBubblesAtOnce) {
    Table t;
    const auto [foot, gtk] = foot_and_gtk(t);
    ASSERT_TRUE(foot.is_object() && gtk.is_object());
    touch_mode(t, 0, t.empty, {"Transform", "Move"}, "move");
    touch_mode(t, 1, {1500, 900}, {"Delete"}, "delete");
    // Finger 0 drags foot's bubble 60 px up while finger 1 taps the GTK bubble away.
    const Point f = centroid_table(foot), g = centroid_table(gtk);
    std::vector<TouchRow> rows;
    for (int i = 0; i <= 6; ++i) rows.push_back({i * 60, 0, {f.first, f.second - 10 * i}, true});
    rows.push_back({150, 1, g, true});
    rows.push_back({210, 1, g, false});
    rows.push_back({420, 0, {f.first, f.second - 60}, false});
    std::sort(rows.begin(), rows.end(),
              [](const TouchRow& a, const TouchRow& b) { return a.t_ms < b.t_ms; });
    play(t, rows, "both");
    const auto done = t.s.wait_list(
        [&](const json& l) {
            return l.size() == 1 && l[0]["app_id"] == "foot" &&
                   std::abs(l[0]["pose"]["y"].get<double>() - foot["pose"]["y"].get<double>() +
                            60) < 1;
        },
        10);
    ASSERT_TRUE(done) << t.s.list().dump() << interaction(t.s).dump();
    const auto shot = t.s.settled_screenshot("two-fingers");
    ASSERT_TRUE(shot);
    EXPECT_EQ(shot->at(int(g.first) - 60, int(g.second) - 40), 0x202830u);
}

} // namespace
} // namespace bubbles::test
