// Pens: a scripted pen (`bubblectl tablet play`, a drawing tablet of the compositor's
// making) reaches a window that speaks tablet-v2 as a pen (GTK's button under it is pressed,
// and its protocol log shows what it was sent), and any other window as the pointer, its tip
// as the left button. Either way the pen's point goes through the inverse warp.
#include "harness.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>

namespace bubbles::test {
namespace {

struct PenRow {
    int t_ms;
    Point at;
    bool near, tip;
    double pressure;
};

void play_pen(Session& s, const std::vector<PenRow>& rows, const std::string& name) {
    const std::string path = s.runtime_dir + "/" + name + ".csv";
    std::ofstream out(path);
    out << "t_ms,x,y,near,tip,pressure\n";
    for (const auto& r : rows)
        out << r.t_ms << "," << r.at.first << "," << r.at.second << "," << r.near << "," << r.tip
            << "," << r.pressure << "\n";
    out.close();
    const CommandResult played = s.run(bubblectl() + " tablet play " + path);
    ASSERT_EQ(played.status, 0) << played.err;
}

// A hover, a touch of the tip and a lift, at one table point; the pen stays near.
std::vector<PenRow> tap_at(Point p) {
    return {{0, {p.first + 2, p.second}, true, false, 0},
            {60, p, true, false, 0},
            {120, p, true, true, 0.6},
            {180, p, true, false, 0}};
}

std::string pen_path(Session& s) {
    const json seat = s.stats()["seat"];
    return seat["pen"].is_string() ? seat["pen"].get<std::string>() : "none";
}

TEST(Tablet, APenReachesATabletWindowAsAPenAtTheWarpedPoint) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    Process& app = s.spawn("env WAYLAND_DEBUG=client " + tool("GTK_BUTTONS", "gtk-buttons"));
    const auto b = s.wait_bubble("gtk-buttons", 30);
    ASSERT_TRUE(b) << app.err().substr(0, 2000);
    ASSERT_TRUE(wait_until([&] { return app.out().find("ready") != std::string::npos; }, 15));
    const uint32_t id = (*b)["id"].get<uint32_t>();
    const auto buttons = gtk_buttons_of(app.out());
    ASSERT_TRUE(buttons.count("b5")) << app.out();
    const GtkButtonBox& b5 = buttons.at("b5");
    play_pen(s, tap_at(shown_at(s, id, b5.x, b5.y)), "pen-on-gtk");
    // The pen presses the button under it, and what GTK was sent says how: the pen came near
    // its surface, moved to the window point under it, touched and lifted.
    EXPECT_TRUE(wait_until([&] { return app.out().find("clicked b5") != std::string::npos; }, 10))
        << app.out();
    const std::regex pen("zwp_tablet_tool_v2@\\d+\\.motion\\(" + std::to_string(int(b5.x)) +
                         "\\.0+, " + std::to_string(int(b5.y)) +
                         "\\.0+\\)[\\s\\S]*zwp_tablet_tool_v2@\\d+\\.down\\([\\s\\S]*"
                         "zwp_tablet_tool_v2@\\d+\\.up\\(\\)");
    EXPECT_TRUE(wait_until([&] { return std::regex_search(app.err(), pen); }, 10))
        << "GTK was not sent the pen at " << b5.x << "," << b5.y;
    EXPECT_EQ(pen_path(s), "tablet");
}

TEST(Tablet, APenIsThePointerForAWindowThatKnowsNoTablets) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    Process& demo = s.spawn("stdbuf -oL weston-eventdemo --no-border --log-motion --log-button");
    const auto b = s.wait_bubble("", 30);
    ASSERT_TRUE(b) << s.compositor().err();
    const uint32_t id = (*b)["id"].get<uint32_t>();
    play_pen(s, tap_at(shown_at(s, id, 120, 90)), "pen-on-eventdemo");
    const auto got = eventdemo_motion(demo, 120, 90, 0.05, 10);
    ASSERT_TRUE(got) << "no motion reached weston-eventdemo: " << demo.out();
    EXPECT_NEAR(got->first, 120, 0.05);
    EXPECT_NEAR(got->second, 90, 0.05);
    // The tip is the left button, down and up.
    EXPECT_TRUE(wait_until(
        [&] {
            const std::string out = demo.out();
            return out.find("button: 272, state: pressed") != std::string::npos &&
                   out.find("button: 272, state: released") != std::string::npos;
        },
        10))
        << demo.out();
    EXPECT_EQ(pen_path(s), "pointer");

    // A bad script is refused with its file and line, and nothing is played.
    const std::string bad = s.runtime_dir + "/bad-pen.csv";
    std::ofstream(bad) << "t_ms,x,y,near,tip,pressure\n0,10,10,1,0,0\n10,10,10,0,1,0.5\n";
    const CommandResult refused = s.run(bubblectl() + " tablet play " + bad);
    EXPECT_NE(refused.status, 0);
    EXPECT_NE(refused.err.find(bad + ":3: a pen that touches is near"), std::string::npos)
        << refused.err;
}

} // namespace
} // namespace bubbles::test
