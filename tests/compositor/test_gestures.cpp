// Touchpad gestures (pointer-gestures): swipes and pinches on a touchpad of the compositor's
// making (`bubblectl gesture`) go to the window under the pointer, as sway passes them on.
// GTK binds the protocol; its protocol log shows what it was sent.
#include "harness.hpp"

#include <gtest/gtest.h>

#include <regex>

namespace bubbles::test {
namespace {

TEST(Gestures, SwipesAndPinchesGoToTheWindowUnderThePointer) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    Process& app = s.spawn("env WAYLAND_DEBUG=client " + tool("GTK_BUTTONS", "gtk-buttons"));
    const auto b = s.wait_bubble("gtk-buttons", 30);
    ASSERT_TRUE(b);
    ASSERT_TRUE(wait_until([&] { return app.out().find("ready") != std::string::npos; }, 15));
    const Point over = shown_at(s, (*b)["id"].get<uint32_t>(), 300, 200);
    s.move_pointer(over.first, over.second);
    ASSERT_TRUE(wait_until(
        [&] {
            return app.err().find("wl_pointer@") != std::string::npos &&
                   app.err().find(".enter(") != std::string::npos;
        },
        10));
    const std::string ctl = bubblectl();
    const CommandResult pinched = s.run(ctl + " gesture pinch 2 1.5 30");
    ASSERT_EQ(pinched.status, 0) << pinched.err;
    EXPECT_EQ(pinched.out, "pinch played\n");
    const CommandResult swiped = s.run(ctl + " gesture swipe 3 200 -50");
    ASSERT_EQ(swiped.status, 0) << swiped.err;
    EXPECT_EQ(swiped.out, "swipe played\n");
    // A pinch of two fingers that ends at scale 1.5 having turned 30° in five steps, then a
    // swipe of three that moves 200,-50 in five.
    const std::regex pinch(
        R"(zwp_pointer_gesture_pinch_v1@\d+\.begin\(\d+, \d+, wl_surface@\d+, 2\)[\s\S]*)"
        R"(zwp_pointer_gesture_pinch_v1@\d+\.update\(\d+, 0\.0+, 0\.0+, 1\.50+, 6\.0+\)[\s\S]*)"
        R"(zwp_pointer_gesture_pinch_v1@\d+\.end\(\d+, \d+, 0\))");
    const std::regex swipe(
        R"(zwp_pointer_gesture_swipe_v1@\d+\.begin\(\d+, \d+, wl_surface@\d+, 3\)[\s\S]*)"
        R"(zwp_pointer_gesture_swipe_v1@\d+\.update\(\d+, 40\.0+, -10\.0+\)[\s\S]*)"
        R"(zwp_pointer_gesture_swipe_v1@\d+\.end\(\d+, \d+, 0\))");
    EXPECT_TRUE(wait_until([&] { return std::regex_search(app.err(), pinch); }, 10))
        << "GTK got no pinch";
    EXPECT_TRUE(wait_until([&] { return std::regex_search(app.err(), swipe); }, 10))
        << "GTK got no swipe";

    const CommandResult bad = s.run(ctl + " gesture swipe 9 1 1");
    EXPECT_NE(bad.status, 0);
    EXPECT_NE(bad.err.find("1 to 5 fingers"), std::string::npos) << bad.err;
}

} // namespace
} // namespace bubbles::test
