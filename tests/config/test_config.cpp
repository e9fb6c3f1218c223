// The configuration parser: defaults, every directive, and a clear file:line message for
// each bad line while the good ones still apply.
#include "compositor/config/config.hpp"

#include <gtest/gtest.h>

#include <climits>
#include <cstdlib>
#include <filesystem>
#include <fstream>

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
                                   "menu-delay 450\n"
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
    EXPECT_EQ(c.menu_delay_ms, 450);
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

TEST(Config, TheWarpFieldIsSetAndABadOneNamedWithTheDefaultKept) {
    const Config fine = Config::parse("warp-field 40 30\n", "cfg");
    EXPECT_TRUE(fine.problems.empty());
    EXPECT_EQ(fine.field_columns, 40);
    EXPECT_EQ(fine.field_rows, 30);
    const Config bad = Config::parse("warp-field 8 30\nwarp-field 40\nwarp-field wide 30\n", "cfg");
    ASSERT_EQ(bad.problems.size(), 3u);
    EXPECT_EQ(bad.problems[0].text(),
              "cfg:1: 'warp-field' wants COLUMNS ROWS (16 to 400, 12 to 300), not '8 30'");
    EXPECT_EQ(bad.field_columns, 100);
    EXPECT_EQ(bad.field_rows, 75);
}

TEST(Config, AnUnreadableFileIsAProblemNotACrash) {
    const Config c = Config::load(std::string("/nonexistent/bubbles/config"));
    ASSERT_EQ(c.problems.size(), 1u);
    EXPECT_NE(c.problems[0].text().find("cannot be read"), std::string::npos);
    EXPECT_EQ(c.requested_path, std::string("/nonexistent/bubbles/config"));
}

TEST(Config, EdgeScrollAndCursorSettingsApplyAndBadOnesAreNamed) {
    const Config c = Config::parse("edge-scroll-dwell 1.5\nedge-scroll-speed 900\n"
                                   "cursor-theme Adwaita 32\n"
                                   "edge-scroll-dwell -1\nedge-scroll-speed 0\n"
                                   "cursor-theme\ncursor-theme Adwaita 4\n",
                                   "cfg");
    EXPECT_DOUBLE_EQ(c.edge_scroll_dwell, 1.5);
    EXPECT_DOUBLE_EQ(c.edge_scroll_speed, 900);
    EXPECT_EQ(c.cursor_theme, "Adwaita");
    EXPECT_EQ(c.cursor_size, 32);
    EXPECT_EQ(Config::parse("cursor-theme Adwaita\n", "cfg").cursor_size, std::nullopt);
    ASSERT_EQ(c.problems.size(), 4u);
    for (size_t i = 0; i < 4; ++i) EXPECT_EQ(c.problems[i].line, static_cast<int>(i) + 4);
    EXPECT_EQ(c.problems[3].message, "'cursor-theme' wants a size from 8 to 256, not '4'");
}

// Started with no file, the XDG search runs again on reload: a file written since is found.
TEST(Config, WithNoFileNamedTheSearchRunsAgainAndFindsAFileWrittenLater) {
    char dir[] = "/tmp/bubbles-config-XXXXXX";
    ASSERT_TRUE(mkdtemp(dir));
    const std::string home = std::string(dir) + "/home";
    setenv("XDG_CONFIG_HOME", home.c_str(), 1);
    setenv("XDG_CONFIG_DIRS", (std::string(dir) + "/none").c_str(), 1);
    const Config first = Config::load(std::nullopt);
    EXPECT_FALSE(first.requested_path);
    EXPECT_EQ(first.source, "built-in defaults");
    std::filesystem::create_directories(home + "/bubbles");
    std::ofstream(home + "/bubbles/config") << "background #010203\n";
    const Config again = Config::load(first.requested_path);
    EXPECT_TRUE(again.problems.empty()) << again.problems[0].text();
    EXPECT_EQ(again.source, home + "/bubbles/config");
    EXPECT_EQ(again.background, 0xff010203u);
    std::filesystem::remove_all(dir);
    unsetenv("XDG_CONFIG_HOME");
    unsetenv("XDG_CONFIG_DIRS");
}

} // namespace
} // namespace bubbles

