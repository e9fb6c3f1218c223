// Laser pointers as pointer devices, end to end: the real compositor headless with real
// clients, the lasers arriving as camera frames (the simulated tabletop through
// sensing-camera, its laser placed where the test wants to point), or as a script through
// `bubblectl laser play`.
#include "harness.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

namespace bubbles::test {
namespace {

// The simulated camera sees 640×480; without a calibration its picture is stretched over the
// 1920×1080 table.
constexpr double camera_per_table_x = 640.0 / 1920, camera_per_table_y = 480.0 / 1080;

struct ScriptedLaser {
    Point at;                                       // table coordinates
    double appears = 0.2, vanishes = 3.0;           // seconds after the camera opens
    std::vector<std::pair<double, double>> presses; // trigger held, seconds
    std::string trigger = "blink";
};

// A scene of a bare table with the lasers, and the compositor switched over to it.
void point_lasers(Session& s, const std::vector<ScriptedLaser>& lasers,
                  const std::string& more_config) {
    static int scenes = 0;
    const std::string scene = s.runtime_dir + "/lasers-" + std::to_string(++scenes) + ".json";
    std::ofstream out(scene);
    out << "{\"table\": [640, 480], \"camera\": {\"blur\": 0.8, \"noise\": 2.0}, \"lasers\": [";
    for (size_t i = 0; i < lasers.size(); ++i) {
        const ScriptedLaser& l = lasers[i];
        out << (i ? "," : "") << "{\"at\": [" << l.at.first * camera_per_table_x << ", "
            << l.at.second * camera_per_table_y << "], \"appears\": " << l.appears
            << ", \"vanishes\": " << l.vanishes << ", \"trigger\": \"" << l.trigger
            << "\", \"presses\": [";
        for (size_t k = 0; k < l.presses.size(); ++k)
            out << (k ? "," : "") << "[" << l.presses[k].first << ", " << l.presses[k].second
                << "]";
        out << "]}";
    }
    out << "]}\n";
    out.close();
    std::ofstream(s.config_path) << "layout off\nsensing-scan off\nsensing-camera sim:" << scene
                                 << "\n"
                                 << more_config;
    s.compositor().signal_process(SIGHUP);
}

json laser_status(Session& s) {
    const CommandResult r = s.run(tool("BUBBLECTL", "bubblectl") + " --json laser status");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(s.compositor().alive()) << "the compositor died";
    return r.status == 0 ? json::parse(r.out) : json();
}

// Until every laser the status lists has left the table.
bool wait_lasers_gone(Session& s, size_t lasers) {
    return wait_until(
        [&] {
            const json st = laser_status(s);
            if (!st.is_object() || st["lasers"].size() != lasers) return false;
            for (const auto& l : st["lasers"])
                if (l["present"].get<bool>()) return false;
            return true;
        },
        20);
}

size_t count_of(const std::string& text, const std::string& what) {
    size_t n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

// A gtk-buttons bubble, its buttons' table points.
struct GtkApp {
    Process* process = nullptr;
    uint32_t id = 0;
    std::map<std::string, Point> table;
};

GtkApp start_gtk(Session& s, size_t nth) {
    GtkApp app;
    app.process = &s.spawn(tool("GTK_BUTTONS", "gtk-buttons"));
    const auto b = s.wait_list(
        [&](const json& l) {
            size_t n = 0;
            for (const auto& x : l)
                if (x["app_id"].get<std::string>().find("gtk-buttons") != std::string::npos &&
                    x["outline"].is_array())
                    ++n;
            return n >= nth;
        },
        30);
    EXPECT_TRUE(b) << s.compositor().err();
    if (!b) return app;
    for (const auto& x : *b)
        if (x["app_id"].get<std::string>().find("gtk-buttons") != std::string::npos)
            app.id = x["id"].get<uint32_t>(); // the newest
    EXPECT_TRUE(
        wait_until([&] { return app.process->out().find("ready") != std::string::npos; }, 15));
    for (const auto& [name, button] : gtk_buttons_of(app.process->out())) {
        const json where = s.map_surface(app.id, button.x, button.y).value_or(nullptr);
        if (where.is_object())
            app.table[name] = {where["x"].get<double>(), where["y"].get<double>()};
    }
    return app;
}

TEST(LaserPointers, ATriggerSeenByTheCameraClicksTheGtkButtonOnce) {
    Session s("layout off\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    GtkApp app = start_gtk(s, 1);
    ASSERT_TRUE(app.table.count("b5")) << app.process->out();
    // The dot rests on b5; its trigger is held from 1.0 to 1.5 s (blinking 3 frames off, 3 on).
    point_lasers(s, {{app.table["b5"], 0.2, 2.6, {{1.0, 1.5}}}}, "");
    ASSERT_TRUE(
        wait_until([&] { return app.process->out().find("clicked b5") != std::string::npos; }, 20))
        << "the laser's trigger did not click b5; the app says:\n"
        << app.process->out() << "\nlasers: " << laser_status(s).dump();
    // Until the laser has gone from the table: one click, and on b5 alone.
    ASSERT_TRUE(wait_lasers_gone(s, 1)) << laser_status(s).dump();
    EXPECT_EQ(count_of(app.process->out(), "clicked "), 1u) << app.process->out();
    const json st = laser_status(s);
    EXPECT_EQ(st["presses"], 1);
    EXPECT_EQ(st["lasers"][0]["source"], "camera");
    EXPECT_GT(st["latency_ms"]["samples"].get<int>(), 10);
    EXPECT_NEAR(st["lasers"][0]["x"].get<double>(), app.table["b5"].first, 4);
    EXPECT_NEAR(st["lasers"][0]["y"].get<double>(), app.table["b5"].second, 4);
    EXPECT_TRUE(s.compositor().alive());
}

// A frameless weston-eventdemo (every point of its surface its own widget) logging motion
// and buttons, and its bubble once it has a warp.
struct Eventdemo {
    Process* process = nullptr;
    json bubble;
};

Eventdemo start_eventdemo(Session& s) {
    Eventdemo demo;
    demo.process = &s.spawn("stdbuf -oL weston-eventdemo --no-border --log-motion --log-button");
    // Without its frame the demo sets no app_id.
    const auto b = s.wait_bubble("", 30);
    EXPECT_TRUE(b) << s.compositor().err();
    if (b) demo.bubble = *b;
    return demo;
}

TEST(LaserPointers, ALaserHeldOverEventdemoMovesItToTheInverseMappedPoint) {
    // Without edge scrolling: a laser resting in the ring would slide the content under it.
    Session s("layout off\nedge-scroll off\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const Eventdemo started = start_eventdemo(s);
    ASSERT_TRUE(started.bubble.is_object());
    Process& demo = *started.process;
    const json* b = &started.bubble;
    const uint32_t id = (*b)["id"].get<uint32_t>();
    // A point of the context ring, where the warp is far from the identity, with ring all
    // round it (the dot is found within a pixel or so of where it is aimed).
    const auto in_c = [&](double x, double y) {
        const auto m = s.map(id, x, y);
        return m && m->is_object() && (*m)["region"] == "C";
    };
    std::optional<Point> in_ring;
    const auto& bounds = (*b)["bounds"];
    for (int j = 1; j < 10 && !in_ring; ++j)
        for (int i = 1; i < 12 && !in_ring; ++i) {
            const double x =
                std::round(bounds["x"].get<double>() + bounds["width"].get<double>() * i / 12);
            const double y =
                std::round(bounds["y"].get<double>() + bounds["height"].get<double>() * j / 10);
            if (in_c(x, y) && in_c(x - 6, y) && in_c(x + 6, y) && in_c(x, y - 6) && in_c(x, y + 6))
                in_ring = Point{x, y};
        }
    ASSERT_TRUE(in_ring);
    point_lasers(s, {{*in_ring, 0.2, 1.6, {}}}, "edge-scroll off\n");
    ASSERT_TRUE(wait_until([&] { return last_eventdemo_motion(demo.out()).has_value(); }, 20))
        << "no motion reached weston-eventdemo: " << laser_status(s).dump();
    ASSERT_TRUE(wait_lasers_gone(s, 1)) << laser_status(s).dump();
    // Where the laser last pointed, mapped back through the bubble's warp, is where the demo
    // was told the pointer is.
    const json st = laser_status(s);
    const double lx = st["lasers"][0]["x"].get<double>(), ly = st["lasers"][0]["y"].get<double>();
    EXPECT_NEAR(lx, in_ring->first, 4);
    EXPECT_NEAR(ly, in_ring->second, 4);
    const auto predicted = s.map(id, lx, ly);
    ASSERT_TRUE(predicted && predicted->is_object());
    EXPECT_EQ((*predicted)["region"], "C");
    const auto got = last_eventdemo_motion(demo.out());
    ASSERT_TRUE(got);
    EXPECT_NEAR(got->first, (*predicted)["x"].get<double>(), 0.01);
    EXPECT_NEAR(got->second, (*predicted)["y"].get<double>(), 0.01);
    EXPECT_EQ(demo.out().find("button"), std::string::npos) << "a press without a trigger";
}

// Two weston-eventdemo windows: weston's toolkit takes input from every seat. (GTK 3 binds
// every seat too, but acts on the buttons of the first one only; see bubbles(5).)
TEST(LaserPointers, WithSeatsOfTheirOwnTwoLasersClickTwoAppsInTheSameSecond) {
    Session s("layout off\nedge-scroll off\nlaser-seats own\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const std::string demo_command =
        "stdbuf -oL weston-eventdemo --no-border --log-motion --log-button";
    Process& left = s.spawn(demo_command);
    ASSERT_TRUE(
        s.wait_list([](const json& l) { return l.size() == 1 && l[0]["outline"].is_array(); }, 30));
    Process& right = s.spawn(demo_command);
    const auto both = s.wait_list(
        [](const json& l) {
            return l.size() == 2 && l[0]["outline"].is_array() && l[1]["outline"].is_array();
        },
        30);
    ASSERT_TRUE(both) << s.compositor().err();
    // Each laser on the middle of its own bubble (they do not overlap), both triggers held over
    // the same frames, one blinking, one turning green.
    const Point a = centroid_table((*both)[0]), b = centroid_table((*both)[1]);
    point_lasers(s, {{a, 0.2, 2.6, {{1.0, 1.6}}, "blink"}, {b, 0.2, 2.6, {{1.0, 1.6}}, "colour"}},
                 "edge-scroll off\nlaser-seats own\n");
    const std::string pressed = "button: 272, state: pressed";
    std::optional<std::chrono::steady_clock::time_point> one, two;
    ASSERT_TRUE(wait_until(
        [&] {
            const auto now = std::chrono::steady_clock::now();
            if (!one && left.out().find(pressed) != std::string::npos) one = now;
            if (!two && right.out().find(pressed) != std::string::npos) two = now;
            return one && two;
        },
        20))
        << "left: " << left.out() << "\nright: " << right.out()
        << "\nlasers: " << laser_status(s).dump();
    EXPECT_LT(std::abs(std::chrono::duration<double>(*one - *two).count()), 1.0);
    ASSERT_TRUE(wait_lasers_gone(s, 2)) << laser_status(s).dump();
    const json st = laser_status(s);
    EXPECT_EQ(st["seats"], "own");
    // One press and one release each, and each demo saw only its own laser's.
    for (Process* demo : {&left, &right}) {
        EXPECT_EQ(count_of(demo->out(), pressed), 1u) << demo->out();
        EXPECT_EQ(count_of(demo->out(), "button: 272, state: released"), 1u) << demo->out();
    }
}

TEST(LaserPointers, AScriptPlaysThroughTheSameDevicesAndItsSpotShows) {
    Session s("layout off\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const Eventdemo started = start_eventdemo(s);
    ASSERT_TRUE(started.bubble.is_object());
    Process& demo = *started.process;
    const json* b = &started.bubble;
    const uint32_t id = (*b)["id"].get<uint32_t>();
    const Point centre = centroid_table(*b);
    const std::string ctl = tool("BUBBLECTL", "bubblectl");
    // A bad row: refused with its line, and nothing played.
    const std::string bad = s.runtime_dir + "/bad.csv";
    std::ofstream(bad) << "t_ms,laser,x,y,button\n0,1,100,100,0\n40,1,120,abc,0\n";
    const CommandResult refused = s.run(ctl + " laser play " + bad);
    EXPECT_NE(refused.status, 0);
    EXPECT_NE(refused.err.find("bad.csv:3"), std::string::npos) << refused.err;
    EXPECT_EQ(laser_status(s)["lasers"].size(), 0u);
    // Laser 1 rests off the bubble; laser 2 (a green spot: the demo's own content is red)
    // comes onto the bubble's centre, presses and releases there, and rests a while.
    const std::string script = s.runtime_dir + "/path.csv";
    {
        std::ofstream out(script);
        out << "t_ms,laser,x,y,button\n0,1,100,100,0\n";
        for (int i = 0; i <= 10; ++i)
            out << 20 + i * 20 << ",2," << centre.first - 50 + 5 * i << "," << centre.second
                << ",0\n";
        out << 260 << ",2," << centre.first << "," << centre.second << ",1\n";
        out << 320 << ",2," << centre.first << "," << centre.second << ",0\n";
        out << 3000 << ",2," << centre.first << "," << centre.second << ",0\n";
    }
    const CommandResult played = s.run(ctl + " laser play " + script);
    ASSERT_EQ(played.status, 0) << played.err;
    ASSERT_TRUE(
        wait_until([&] { return count_of(demo.out(), "button: 272, state: released") >= 1; }, 10))
        << demo.out();
    EXPECT_EQ(count_of(demo.out(), "button: 272, state: pressed"), 1u) << demo.out();
    const auto predicted = s.map(id, centre.first, centre.second);
    const auto got = last_eventdemo_motion(demo.out());
    ASSERT_TRUE(predicted && predicted->is_object() && got);
    EXPECT_NEAR(got->first, (*predicted)["x"].get<double>(), 0.01);
    EXPECT_NEAR(got->second, (*predicted)["y"].get<double>(), 0.01);
    // While it rests there, its green spot is drawn around the point (a ring of 28 px), and
    // laser 1's red one off the bubble.
    const json st = laser_status(s);
    ASSERT_EQ(st["lasers"].size(), 2u);
    EXPECT_EQ(st["lasers"][1]["source"], "script");
    EXPECT_TRUE(st["playing"]);
    const auto spot_pixels = [&](const Image& shot, Point at, bool green) {
        int n = 0;
        for (int dy = -14; dy <= 14; ++dy)
            for (int dx = -14; dx <= 14; ++dx) {
                const int x = int(at.first) + dx, y = int(at.second) + dy;
                if (!shot.contains(x, y)) continue;
                const uint32_t p = shot.at(x, y);
                const int r = (p >> 16) & 0xff, g = (p >> 8) & 0xff, bl = p & 0xff;
                if (green ? (g > 180 && r < 120 && bl < 120) : (r > 200 && g < 90 && bl < 90)) ++n;
            }
        return n;
    };
    const auto shot = s.screenshot("laser-spots");
    ASSERT_TRUE(shot);
    EXPECT_GT(spot_pixels(*shot, centre, true), 30) << "no green spot at laser 2";
    EXPECT_GT(spot_pixels(*shot, {100, 100}, false), 30) << "no red spot at laser 1";
    // When the script ends, the lasers go, and so do their spots.
    ASSERT_TRUE(wait_until([&] { return !laser_status(s)["playing"].get<bool>(); }, 10));
    EXPECT_FALSE(laser_status(s)["lasers"][1]["present"].get<bool>());
    const auto after = s.screenshot("laser-spots-gone");
    ASSERT_TRUE(after);
    EXPECT_EQ(spot_pixels(*after, centre, true), 0);
    EXPECT_EQ(spot_pixels(*after, {100, 100}, false), 0);
    EXPECT_TRUE(s.compositor().alive());
}

} // namespace
} // namespace bubbles::test
