// Output power (DPMS): swayidle blanks the output through wlr-output-power-management (the
// output-power client speaks it as wlopm does) and lights it again when the user is back;
// bubblectl output power does the same. A blanked output keeps its panels and bubbles.
#include "harness.hpp"
#include "picture_checks.hpp"

#include <gtest/gtest.h>

namespace bubbles::test {
namespace {

constexpr uint32_t panel_colour = 0x3366aa;

std::string power_of(Session& s) {
    const json st = s.stats();
    return st["outputs"].empty() ? "" : st["outputs"][0]["power"].get<std::string>();
}

// Pixels of a screenshot, on a grid, that are not black.
int lit_pixels(const Image& img) {
    int lit = 0;
    for (int y = 0; y < img.height; y += 8)
        for (int x = 0; x < img.width; x += 8)
            if (img.at(x, y) != 0) ++lit;
    return lit;
}

TEST(OutputPower, SwayidleBlanksTheOutputAndInputLightsItWithPanelsAndBubblesKept) {
    Session s("layout off\nedge-scroll off\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    Process& panel = s.spawn(tool("LAYER_PANEL", "layer-panel") + " 3366aa");
    ASSERT_TRUE(wait_until([&] { return panel.out().find("configured") != std::string::npos; }, 10))
        << panel.err();
    Process& app = s.spawn(coordinate_app("kept-in-the-dark"));
    const auto b = s.wait_bubble("kept-in-the-dark");
    ASSERT_TRUE(b) << app.err();
    const json before = s.list();
    EXPECT_EQ(power_of(s), "on");

    const std::string power = tool("OUTPUT_POWER", "output-power");
    Process& idle = s.spawn("swayidle -w timeout 1 '" + power + " off' resume '" + power + " on'");
    ASSERT_TRUE(wait_until([&] { return power_of(s) == "off"; }, 15)) << idle.err();
    const auto dark = s.screenshot("output-power-off");
    ASSERT_TRUE(dark);
    EXPECT_EQ(lit_pixels(*dark), 0) << "a blanked output shows something";
    // Still in the table: listed as enabled, the panel open, the bubbles where they were.
    const CommandResult randr = s.run("wlr-randr");
    EXPECT_NE(randr.out.find("Enabled: yes"), std::string::npos) << randr.out;
    EXPECT_TRUE(panel.alive());
    const json during = s.list();
    ASSERT_EQ(during.size(), before.size());
    EXPECT_EQ(during[0]["pose"], before[0]["pose"]);

    // The user is back: swayidle's resume lights it, and the table shows again.
    ASSERT_EQ(s.pointer("move 900 600 move 901 601").status, 0);
    ASSERT_TRUE(wait_until([&] { return power_of(s) == "on"; }, 10)) << idle.err();
    const auto lit = s.settled_screenshot("output-power-on", 4);
    ASSERT_TRUE(lit);
    EXPECT_EQ(lit->at(960, 20), panel_colour);
    EXPECT_TRUE(shows_content_as_mapped(s, *lit, (*b)["id"].get<uint32_t>()));
}

TEST(OutputPower, BubblectlTurnsOutputsOffAndOnAndSaysWhatItCannot) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const std::string ctl = bubblectl();
    // A protocol client that holds the output hears of the change.
    Process& watch = s.spawn(tool("OUTPUT_POWER", "output-power") + " watch");
    ASSERT_TRUE(wait_until([&] { return watch.out().find("mode on") != std::string::npos; }, 10))
        << watch.err();
    ASSERT_EQ(s.run(ctl + " output power HEADLESS-1 off").status, 0);
    EXPECT_EQ(power_of(s), "off");
    EXPECT_TRUE(wait_until([&] { return watch.out().find("mode off") != std::string::npos; }, 10))
        << watch.out();
    ASSERT_EQ(s.run(ctl + " output power '*' on").status, 0);
    EXPECT_EQ(power_of(s), "on");
    // Only one client controls an output at a time: a second is told it failed.
    const CommandResult second = s.run(tool("OUTPUT_POWER", "output-power") + " off");
    EXPECT_NE(second.status, 0);
    EXPECT_NE(second.out.find("failed"), std::string::npos) << second.out;
    EXPECT_EQ(power_of(s), "on");

    const CommandResult unknown = s.run(ctl + " output power HEADLESS-9 off");
    EXPECT_NE(unknown.status, 0);
    EXPECT_NE(unknown.err.find("no output 'HEADLESS-9'"), std::string::npos) << unknown.err;
    const CommandResult bad = s.run(ctl + " output power HEADLESS-1 dim");
    EXPECT_NE(bad.status, 0);
    EXPECT_NE(bad.err.find("on or off"), std::string::npos) << bad.err;
    EXPECT_EQ(power_of(s), "on");
}

} // namespace
} // namespace bubbles::test
