// waybar's wlr/taskbar, through wlr-foreign-toplevel-management: every window is listed,
// xdg-shell and X11 alike, the focused one marked, and a click on an entry gives its window
// the keyboard. The bar lists only the windows shown on its own output, so each entry also
// says the compositor told the output (output_enter). The bar's style paints each entry as a solid
// block of one colour (its label in the same colour), so the screenshot tells the entries and their
// states.
#include "harness.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <fstream>

namespace bubbles::test {
namespace {

constexpr uint32_t bar_colour = 0x101010, entry_colour = 0x00c000, active_colour = 0xc00000;
constexpr int row = 20; // the middle of the 40 px bar

struct Entry {
    int left, right;
    bool active;
};

// The entries along the bar's middle row, left to right.
std::vector<Entry> entries_of(const Image& img) {
    std::vector<Entry> entries;
    for (int x = 0; x < img.width; ++x) {
        const uint32_t c = img.at(x, row);
        if (c != entry_colour && c != active_colour) continue;
        int end = x;
        while (end + 1 < img.width && img.at(end + 1, row) == c) ++end;
        entries.push_back({x, end, c == active_colour});
        x = end;
    }
    return entries;
}

std::string describe(const std::vector<Entry>& entries) {
    std::string s;
    for (const Entry& e : entries)
        s += (e.active ? "[active " : "[") + std::to_string(e.left) + "-" +
             std::to_string(e.right) + "] ";
    return s.empty() ? "none" : s;
}

// Waits until the bar shows entries in these states (true: active), left to right.
std::vector<Entry> wait_entries(Session& s, const std::vector<bool>& states,
                                const std::string& name) {
    std::vector<Entry> seen;
    wait_until(
        [&] {
            const auto img = s.screenshot(name);
            if (!img || img->at(img->width - 10, row) != bar_colour) return false;
            seen = entries_of(*img);
            if (seen.size() != states.size()) return false;
            for (size_t i = 0; i < states.size(); ++i)
                if (seen[i].active != states[i]) return false;
            return true;
        },
        10);
    return seen;
}

bool focused(Session& s, const std::string& app_id) {
    for (const auto& b : s.list())
        if (b["app_id"] == app_id) return b["focused"].get<bool>();
    return false;
}

TEST(Taskbar, WaybarListsEveryWindowMarksTheFocusedOneAndActivatesOnClick) {
    Session s("edge-scroll off\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const std::string config = s.runtime_dir + "/waybar.json",
                      style = s.runtime_dir + "/waybar.css";
    std::ofstream(config) << R"({ "layer": "top", "position": "top", "height": 40,
  "modules-left": ["wlr/taskbar"],
  "wlr/taskbar": { "format": "{title}", "all-outputs": false, "on-click": "activate" } })";
    std::ofstream(style) << R"(* { font-size: 12px; min-height: 0; border: none; border-radius: 0; }
window#waybar { background: #101010; }
#taskbar button { background: #00c000; color: #00c000; padding: 0; margin: 0 8px 0 0;
                  min-width: 120px; }
#taskbar button.active { background: #c00000; color: #c00000; })";
    Process& bar = s.spawn("waybar -c " + config + " -s " + style);
    // The bar with nothing open lists nothing.
    std::vector<Entry> seen = wait_entries(s, {}, "taskbar-empty");
    ASSERT_TRUE(seen.empty()) << describe(seen) << bar.err();

    s.spawn("foot --app-id=listed-foot sh -c 'exec sleep 600'");
    ASSERT_TRUE(s.wait_bubble("listed-foot"));
    seen = wait_entries(s, {true}, "taskbar-foot");
    ASSERT_EQ(seen.size(), 1u) << describe(seen) << bar.err();

    // An X11 window is listed as well, after the first, and takes the mark with the focus.
    Process& xterm = s.spawn("xterm -class listed-xterm -e sleep 600");
    ASSERT_TRUE(s.wait_bubble("listed-xterm"));
    seen = wait_entries(s, {false, true}, "taskbar-both");
    ASSERT_EQ(seen.size(), 2u) << "the X11 window is not listed: " << describe(seen);
    EXPECT_GE(seen[0].right - seen[0].left, 100) << describe(seen);

    // A click on the first entry gives the terminal the keyboard (the pointer then leaves
    // the bar, so as not to hide the entry).
    const int x = (seen[0].left + seen[0].right) / 2;
    ASSERT_EQ(s.pointer("move " + std::to_string(x + 1) + " " + std::to_string(row) + " move " +
                        std::to_string(x) + " " + std::to_string(row) + " click 272" +
                        " move 960 700")
                  .status,
              0);
    EXPECT_TRUE(wait_until([&] { return focused(s, "listed-foot"); }, 10)) << s.list().dump();
    seen = wait_entries(s, {true, false}, "taskbar-activated");
    EXPECT_EQ(seen.size(), 2u) << describe(seen);

    // A window that goes leaves the list.
    xterm.signal(SIGTERM);
    ASSERT_TRUE(s.wait_list([](const json& l) { return l.size() == 1; }));
    seen = wait_entries(s, {true}, "taskbar-one-left");
    EXPECT_EQ(seen.size(), 1u) << describe(seen);
}

} // namespace
} // namespace bubbles::test
