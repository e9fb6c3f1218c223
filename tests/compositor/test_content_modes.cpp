// The modes beyond arrangement: every mode reached by a compound mark, the freeform
// preview, rectangle alignment, grouping, cut and paste, content cycling and annotation,
// each checked on screen as well as in the state.
#include "interaction_helpers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <tuple>

namespace bubbles::test {
namespace {

constexpr uint32_t background = 0x202830;

// The direction (radians, table frame) of item k of n for a menu facing `up`.
double toward(double up, size_t k, size_t n) {
    return up + double(k) * 2 * M_PI / double(n);
}

Point step(Point from, double angle, double length) {
    return {std::round(from.first + length * std::cos(angle)),
            std::round(from.second + length * std::sin(angle))};
}

// Pixels of a colour (each channel within 24) inside a box.
int count_colour(const Image& shot, uint32_t rgb, int x0, int y0, int x1, int y1) {
    int n = 0;
    for (int y = std::max(y0, 0); y < std::min(y1, shot.height); ++y)
        for (int x = std::max(x0, 0); x < std::min(x1, shot.width); ++x) {
            const uint32_t c = shot.at(x, y);
            bool near = true;
            for (int k = 0; k < 24; k += 8)
                near = near && std::abs(int((c >> k) & 0xff) - int((rgb >> k) & 0xff)) <= 24;
            n += near;
        }
    return n;
}

int count_colour(const Image& shot, uint32_t rgb, const json& bubble, int margin = 0) {
    const json& b = bubble["bounds"];
    const int x = int(b["x"].get<double>()), y = int(b["y"].get<double>());
    return count_colour(shot, rgb, x - margin, y - margin,
                        x + int(b["width"].get<double>()) + margin,
                        y + int(b["height"].get<double>()) + margin);
}

// Every bubble's id, group and pose: what a failure shows.
std::string poses(const json& list) {
    json out = json::array();
    for (const auto& b : list) out.push_back({b["id"], b["group"], b["pose"]});
    return out.dump();
}

json by_id(const json& list, uint32_t id) {
    for (const auto& b : list)
        if (b["id"] == id) return b;
    return nullptr;
}

// The menu's levels (as the compositor lists them) and the mode each leaf sets.
struct Leaf {
    size_t item, of;
    std::optional<std::pair<size_t, size_t>> sub;
    std::string mode;
};

const std::vector<Leaf>& every_leaf() {
    static const std::vector<Leaf> leaves = {
        {1, 8, {{0, 4}}, "move"},     {1, 8, {{1, 4}}, "rotate"},    {1, 8, {{2, 4}}, "scale"},
        {1, 8, {{3, 4}}, "push"},     {2, 8, {}, "delete"},          {3, 8, {}, "clone"},
        {4, 8, {{0, 3}}, "focus"},    {4, 8, {{1, 3}}, "potential"}, {4, 8, {{2, 3}}, "align"},
        {5, 8, {{0, 2}}, "trace"},    {5, 8, {{1, 2}}, "freeform"},  {6, 8, {}, "group"},
        {7, 8, {{0, 4}}, "cut"},      {7, 8, {{1, 4}}, "paste"},     {7, 8, {{2, 4}}, "cycle"},
        {7, 8, {{3, 4}}, "annotate"}, {0, 8, {}, "navigate"},
    };
    return leaves;
}

TEST(ContentModes, EveryModeIsReachedByACompoundMarkWithoutTheMenuBeingDrawn) {
    // The menu waits ten seconds before it is drawn for a held press: a step of the virtual
    // pointer that waits for a loaded machine is no press held still.
    Table t("layout off\nedge-scroll off\nmenu-delay 10000\n");
    ASSERT_TRUE(t.s.started()) << t.s.compositor().err();
    const double up = -M_PI / 2; // the menu faces the bottom edge, nearest t.empty
    const json before = interaction(t.s);
    const std::vector<Leaf>& leaves = every_leaf();
    for (const Leaf& leaf : leaves) {
        // Out 100 px toward the top-level item, then (a submenu) 80 px toward its item.
        const Point corner = step(t.empty, toward(up, leaf.item, leaf.of), 100);
        std::ostringstream steps;
        steps << "move " << at(t.empty) << " press 273 move " << at(corner);
        if (leaf.sub)
            steps << " move "
                  << at(step(corner, toward(up, leaf.sub->first, leaf.sub->second), 80));
        steps << " release 273";
        ASSERT_EQ(t.s.pointer(steps.str()).status, 0);
        ASSERT_TRUE(wait_until([&] { return mode_of(t.s, "mouse") == leaf.mode; }, 10))
            << "a mark for " << leaf.mode << ": " << interaction(t.s).dump();
        EXPECT_FALSE(pointer_state(t.s, "mouse").contains("menu")) << leaf.mode;
    }
    const json after = interaction(t.s);
    EXPECT_EQ(after["marks"].get<int>() - before["marks"].get<int>(), int(leaves.size()));
    EXPECT_EQ(after["menus_drawn"], before["menus_drawn"]) << "a mark drew the menu";
    // A mark that stops where it turned into a submenu shows that submenu there.
    const Point corner = step(t.empty, toward(up, 1, 8), 100);
    ASSERT_EQ(t.s.pointer("move " + at(t.empty) + " press 273 move " + at(corner) + " release 273")
                  .status,
              0);
    const json sub = wait_menu_at(t, "Transform");
    ASSERT_TRUE(sub.is_object());
    EXPECT_NEAR(sub["x"].get<double>(), corner.first, 0.5);
    EXPECT_NEAR(sub["y"].get<double>(), corner.second, 0.5);
    EXPECT_TRUE(sub["shown"]);
}

// A laser's script: its point at each time, the trigger held or not.
void laser_script(Table& t, const std::vector<std::tuple<int, Point, bool>>& rows,
                  const std::string& name) {
    const std::string path = t.s.runtime_dir + "/" + name + ".csv";
    std::ofstream out(path);
    out << "t_ms,laser,x,y,button\n";
    for (const auto& [ms, at, held] : rows)
        out << ms << ",1," << at.first << "," << at.second << "," << (held ? 1 : 0) << "\n";
    out.close();
    const CommandResult played = t.s.run(bubblectl() + " laser play " + path);
    ASSERT_EQ(played.status, 0) << played.err;
}

TEST(ContentModes, ALaserReachesEveryModeByItsMarkAndByItsMenuPath) {
    // A bubble on the table: on a bare one a laser's trigger moved that far traces instead.
    Table t;
    start_foot(t);
    // Near the top edge: the laser's menu faces that edge, up pointing down the table.
    const Point e{1500, 120};
    const double up = M_PI / 2;
    for (const Leaf& leaf : every_leaf()) {
        const Point corner = step(e, toward(up, leaf.item, leaf.of), 100);
        std::vector<std::tuple<int, Point, bool>> rows = {{0, e, false}, {40, e, true}};
        rows.push_back({80, corner, true});
        Point end = corner;
        if (leaf.sub) {
            end = step(corner, toward(up, leaf.sub->first, leaf.sub->second), 80);
            rows.push_back({120, end, true});
        }
        rows.push_back({160, end, false});
        rows.push_back({3000, end, false}); // the laser stays, so that its mode can be read
        // In trace mode a laser's trigger moved away traces: out of it first by pointing (a
        // pull let go at once opens the menu drawn, a pull on Navigate, straight up, chooses).
        if (mode_of(t.s, "laser-1") == "trace") {
            const Point navigate = step(e, toward(up, 0, 8), 100);
            laser_script(t,
                         {{0, e, false},
                          {40, e, true},
                          {80, e, false},
                          {300, navigate, false},
                          {340, navigate, true},
                          {380, navigate, false},
                          {3000, navigate, false}},
                         "out-of-trace");
            ASSERT_TRUE(wait_until([&] { return mode_of(t.s, "laser-1") == "navigate"; }, 10))
                << interaction(t.s).dump();
        }
        const int marks = interaction(t.s)["marks"];
        laser_script(t, rows, "mark-" + leaf.mode);
        ASSERT_TRUE(wait_until(
            [&] {
                return interaction(t.s)["marks"].get<int>() > marks &&
                       mode_of(t.s, "laser-1") == leaf.mode;
            },
            10))
            << "a laser's mark for " << leaf.mode << ": " << interaction(t.s).dump();
    }
    // By the menu path, in one script (a new script's lasers are new lasers): a trigger
    // pulled and let go at once opens the menu drawn; pulls on its items go down the path
    // (a submenu opens in place, so the items' places are known).
    for (const Leaf& leaf : every_leaf()) {
        std::vector<std::pair<size_t, size_t>> items = {{leaf.item, leaf.of}};
        if (leaf.sub) items.push_back(*leaf.sub);
        const json before = interaction(t.s);
        std::vector<std::tuple<int, Point, bool>> rows = {
            {0, e, false}, {40, e, true}, {80, e, false}};
        int ms = 300;
        Point last = e;
        for (const auto& [k, n] : items) {
            last = step(e, toward(up, k, n), 100);
            rows.push_back({ms, last, false});
            rows.push_back({ms + 40, last, true});
            rows.push_back({ms + 80, last, false});
            ms += 300;
        }
        rows.push_back({ms + 3000, last, false});
        laser_script(t, rows, "path-" + leaf.mode);
        // Chosen on a drawn menu (a new laser starts in navigate mode: the count tells).
        ASSERT_TRUE(wait_until(
            [&] {
                return interaction(t.s)["menus_drawn"].get<int>() >
                           before["menus_drawn"].get<int>() &&
                       mode_of(t.s, "laser-1") == leaf.mode &&
                       pointer_state(t.s, "laser-1").is_object() &&
                       !pointer_state(t.s, "laser-1").contains("menu");
            },
            10))
            << "a laser's path to " << leaf.mode << ": " << interaction(t.s).dump();
    }
}

TEST(ContentModes, AFreeformDragPreviewsOnAReducedGridAndCommitsTheFullWarpOnRelease) {
    Table t;
    start_gtk(t);
    set_mode(t, "Shape/Freeform", "freeform");
    const Point l0 = right_of_shape(t.bubble);
    const auto before = t.s.settled_screenshot("preview-before");
    ASSERT_TRUE(before);
    // Pressed and moved 50 px, not let go: the preview shows, the shape is not committed.
    ASSERT_EQ(t.s.pointer("move " + at(l0) + " press 272 move " + at({l0.first + 25, l0.second}) +
                          " move " + at({l0.first + 50, l0.second}))
                  .status,
              0);
    const auto previewing = t.s.wait_list(
        [](const json& l) { return l.size() == 1 && l[0]["previewing"] == true; }, 10);
    ASSERT_TRUE(previewing) << t.s.list().dump();
    const json& p = (*previewing)[0];
    EXPECT_EQ(p["shape"], t.bubble["shape"]) << "the preview was committed";
    EXPECT_LT(p["grid"][0].get<int>(), t.bubble["grid"][0].get<int>());
    EXPECT_LT(p["grid"][1].get<int>(), t.bubble["grid"][1].get<int>());
    const auto during = t.s.settled_screenshot("preview-during");
    ASSERT_TRUE(during);
    // The preview changes 16 % of the bubble's box.
    EXPECT_GT(changed_share(*before, *during, t.bubble), 0.08) << "the preview does not show";
    // Let go: the full warp of the committed shape.
    ASSERT_EQ(t.s.pointer("move " + at({l0.first + 50, l0.second}) + " release 272").status, 0);
    const auto committed = t.s.wait_list(
        [&](const json& l) {
            return l.size() == 1 && l[0]["previewing"] == false &&
                   l[0]["shape"] != t.bubble["shape"];
        },
        10);
    ASSERT_TRUE(committed) << t.s.list().dump();
    EXPECT_EQ((*committed)[0]["grid"], t.bubble["grid"]);
}

TEST(ContentModes, AlignMovesTheContentUnderSAndTurnsItAboutS) {
    Table t;
    start_gtk(t);
    set_mode(t, "View/Align", "align");
    const Point c = shape_centre(t.bubble);
    const Point q{c.first + 40, c.second}; // in S, beside its centre
    const auto content = [&](Point at) -> Point {
        const auto m = t.s.map(t.id, at.first, at.second);
        EXPECT_TRUE(m && m->is_object()) << at.first << "," << at.second;
        if (!m || !m->is_object()) return {NAN, NAN};
        return {(*m)["content_x"].get<double>(), (*m)["content_y"].get<double>()};
    };
    const Point c0 = content(c);
    const auto before = t.s.settled_screenshot("align-before");
    // Taken inside S and drawn 60 px left: the content goes with the pointer, S stays.
    drag(t, {c, {c.first - 20, c.second}, {c.first - 40, c.second}, {c.first - 60, c.second}});
    const auto moved = t.s.wait_list(
        [&](const json& l) { return l.size() == 1 && l[0]["shape"] != t.bubble["shape"]; }, 10);
    ASSERT_TRUE(moved) << poses(t.s.list());
    const Point c1 = content(c);
    EXPECT_NEAR(c1.first - c0.first, 60, 3);
    EXPECT_NEAR(c1.second - c0.second, 0, 3);
    const Point still = shape_centre((*moved)[0]);
    EXPECT_NEAR(still.first, c.first, 1);
    EXPECT_NEAR(still.second, c.second, 1);
    const auto shifted = t.s.settled_screenshot("align-moved");
    ASSERT_TRUE(before && shifted);
    EXPECT_GT(changed_share(*before, *shifted, t.bubble), 0.05);
    // Taken in the ring and swept 30° clockwise about S's centre: the content turns with it.
    double r = 0;
    for (double d = 60; d < 400 && r == 0; d += 5) {
        const auto m = t.s.map(t.id, c.first, c.second - d);
        if (m && m->is_object() && (*m)["region"] == "C") r = d + 10;
    }
    ASSERT_GT(r, 0) << "no ring above S's centre";
    const Point u0{content(q).first - c1.first, content(q).second - c1.second};
    std::vector<Point> arc;
    for (int i = 0; i <= 6; ++i) {
        const double a = -M_PI / 2 + i * M_PI / 36;
        arc.push_back(
            {std::round(c.first + r * std::cos(a)), std::round(c.second + r * std::sin(a))});
    }
    drag(t, arc);
    ASSERT_TRUE(t.s.wait_list(
        [&](const json& l) { return l.size() == 1 && l[0]["shape"] != (*moved)[0]["shape"]; }, 10));
    const Point c2 = content(c), q2 = content(q);
    const Point u1{q2.first - c2.first, q2.second - c2.second};
    // What lies right of the centre now came from 30° anticlockwise of it.
    const double turned = std::atan2(u0.first * u1.second - u0.second * u1.first,
                                     u0.first * u1.first + u0.second * u1.second);
    EXPECT_NEAR(turned * 180 / M_PI, -30, 3);
    EXPECT_NEAR(std::hypot(u1.first, u1.second), std::hypot(u0.first, u0.second), 2);
    const auto after = t.s.settled_screenshot("align-turned");
    ASSERT_TRUE(after);
    EXPECT_GT(changed_share(*shifted, *after, t.bubble), 0.05);
}

TEST(ContentModes, GroupMarksBubblesBondsThemAndAClickAtEmptyTableEndsTheGroup) {
    Table t("edge-scroll off\n"); // the layout engine on: it holds the bonds
    auto [foot, gtk] = foot_and_gtk(t);
    ASSERT_TRUE(foot.is_object() && gtk.is_object());
    const uint32_t a = foot["id"], b = gtk["id"];
    set_mode(t, "Group", "group");
    constexpr uint32_t mark = 0xff8c1a;
    const auto none = t.s.settled_screenshot("group-none");
    ASSERT_TRUE(none);
    EXPECT_LT(count_colour(*none, mark, 0, 0, none->width, none->height), 20);
    // Marked, a bubble is ringed with dots; two marked are bonded.
    json l = t.s.list();
    ASSERT_EQ(
        t.s.click_at(centroid_table(by_id(l, a)).first, centroid_table(by_id(l, a)).second).status,
        0);
    ASSERT_TRUE(wait_until([&] { return pointer_state(t.s, "mouse")["marked"].size() == 1; }, 10));
    auto one = t.s.settled_screenshot("group-one");
    ASSERT_TRUE(one);
    l = t.s.list();
    EXPECT_GT(count_colour(*one, mark, by_id(l, a), 4), 40) << "the mark does not show";
    EXPECT_LT(count_colour(*one, mark, by_id(l, b), -4), 20);
    ASSERT_EQ(
        t.s.click_at(centroid_table(by_id(l, b)).first, centroid_table(by_id(l, b)).second).status,
        0);
    const auto grouped = t.s.wait_list(
        [&](const json& l2) { return by_id(l2, a)["group"] == json::array({b}); }, 10);
    ASSERT_TRUE(grouped) << poses(t.s.list());
    EXPECT_EQ(by_id(*grouped, b)["group"], json::array({a}));
    const auto two = t.s.settled_screenshot("group-two");
    ASSERT_TRUE(two);
    l = t.s.list();
    EXPECT_GT(count_colour(*two, mark, by_id(l, b), 4), 40);
    // A marked bubble clicked again leaves the group; clicked once more it is back in.
    const Point cb = centroid_table(by_id(l, b));
    ASSERT_EQ(t.s.click_at(cb.first, cb.second).status, 0);
    ASSERT_TRUE(t.s.wait_list([&](const json& l2) { return by_id(l2, a)["group"].empty(); }, 10))
        << poses(t.s.list());
    ASSERT_EQ(t.s.click_at(cb.first, cb.second).status, 0);
    ASSERT_TRUE(t.s.wait_list(
        [&](const json& l2) { return by_id(l2, a)["group"] == json::array({b}); }, 10))
        << poses(t.s.list());
    // A click at empty table ends the marking; the bond stays.
    ASSERT_EQ(t.s.click_at(1800, 1000).status, 0);
    ASSERT_TRUE(wait_until([&] { return pointer_state(t.s, "mouse")["marked"].empty(); }, 10));
    const auto ended = t.s.settled_screenshot("group-ended");
    ASSERT_TRUE(ended);
    EXPECT_LT(count_colour(*ended, mark, 0, 0, ended->width, ended->height), 20);
    EXPECT_EQ(by_id(t.s.list(), b)["group"], json::array({a}));
}

TEST(ContentModes, CutTakesTheBubbleOffAndPastePutsItWhereClicked) {
    Table t;
    start_gtk(t);
    set_mode(t, "Content/Cut", "cut");
    const Point c = centroid_table(t.bubble);
    const auto before = t.s.settled_screenshot("cut-before");
    ASSERT_TRUE(before);
    ASSERT_EQ(t.s.click_at(c.first, c.second).status, 0);
    ASSERT_TRUE(t.s.wait_list([](const json& l) { return l.empty(); }, 10)) << t.s.list().dump();
    const auto cut = t.s.settled_screenshot("cut-after");
    ASSERT_TRUE(cut);
    const int x = int(c.first) - 60, y = int(c.second) - 40;
    EXPECT_NE(before->at(x, y), background);
    EXPECT_EQ(cut->at(x, y), background);
    // Pasted with a click far from where it was: it shows there.
    set_mode(t, "Content/Paste", "paste");
    const Point to{c.first > 960 ? 500.0 : 1420.0, 480};
    ASSERT_EQ(t.s.click_at(to.first, to.second).status, 0);
    const auto pasted = t.s.wait_list(
        [](const json& l) { return l.size() == 1 && l[0]["outline"].is_array(); }, 10);
    ASSERT_TRUE(pasted) << t.s.list().dump();
    const Point now = shape_centre((*pasted)[0]);
    EXPECT_NEAR(now.first, to.first, 10);
    EXPECT_NEAR(now.second, to.second, 10);
    const auto after = t.s.settled_screenshot("paste-after");
    ASSERT_TRUE(after);
    EXPECT_EQ(cut->at(int(to.first) - 60, int(to.second) - 40), background);
    EXPECT_GT(differing(*cut, *after, {to.first - 60, to.second - 40}, 30), 1500);
}

TEST(ContentModes, CycleShowsTheNextContentInTheClickedBubble) {
    Table t;
    auto [foot, gtk] = foot_and_gtk(t);
    ASSERT_TRUE(foot.is_object() && gtk.is_object());
    set_mode(t, "Content/Cycle", "cycle");
    const auto before = t.s.settled_screenshot("cycle-before");
    ASSERT_TRUE(before);
    const Point c = centroid_table(foot);
    ASSERT_EQ(t.s.click_at(c.first, c.second).status, 0);
    const auto cycled = t.s.wait_list(
        [&](const json& l) {
            const json b = by_id(l, foot["id"]);
            return b.is_object() && b["app_id"] == "gtk-buttons" && b["outline"].is_array();
        },
        10);
    ASSERT_TRUE(cycled) << t.s.list().dump();
    const auto after = t.s.settled_screenshot("cycle-after");
    ASSERT_TRUE(after);
    EXPECT_GT(changed_share(*before, *after, foot), 0.2);
}

TEST(ContentModes, AnnotateDrawsAStrokeThatShowsOnEveryBubbleOfTheContent) {
    Table t;
    start_gtk(t);
    set_mode(t, "Content/Annotate", "annotate");
    const Point c = centroid_table(t.bubble);
    constexpr uint32_t ink = 0xffb000;
    const auto before = t.s.settled_screenshot("annotate-before");
    ASSERT_TRUE(before);
    const int already = count_colour(*before, ink, t.bubble);
    std::vector<Point> stroke;
    for (int i = -8; i <= 8; ++i) stroke.push_back({c.first + 10 * i, c.second + 3 * i});
    drag(t, stroke);
    const auto drawn =
        t.s.wait_list([](const json& l) { return l.size() == 1 && l[0]["annotations"] == 1; }, 10);
    ASSERT_TRUE(drawn) << t.s.list().dump();
    const auto after = t.s.settled_screenshot("annotate-after");
    ASSERT_TRUE(after);
    EXPECT_GT(count_colour(*after, ink, t.bubble) - already, 200) << "the stroke does not show";
    // A clone of the bubble shows the stroke too.
    const CommandResult cloned = t.s.run(bubblectl() + " clone " + std::to_string(t.id) + " " +
                                         std::to_string(int(c.first > 960 ? 480 : 1440)) + " 540");
    ASSERT_EQ(cloned.status, 0) << cloned.err;
    const auto two = t.s.wait_list([](const json& l) { return l.size() == 2; }, 10);
    ASSERT_TRUE(two);
    const json copy = (*two)[0]["id"] == t.id ? (*two)[1] : (*two)[0];
    const auto shot = t.s.settled_screenshot("annotate-clone");
    ASSERT_TRUE(shot);
    EXPECT_GT(count_colour(*shot, ink, copy) - count_colour(*before, ink, copy), 200);
}

} // namespace
} // namespace bubbles::test
