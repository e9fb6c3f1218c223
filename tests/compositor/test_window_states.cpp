// Windows that ask to fill the output (fullscreen) or the table less its panels (maximize),
// before they map, as GTK and xterm do: shown unwarped, one to one, over what they fill; and
// back to warped bubbles of their own size when bubblectl takes the state away.
#include "harness.hpp"
#include "picture_checks.hpp"

#include <gtest/gtest.h>

#include <functional>

namespace bubbles::test {
namespace {

constexpr uint32_t table_colour = 0x202830;
constexpr uint32_t panel_colour = 0xcc6633;

// One bubble, in `fill`, its window of the given size.
std::function<bool(const json&)> one_window(const std::string& fill, int width, int height) {
    return [=](const json& l) {
        return l.size() == 1 && l[0]["fill"] == fill && l[0]["content"].is_object() &&
               l[0]["content"]["width"] == width && l[0]["content"]["height"] == height;
    };
}

// gtk-buttons started with `flag` (--fullscreen, --maximized): its bubble's id once the list
// shows `listed` and the window has laid itself out, unwarped; 0 (and a failure) otherwise.
uint32_t gtk_window_asking(Session& s, const std::string& flag,
                           const std::function<bool(const json&)>& listed) {
    Process& app = s.spawn(tool("GTK_BUTTONS", "gtk-buttons") + " " + flag);
    const auto shown = s.wait_list(listed, 30);
    if (!shown) {
        ADD_FAILURE() << "no window " << flag << ": " << s.list().dump() << app.err();
        return 0;
    }
    if (!wait_until([&] { return app.out().find("ready") != std::string::npos; }, 15)) {
        ADD_FAILURE() << "gtk-buttons did not lay itself out: " << app.out();
        return 0;
    }
    EXPECT_TRUE((*shown)[0]["plain"]) << "it is warped";
    return (*shown)[0]["id"];
}

// `bubblectl OP ID off`: the bubble is warped again, its window no longer of the output's width.
::testing::AssertionResult back_to_a_bubble(Session& s, const std::string& op, uint32_t id) {
    const CommandResult off = s.ctl(op + " " + std::to_string(id) + " off");
    if (off.status != 0) return ::testing::AssertionFailure() << off.err;
    const auto back = s.wait_list(
        [](const json& l) {
            return l.size() == 1 && l[0]["fill"] == "none" && l[0]["plain"] == false &&
                   l[0]["content"]["width"] != 1920;
        },
        15);
    if (!back) return ::testing::AssertionFailure() << "still filling: " << s.list().dump();
    return ::testing::AssertionSuccess();
}

TEST(WindowStates, AFullscreenRequestShowsTheWindowUnwarpedOverTheWholeOutput) {
    Session s("edge-scroll off\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    // GTK asks before it maps: the bubble is fullscreen, and the window takes the output's
    // size.
    const uint32_t id = gtk_window_asking(s, "--fullscreen", one_window("fullscreen", 1920, 1080));
    ASSERT_NE(id, 0u);
    // 1:1 over the output: the window's corners are the output's.
    EXPECT_TRUE(shown_one_to_one(s, id, {0, 0}, {{3, 3}, {1917, 1077}}));
    const auto shot = s.settled_screenshot("fullscreen");
    ASSERT_TRUE(shot);
    // The window everywhere: no table shows, not even in the corners.
    for (const auto& [x, y] : {std::pair{2, 2}, std::pair{1917, 2}, std::pair{2, 1077},
                               std::pair{1917, 1077}, std::pair{960, 540}})
        EXPECT_NE(shot->at(x, y), table_colour) << x << "," << y;
    // Off again (as the window's own request would): a bubble of its size, warped.
    ASSERT_TRUE(back_to_a_bubble(s, "fullscreen", id));
    const auto after = s.settled_screenshot("fullscreen-off");
    ASSERT_TRUE(after);
    EXPECT_EQ(after->at(2, 2), table_colour);
}

TEST(WindowStates, AnX11WindowsFullscreenRequestFillsTheOutputToo) {
    Session s("edge-scroll off\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    // xterm asks through _NET_WM_STATE; the window is configured to the output's size.
    Process& app = s.spawn("xterm -class fullscreen-xterm -fullscreen -e sleep 600");
    const auto full = s.wait_list(one_window("fullscreen", 1920, 1080), 30);
    ASSERT_TRUE(full) << s.list().dump() << app.err();
    const uint32_t id = (*full)[0]["id"];
    EXPECT_TRUE(shown_one_to_one(s, id, {0, 0}, {{1917, 1077}}));
    // Drawn over the whole output, then warped again when it is no longer fullscreen.
    const auto shot = s.settled_screenshot("fullscreen-x11");
    ASSERT_TRUE(shot);
    for (const auto& [x, y] : {std::pair{2, 2}, std::pair{1917, 1077}})
        EXPECT_NE(shot->at(x, y), table_colour) << x << "," << y;
    ASSERT_TRUE(back_to_a_bubble(s, "fullscreen", id));
    const auto after = s.settled_screenshot("fullscreen-x11-off");
    ASSERT_TRUE(after);
    EXPECT_EQ(after->at(1917, 1077), table_colour);
}

// The window asks to be maximized before it maps: it fills the table less the panel's
// exclusive zone, unwarped; bubblectl takes it back to a bubble and maximizes it again.
TEST(WindowStates, AMaximizedWindowFillsTheTableBesideAPanelAndGoesBackToABubble) {
    Session s("edge-scroll off\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    Process& panel = s.spawn(tool("LAYER_PANEL", "layer-panel") + " cc6633");
    ASSERT_TRUE(wait_until([&] { return panel.out().find("configured") != std::string::npos; }, 20))
        << panel.err();
    const auto maximized = one_window("maximized", 1920, 1080 - 48);
    const uint32_t id = gtk_window_asking(s, "--maximized", maximized);
    ASSERT_NE(id, 0u);
    // 1:1 below the panel: the window's corners are the usable area's.
    EXPECT_TRUE(shown_one_to_one(s, id, {0, 48}, {{3, 3}, {1917, 1029}}));
    const auto shot = s.settled_screenshot("maximized");
    ASSERT_TRUE(shot);
    // The panel along the top, the window everywhere below it: no table shows.
    for (const int x : {2, 960, 1917}) {
        EXPECT_EQ(shot->at(x, 20), panel_colour) << x;
        for (const int y : {50, 540, 1077}) {
            EXPECT_NE(shot->at(x, y), table_colour) << x << "," << y;
            EXPECT_NE(shot->at(x, y), panel_colour) << x << "," << y;
        }
    }
    // Off: a bubble again, warped, of the window's size before.
    ASSERT_TRUE(back_to_a_bubble(s, "maximize", id));
    const auto after = s.settled_screenshot("maximized-off");
    ASSERT_TRUE(after);
    EXPECT_EQ(after->at(2, 1077), table_colour);
    EXPECT_EQ(after->at(1917, 50), table_colour);
    // On again, by bubblectl: the state and the picture as when the window asked.
    ASSERT_EQ(s.ctl("maximize " + std::to_string(id) + " on").status, 0);
    ASSERT_TRUE(s.wait_list(maximized, 15)) << s.list().dump();
    const auto again = s.settled_screenshot("maximized-again");
    ASSERT_TRUE(again);
    EXPECT_NE(again->at(2, 1077), table_colour);
    EXPECT_NE(again->at(1917, 50), table_colour);
    EXPECT_EQ(again->at(960, 20), panel_colour);
}

} // namespace
} // namespace bubbles::test
