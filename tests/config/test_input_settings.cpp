// The `input` directive: libinput's settings for kinds of devices and for one device, lines
// that add up, the most particular winning, and bad lines reported while the rest applies.
#include "compositor/config/config.hpp"

#include <gtest/gtest.h>

namespace bubbles {
namespace {

using Profile = InputSettings::AccelProfile;
using Scroll = InputSettings::ScrollMethod;

TEST(InputSettings, EverySettingAndLinesThatAddUp) {
    const Config c = Config::parse("input type:touchpad tap enabled\n"
                                   "input type:touchpad natural_scroll enabled\n"
                                   "input type:touchpad dwt disabled\n"
                                   "input type:touchpad scroll_method two_finger\n"
                                   "input type:pointer accel_profile flat\n"
                                   "input type:pointer pointer_accel -0.5\n"
                                   "input type:pointer left_handed on\n"
                                   "input type:pointer middle_emulation off\n"
                                   "input * scroll_method edge\n",
                                   "input.conf");
    EXPECT_TRUE(c.problems.empty()) << c.problems[0].text();
    ASSERT_EQ(c.inputs.size(), 3u);
    const InputSettings pad = settings_for(c.inputs, "touchpad", "SynPS/2 Synaptics TouchPad");
    EXPECT_EQ(pad.tap, true);
    EXPECT_EQ(pad.natural_scroll, true);
    EXPECT_EQ(pad.disable_while_typing, false);
    EXPECT_EQ(pad.scroll_method, Scroll::two_finger); // its kind's line over the `*` one
    EXPECT_FALSE(pad.accel_profile);
    const InputSettings mouse = settings_for(c.inputs, "pointer", "Logitech USB Mouse");
    EXPECT_EQ(mouse.accel_profile, Profile::flat);
    EXPECT_EQ(mouse.pointer_accel, -0.5);
    EXPECT_EQ(mouse.left_handed, true);
    EXPECT_EQ(mouse.middle_emulation, false);
    EXPECT_EQ(mouse.scroll_method, Scroll::edge); // from `*`
    EXPECT_FALSE(mouse.tap);
    const InputSettings screen = settings_for(c.inputs, "touch", "ELAN Touchscreen");
    EXPECT_EQ(screen.scroll_method, Scroll::edge);
    EXPECT_FALSE(screen.tap);
}

TEST(InputSettings, OneDeviceByNameOverItsKind) {
    const Config c = Config::parse("input type:pointer natural_scroll disabled\n"
                                   "input Kensington_Expert_Mouse natural_scroll enabled\n"
                                   "input Kensington_Expert_Mouse scroll_method on_button_down\n",
                                   "input.conf");
    ASSERT_TRUE(c.problems.empty());
    const InputSettings ball = settings_for(c.inputs, "pointer", "Kensington_Expert_Mouse");
    EXPECT_EQ(ball.natural_scroll, true);
    EXPECT_EQ(ball.scroll_method, Scroll::on_button_down);
    EXPECT_EQ(settings_for(c.inputs, "pointer", "another mouse").natural_scroll, false);
}

TEST(InputSettings, ABadLineIsReportedWithFileAndLineAndTheRestApplies) {
    const Config c = Config::parse("input type:touchpad tap maybe\n"
                                   "input type:touchpad tap enabled\n"
                                   "input type:trackball tap enabled\n"
                                   "input * pointer_accel 2\n"
                                   "input * pointer_accel fast\n"
                                   "input * accel_profile bumpy\n"
                                   "input * scroll_method three_finger\n"
                                   "input * wiggle enabled\n"
                                   "input type:touchpad\n"
                                   "input * tap enabled extra\n",
                                   "my.conf");
    const char* expected[] = {
        "my.conf:1: 'input' tap wants enabled or disabled, not 'maybe'",
        "my.conf:3: 'input' does not know the kind 'trackball'",
        "my.conf:4: 'input' pointer_accel wants a number from -1 to 1, not '2'",
        "my.conf:5: 'input' pointer_accel wants a number from -1 to 1, not 'fast'",
        "my.conf:6: 'input' accel_profile wants flat or adaptive, not 'bumpy'",
        "my.conf:7: 'input' scroll_method wants none, two_finger, edge or on_button_down",
        "my.conf:8: 'input' does not know 'wiggle'",
        "my.conf:9: 'input' wants DEVICES SETTING VALUE",
        "my.conf:10: 'input' wants DEVICES SETTING VALUE",
    };
    ASSERT_EQ(c.problems.size(), std::size(expected));
    for (size_t i = 0; i < std::size(expected); ++i)
        EXPECT_EQ(c.problems[i].text().rfind(expected[i], 0), 0u) << c.problems[i].text();
    ASSERT_EQ(c.inputs.size(), 1u);
    InputSettings only_tap;
    only_tap.devices = "type:touchpad";
    only_tap.tap = true;
    EXPECT_EQ(c.inputs[0], only_tap);
}

} // namespace
} // namespace bubbles
