// The configuration parser: defaults, every directive, and a clear file:line message for
// each bad line while the good ones still apply.
#include "compositor/config/config.hpp"

#include <gtest/gtest.h>

namespace bubbles {
namespace {

TEST(Config, NoFileGivesTheDefaults) {
    const Config c = Config::parse("", "empty");
    EXPECT_TRUE(c.problems.empty());
    EXPECT_EQ(c.focus_shape, "blob");
    EXPECT_EQ(c.keyboard.repeat_rate, 25);
    EXPECT_EQ(c.background, 0xff202830u);
    EXPECT_TRUE(c.xwayland);
}

TEST(Config, EveryDirectiveApplies) {
    const Config c = Config::parse("keyboard-layout de\n"
                                   "keyboard-variant nodeadkeys\n"
                                   "keyboard-options ctrl:nocaps\n"
                                   "keyboard-model pc105\n"
                                   "repeat-rate 40\n"
                                   "repeat-delay 250\n"
                                   "focus-shape star\n"
                                   "vdelta 0.5\n"
                                   "background #102030   # trailing comment\n"
                                   "headless-size 1280x720\n"
                                   "xwayland off\n"
                                   "last-bubble hide\n"
                                   "layout off\n"
                                   "auto-fit on\n"
                                   "restore-match app-id\n"
                                   "edge-scroll off\n"
                                   "layout-damping 5\n"
                                   "obstacle-margin 12\n"
                                   "bond-length 60\n"
                                   "bond-stiffness 2.5\n"
                                   "bond-damping 1\n"
                                   "exec foot --app-id x sh -c 'echo # not a comment'\n",
                                   "cfg");
    EXPECT_TRUE(c.problems.empty()) << c.problems[0].text();
    EXPECT_EQ(c.keyboard.layout, "de");
    EXPECT_EQ(c.keyboard.variant, "nodeadkeys");
    EXPECT_EQ(c.keyboard.options, "ctrl:nocaps");
    EXPECT_EQ(c.keyboard.model, "pc105");
    EXPECT_EQ(c.keyboard.repeat_rate, 40);
    EXPECT_EQ(c.keyboard.repeat_delay, 250);
    EXPECT_EQ(c.focus_shape, "star");
    EXPECT_DOUBLE_EQ(c.V_delta, 0.5);
    EXPECT_EQ(c.background, 0xff102030u);
    EXPECT_EQ(c.headless_width, 1280);
    EXPECT_EQ(c.headless_height, 720);
    EXPECT_FALSE(c.xwayland);
    EXPECT_FALSE(c.close_with_last_bubble);
    EXPECT_FALSE(c.layout.enabled);
    EXPECT_TRUE(c.layout.auto_fit);
    EXPECT_FALSE(c.restore_by_title);
    EXPECT_FALSE(c.edge_scroll);
    EXPECT_DOUBLE_EQ(c.layout.damping, 5);
    EXPECT_DOUBLE_EQ(c.layout.margin, 12);
    EXPECT_DOUBLE_EQ(c.layout.bond_length, 60);
    EXPECT_DOUBLE_EQ(c.layout.bond_frequency, 2.5);
    EXPECT_DOUBLE_EQ(c.layout.bond_damping, 1);
    ASSERT_EQ(c.autostart.size(), 1u);
    EXPECT_EQ(c.autostart[0], "foot --app-id x sh -c 'echo # not a comment'");
}

TEST(Config, EachBadLineIsReportedWithItsNumberAndSkipped) {
    const Config c = Config::parse("# comment\n"
                                   "repeat-rate 30\n"
                                   "repeat-rate fast\n"
                                   "frobnicate\n"
                                   "focus-shape hexagon\n"
                                   "background red\n"
                                   "vdelta -1\n"
                                   "headless-size 10x10\n"
                                   "xwayland maybe\n"
                                   "keyboard-layout\n"
                                   "exec\n"
                                   "layout sometimes\n"
                                   "bond-length -3\n",
                                   "/etc/xdg/bubbles/config");
    ASSERT_EQ(c.problems.size(), 11u);
    const int lines[] = {3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13};
    for (size_t i = 0; i < c.problems.size(); ++i) {
        EXPECT_EQ(c.problems[i].line, lines[i]);
        EXPECT_EQ(c.problems[i].file, "/etc/xdg/bubbles/config");
        EXPECT_FALSE(c.problems[i].message.empty());
    }
    EXPECT_EQ(c.problems[1].text(), "/etc/xdg/bubbles/config:4: unknown directive 'frobnicate'");
    EXPECT_EQ(c.keyboard.repeat_rate, 30) << "the good line before the bad one applies";
    EXPECT_EQ(c.focus_shape, "blob");
    EXPECT_EQ(c.problems[10].message, "'bond-length' wants a number from 0 to 2000, not '-3'");
    EXPECT_TRUE(c.layout.enabled);
}

TEST(Config, AnUnreadableFileIsAProblemNotACrash) {
    const Config c = Config::load(std::string("/nonexistent/bubbles/config"));
    ASSERT_EQ(c.problems.size(), 1u);
    EXPECT_NE(c.problems[0].text().find("cannot be read"), std::string::npos);
}

} // namespace
} // namespace bubbles
