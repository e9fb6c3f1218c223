// The key bindings of the installed configuration (data/config) that run an operation, open
// the menu, reload or end the session, each pressed with real keys (wtype's virtual
// keyboard) and its effect read in the compositor's state and in the picture. The other shipped
// bindings (Super+Return, Super+d, Super+q, Alt+Tab, Super+f, Super+l) are pressed in
// test_session_keys.cpp; the first test here keeps the two lists in step with the file.
#include "harness.hpp"
#include "interaction_helpers.hpp"
#include "picture_checks.hpp"
#include "shipped_config.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>

namespace bubbles::test {
namespace {

constexpr uint32_t table_colour = 0x202830;

// Every shipped binding, and the test that presses it.
const std::map<std::string, std::string> test_of_binding = {
    {"Super+Return", "SessionKeys.SuperReturnOpensATerminalAndSuperQClosesTheFocusedWindow"},
    {"Super+q", "SessionKeys.SuperReturnOpensATerminalAndSuperQClosesTheFocusedWindow"},
    {"Super+d", "SessionKeys.SuperDOpensTheLauncherWhichTakesTheKeyboardAndStartsWhatIsTyped"},
    {"Alt+Tab", "SessionKeys.AltTabGoesThroughTheBubblesAndAltShiftTabBack"},
    {"Alt+Shift+Tab", "SessionKeys.AltTabGoesThroughTheBubblesAndAltShiftTabBack"},
    {"Super+f", "SessionKeys.SuperFShowsTheFocusedBubbleAsItsWholeWindowAndAgainWarpsItBack"},
    {"Super+l", "SessionKeys.SwaylockLocksTheSessionAndItStaysLockedWhenSwaylockIsKilled"},
    {"Super+m", "ShippedBindings.SuperMOpensThePieMenuAtThePointer"},
    {"Super+bracketleft", "ShippedBindings.SuperBracketsTurnEqualsAndMinusScaleAndZUndoes"},
    {"Super+bracketright", "ShippedBindings.SuperBracketsTurnEqualsAndMinusScaleAndZUndoes"},
    {"Super+equal", "ShippedBindings.SuperBracketsTurnEqualsAndMinusScaleAndZUndoes"},
    {"Super+minus", "ShippedBindings.SuperBracketsTurnEqualsAndMinusScaleAndZUndoes"},
    {"Super+z", "ShippedBindings.SuperBracketsTurnEqualsAndMinusScaleAndZUndoes"},
    {"Super+c", "ShippedBindings.SuperCClonesSuperTabCyclesAndSuperDeleteDeletes"},
    {"Super+Tab", "ShippedBindings.SuperCClonesSuperTabCyclesAndSuperDeleteDeletes"},
    {"Super+Delete", "ShippedBindings.SuperCClonesSuperTabCyclesAndSuperDeleteDeletes"},
    {"Super+Shift+c", "ShippedBindings.SuperShiftCReadsTheFileAgainAndSuperShiftEEndsTheSession"},
    {"Super+Shift+e", "ShippedBindings.SuperShiftCReadsTheFileAgainAndSuperShiftEEndsTheSession"},
};

TEST(ShippedBindings, EachBindingOfTheInstalledConfigurationHasATestThatPressesIt) {
    const auto shipped = shipped_bindings();
    ASSERT_GE(shipped.size(), 18u) << "cannot read the bindings of " << BUBBLES_DEFAULT_CONFIG;
    std::set<std::string> keys_shipped;
    for (const auto& b : shipped) {
        keys_shipped.insert(b.keys);
        EXPECT_TRUE(test_of_binding.count(b.keys))
            << "no test presses " << b.keys << " (" << b.action << ")";
    }
    for (const auto& [keys, test] : test_of_binding)
        EXPECT_TRUE(keys_shipped.count(keys)) << keys << " is no longer shipped; " << test;
}

// A bubble of the coordinate client (what it shows says where each content point landed),
// focused, with the layout engine off so that only the keys move it.
struct Focused {
    explicit Focused(Session& s, const std::string& app_id, uint32_t marker = 90) {
        s.spawn(coordinate_app(app_id, "500x300", marker));
        const auto b = s.wait_bubble(app_id, 30);
        if (!b) {
            ADD_FAILURE() << app_id << " did not map: " << s.compositor().err();
            return;
        }
        id = (*b)["id"];
        if (!s.wait_list([&](const json& l) { return list_entry(l, id)["focused"] == true; }, 10))
            ADD_FAILURE() << app_id << " has not the keyboard: " << s.list().dump();
    }
    uint32_t id = 0;
};

json pose_of(Session& s, uint32_t id) {
    return list_entry(s.list(), id)["pose"];
}

// Until bubble id's pose has the rotation (radians) and scale.
bool wait_pose(Session& s, uint32_t id, double rotation, double scale) {
    return wait_until(
        [&] {
            const json p = pose_of(s, id);
            return p.is_object() && std::abs(p["rotation"].get<double>() - rotation) < 1e-6 &&
                   std::abs(p["scale"].get<double>() - scale) < 1e-6;
        },
        10);
}

TEST(ShippedBindings, SuperBracketsTurnEqualsAndMinusScaleAndZUndoes) {
    Session s(shipped_config("layout off\n"));
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const Focused f(s, "bound-turns");
    ASSERT_NE(f.id, 0u);
    const json start = pose_of(s, f.id);
    const double r0 = start["rotation"], k0 = start["scale"];
    const double step = 15 * M_PI / 180;
    const auto before = s.settled_screenshot("bindings-before");
    ASSERT_TRUE(before);

    ASSERT_EQ(press(s, "Super+bracketright").status, 0);
    ASSERT_TRUE(wait_pose(s, f.id, r0 + step, k0)) << pose_of(s, f.id).dump();
    // Drawn turned as the state says: every content point read off the picture is where the
    // map puts it.
    EXPECT_TRUE(shows_content_as_mapped(s, "bindings-turned", f.id));
    ASSERT_EQ(press(s, "Super+bracketleft").status, 0);
    ASSERT_TRUE(wait_pose(s, f.id, r0, k0)) << pose_of(s, f.id).dump();

    ASSERT_EQ(press(s, "Super+equal").status, 0);
    ASSERT_TRUE(wait_pose(s, f.id, r0, k0 * 1.1)) << pose_of(s, f.id).dump();
    const auto larger = s.settled_screenshot("bindings-larger");
    ASSERT_TRUE(larger);
    EXPECT_TRUE(shows_content_as_mapped(s, *larger, f.id));
    EXPECT_GT(changed_share(*before, *larger, list_entry(s.list(), f.id)), 0.05)
        << "the picture did not change with the scale";
    ASSERT_EQ(press(s, "Super+minus").status, 0);
    ASSERT_TRUE(wait_pose(s, f.id, r0, k0 * 1.1 * 0.9)) << pose_of(s, f.id).dump();
    EXPECT_TRUE(shows_content_as_mapped(s, "bindings-smaller", f.id));

    // Undo takes back the last operation alone: the bubble is as large as before Super+minus.
    ASSERT_EQ(press(s, "Super+z").status, 0);
    ASSERT_TRUE(wait_pose(s, f.id, r0, k0 * 1.1)) << pose_of(s, f.id).dump();
    const auto undone = s.settled_screenshot("bindings-undone");
    ASSERT_TRUE(undone);
    EXPECT_TRUE(shows_content_as_mapped(s, *undone, f.id));
    EXPECT_LT(changed_share(*larger, *undone, list_entry(s.list(), f.id)), 0.01)
        << "after undo the bubble does not look as it did before Super+minus";
}

TEST(ShippedBindings, SuperCClonesSuperTabCyclesAndSuperDeleteDeletes) {
    Session s(shipped_config("layout off\n"));
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const Focused other(s, "bound-other", 170);
    ASSERT_NE(other.id, 0u);
    ASSERT_EQ(s.ctl("move " + std::to_string(other.id) + " 1500 300").status, 0);
    const Focused f(s, "bound-original");
    ASSERT_NE(f.id, 0u);
    ASSERT_EQ(s.ctl("move " + std::to_string(f.id) + " 500 400").status, 0);

    // Super+c: a second bubble of the same window, beside the first, drawing it too.
    ASSERT_EQ(press(s, "Super+c").status, 0);
    const auto three = s.wait_list([](const json& l) { return l.size() == 3; }, 10);
    ASSERT_TRUE(three) << s.list().dump();
    uint32_t copy = 0;
    for (const auto& b : *three)
        if (b["id"] != f.id && b["app_id"] == "bound-original") copy = b["id"];
    ASSERT_NE(copy, 0u) << three->dump();
    const Point was = centroid_table(list_entry(*three, f.id)),
                put = centroid_table(list_entry(*three, copy));
    EXPECT_NEAR(put.first - was.first, 60, 1);
    EXPECT_NEAR(put.second - was.second, 60, 1);
    // Apart from the original, so that the picture shows each whole.
    ASSERT_EQ(s.ctl("move " + std::to_string(copy) + " 500 850").status, 0);
    EXPECT_TRUE(shows_content_as_mapped(s, "bindings-clone", copy));
    EXPECT_TRUE(shows_content_as_mapped(s, "bindings-clone-original", f.id));

    // Super+Tab: the focused bubble shows the next window on the table.
    const auto focused_now = [&]() -> json {
        for (const auto& b : s.list())
            if (b["focused"] == true) return b;
        return nullptr;
    };
    const json before_cycle = focused_now();
    ASSERT_TRUE(before_cycle.is_object()) << s.list().dump();
    const uint32_t cycled = before_cycle["id"];
    ASSERT_EQ(press(s, "Super+Tab").status, 0);
    ASSERT_TRUE(wait_until(
        [&] { return list_entry(s.list(), cycled)["app_id"] != before_cycle["app_id"]; }, 10))
        << s.list().dump();
    const std::string shown = list_entry(s.list(), cycled)["app_id"];
    EXPECT_TRUE(
        shows_content_as_mapped(s, "bindings-cycled", cycled, shown == "bound-other" ? 170 : 90))
        << "bubble " << cycled << " now shows " << shown;

    // Super+Delete: the focused bubble goes, and the table shows where it was.
    const json doomed = focused_now();
    ASSERT_TRUE(doomed.is_object()) << s.list().dump();
    const uint32_t doomed_id = doomed["id"];
    ASSERT_EQ(press(s, "Super+Delete").status, 0);
    const auto listed = [&](uint32_t id) {
        for (const auto& b : s.list())
            if (b["id"] == id) return true;
        return false;
    };
    ASSERT_TRUE(wait_until([&] { return !listed(doomed_id); }, 10)) << s.list().dump();
    const auto after = s.settled_screenshot("bindings-deleted");
    ASSERT_TRUE(after);
    const json rest = s.list();
    int background = 0, samples = 0;
    for (const auto& [x, y] : polygon_of(doomed["shape_table"])) {
        const Point c = centroid_table(doomed);
        // Halfway between S's centre and its outline, off every bubble still there.
        const Point p{(x + c.first) / 2, (y + c.second) / 2};
        bool covered = false;
        for (const auto& b : rest)
            covered = covered || polygon_contains(polygon_of(b["outline"]), p.first, p.second);
        if (covered || !after->contains(int(p.first), int(p.second))) continue;
        ++samples;
        if (after->at(int(p.first), int(p.second)) == table_colour) ++background;
    }
    ASSERT_GE(samples, 4) << "the deleted bubble lay under the others";
    EXPECT_EQ(background, samples) << "the deleted bubble still shows";
}

TEST(ShippedBindings, SuperMOpensThePieMenuAtThePointer) {
    Session s(shipped_config("layout off\n"));
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const Point where{700, 500};
    s.move_pointer(where.first, where.second);
    const auto before = s.settled_screenshot("bindings-no-menu");
    ASSERT_TRUE(before);
    EXPECT_FALSE(pointer_state(s, "mouse").contains("menu"));
    ASSERT_EQ(press(s, "Super+m").status, 0);
    json menu;
    ASSERT_TRUE(wait_until(
        [&] {
            menu = pointer_state(s, "mouse")["menu"];
            return menu.is_object();
        },
        10))
        << interaction(s).dump();
    EXPECT_NEAR(menu["x"].get<double>(), where.first, 1);
    EXPECT_NEAR(menu["y"].get<double>(), where.second, 1);
    EXPECT_EQ(menu["items"].size(), 8u);
    const auto shown = s.settled_screenshot("bindings-menu");
    ASSERT_TRUE(shown);
    const double disc = M_PI * 150 * 150;
    EXPECT_GT(differing(*before, *shown, where, 150), int(0.6 * disc)) << "no menu drawn";
}

TEST(ShippedBindings, SuperShiftCReadsTheFileAgainAndSuperShiftEEndsTheSession) {
    Session s(shipped_config());
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const auto before = s.settled_screenshot("bindings-before-reload");
    ASSERT_TRUE(before);
    ASSERT_EQ(before->at(5, 5), table_colour);
    std::ofstream(s.config_path, std::ios::app) << "background #3c6e28\n";
    ASSERT_EQ(press(s, "Super+Shift+c").status, 0);
    EXPECT_TRUE(wait_until(
        [&] {
            const auto shot = s.screenshot("bindings-reloaded");
            return shot && shot->at(5, 5) == 0x3c6e28u && shot->at(1900, 1060) == 0x3c6e28u;
        },
        10))
        << "the table did not take the background the file now names";
    s.compositor_may_end();
    press(s, "Super+Shift+e");
    ASSERT_TRUE(wait_until([&] { return !s.compositor().alive(); }, 10))
        << "the session did not end";
    EXPECT_EQ(s.compositor().wait(5), 0);
}

} // namespace
} // namespace bubbles::test