namespace bubbles {
namespace {

TEST(Config, TheLaserAndCameraDirectivesApply) {
    const Config defaults = Config::parse("", "empty");
    EXPECT_FALSE(defaults.laser_own_seats);
    EXPECT_TRUE(defaults.sensing.scan);
    EXPECT_EQ(defaults.sensing.camera_rate, 30);
    EXPECT_EQ(defaults.sensing.laser_trigger, SensingSettings::Trigger::both);
    EXPECT_FALSE(defaults.sensing.laser_smoothing);
    const Config c = Config::parse("sensing-camera-rate 60\n"
                                   "sensing-scan off\n"
                                   "laser-seats own\n"
                                   "laser-trigger colour\n"
                                   "laser-blink 4 2\n"
                                   "laser-lost-frames 20\n"
                                   "laser-smoothing on 0.5 0.01\n",
                                   "cfg");
    EXPECT_TRUE(c.problems.empty()) << c.problems[0].text();
    EXPECT_EQ(c.sensing.camera_rate, 60);
    EXPECT_FALSE(c.sensing.scan);
    EXPECT_TRUE(c.laser_own_seats);
    EXPECT_EQ(c.sensing.laser_trigger, SensingSettings::Trigger::colour);
    EXPECT_EQ(c.sensing.laser_blink_off, 4);
    EXPECT_EQ(c.sensing.laser_blink_on, 2);
    EXPECT_EQ(c.sensing.laser_lost_frames, 20);
    EXPECT_TRUE(c.sensing.laser_smoothing);
    EXPECT_DOUBLE_EQ(c.sensing.laser_min_cutoff, 0.5);
    EXPECT_DOUBLE_EQ(c.sensing.laser_beta, 0.01);
}

TEST(Config, BadLaserLinesAreReportedWithTheirLineAndTheRestApplies) {
    const Config c = Config::parse("laser-seats many\n"
                                   "laser-trigger wink\n"
                                   "laser-blink 1 3\n"
                                   "laser-smoothing on fast\n"
                                   "sensing-scan maybe\n"
                                   "laser-trigger blink\n",
                                   "cfg");
    ASSERT_EQ(c.problems.size(), 5u);
    for (int i = 0; i < 5; ++i) {
        EXPECT_EQ(c.problems[size_t(i)].line, i + 1);
        EXPECT_EQ(c.problems[size_t(i)].file, "cfg");
    }
    EXPECT_NE(c.problems[1].message.find("blink, colour or both"), std::string::npos);
    EXPECT_FALSE(c.laser_own_seats);
    EXPECT_EQ(c.sensing.laser_blink_off, 3);
    EXPECT_EQ(c.sensing.laser_trigger, SensingSettings::Trigger::blink);
}

} // namespace
} // namespace bubbles

namespace bubbles {
namespace {

TEST(Config, PrivilegedClientsAreRealPathsOfPrograms) {
    const Config c = Config::parse("privileged-clients /bin/sh /usr/bin/env\n"
                                   "privileged-clients bubblectl\n"
                                   "privileged-clients /nonexistent/bubblectl\n"
                                   "privileged-clients\n",
                                   "config");
    ASSERT_EQ(c.problems.size(), 3u);
    EXPECT_EQ(c.problems[0].text(), "config:2: 'bubblectl' is not an absolute path");
    EXPECT_EQ(c.problems[1].text(), "config:3: there is no program '/nonexistent/bubblectl'");
    EXPECT_EQ(c.problems[2].line, 4);
    // /bin is a link to /usr/bin on Debian 12: the real path is what a client's
    // /proc/PID/exe shows.
    char sh[PATH_MAX];
    ASSERT_TRUE(realpath("/bin/sh", sh));
    const std::vector<std::string> expected = {sh, "/usr/bin/env"};
    EXPECT_EQ(c.privileged_clients, expected);
}

} // namespace
} // namespace bubbles
