// Outputs that come and go: a headless output made at run time (bubblectl output create, as
// sway's create_output), and its unplugging, which closes the panels on it and brings its
// bubbles to the output that remains.
#include "harness.hpp"
#include "picture_checks.hpp"

#include <gtest/gtest.h>

namespace bubbles::test {
namespace {

size_t output_count(Session& s) {
    const json st = s.stats();
    return st.contains("outputs") ? st["outputs"].size() : 0;
}

TEST(Hotplug, AnUnpluggedOutputClosesItsPanelsAndItsBubblesComeToTheOutputThatRemains) {
    Session s("layout off\nedge-scroll off\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const CommandResult made = s.ctl("output create");
    ASSERT_EQ(made.status, 0) << made.err;
    EXPECT_EQ(made.out, "HEADLESS-2\n");
    ASSERT_TRUE(wait_until([&] { return output_count(s) == 2; }, 10)) << s.stats().dump();
    // The second output is placed to the right of the first: the table is twice as wide.
    const CommandResult randr = s.run("wlr-randr");
    ASSERT_EQ(randr.status, 0) << randr.err;
    EXPECT_NE(randr.out.find("HEADLESS-2"), std::string::npos) << randr.out;
    EXPECT_NE(randr.out.find("Position: 1920,0"), std::string::npos) << randr.out;

    // A panel on the second output (the second wl_output announced), and a bubble there.
    Process& panel = s.spawn(tool("LAYER_PANEL", "layer-panel") + " cc6633 --output 1");
    ASSERT_TRUE(wait_until([&] { return panel.out().find("configured") != std::string::npos; }, 10))
        << panel.err();
    EXPECT_NE(panel.out().find("configured 1920 48"), std::string::npos) << panel.out();
    Process& app = s.spawn(coordinate_app("on-the-second"));
    const auto b = s.wait_bubble("on-the-second");
    ASSERT_TRUE(b) << app.err();
    const uint32_t id = (*b)["id"];
    ASSERT_EQ(s.ctl("move " + std::to_string(id) + " 2880 540").status, 0);
    ASSERT_GT(centroid_table(list_entry(s.list(), id)).first, 1920);

    // Unplugged: the panel is told it is closed, and the bubble comes to the first output,
    // whole, and shows its window as its map says.
    const CommandResult unplugged = s.ctl("output unplug HEADLESS-2");
    ASSERT_EQ(unplugged.status, 0) << unplugged.err;
    ASSERT_TRUE(wait_until([&] { return !panel.alive(); }, 10)) << panel.out();
    EXPECT_NE(panel.out().find("closed"), std::string::npos) << panel.out();
    EXPECT_EQ(output_count(s), 1u);
    const json after = list_entry(s.list(), id);
    ASSERT_TRUE(after["bounds"].is_object()) << after.dump();
    EXPECT_GE(after["bounds"]["x"].get<double>(), -0.5) << after["bounds"].dump();
    EXPECT_LE(after["bounds"]["x"].get<double>() + after["bounds"]["width"].get<double>(), 1920.5)
        << after["bounds"].dump();
    EXPECT_TRUE(shows_content_as_mapped(s, "hotplug-unplugged", id));

    // Only an output of the compositor's own making can be unplugged, and only once.
    const CommandResult again = s.ctl("output unplug HEADLESS-2");
    EXPECT_EQ(again.status, 1);
    EXPECT_NE(again.err.find("no output 'HEADLESS-2'"), std::string::npos) << again.err;
    // Plugged in again, the table grows back and the bubble stays where it came to.
    const CommandResult remade = s.ctl("output create");
    ASSERT_EQ(remade.status, 0) << remade.err;
    ASSERT_TRUE(wait_until([&] { return output_count(s) == 2; }, 10));
    EXPECT_EQ(list_entry(s.list(), id)["pose"], after["pose"]);
    EXPECT_TRUE(app.alive());
}

} // namespace
} // namespace bubbles::test
