// Laser pointers as pointer devices, end to end: the real compositor headless with real
// clients, the lasers arriving as camera frames (the simulated tabletop through
// sensing-camera, its laser placed where the test wants to point), or as a script through
// `bubblectl laser play`.
#include "harness.hpp"
#include "interaction_helpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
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
    std::string more = ""; // more of the scene's laser object (its motion, how its dot looks)
};

// A dot as a camera sees it: a core that saturates every channel, bloom, leakage (the JSON
// members of a scene's laser), of a red laser unless another colour is given.
std::string camera_dot(const std::string& colour = "[1, 0.28, 0.2]") {
    return "\"colour\": " + colour + ", \"level\": 3000, \"spot\": 1.5, \"bloom\": [4, 0.05]";
}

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
            << ", \"vanishes\": " << l.vanishes << ", \"trigger\": \"" << l.trigger << "\", "
            << (l.more.empty() ? "" : l.more + ", ") << "\"presses\": [";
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
    const CommandResult r = s.run(bubblectl() + " --json laser status");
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
    const std::string ctl = bubblectl();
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
        // It rests there for ten seconds: long past what the checks below take on a loaded
        // machine, so that the lasers are still there when they are read.
        out << 10000 << ",2," << centre.first << "," << centre.second << ",0\n";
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
    ASSERT_TRUE(wait_until([&] { return !laser_status(s)["playing"].get<bool>(); }, 20));
    EXPECT_FALSE(laser_status(s)["lasers"][1]["present"].get<bool>());
    const auto after = s.screenshot("laser-spots-gone");
    ASSERT_TRUE(after);
    EXPECT_EQ(spot_pixels(*after, centre, true), 0);
    EXPECT_EQ(spot_pixels(*after, {100, 100}, false), 0);
    EXPECT_TRUE(s.compositor().alive());
}

// On a bare table a laser traces a bubble as the mouse does, its trigger held (blinking) as
// it circles: a circle of radius 150 about the table's middle, which the camera sees as an
// ellipse (its 640×480 picture is stretched over 1920×1080), gone round a little more than
// once.
TEST(LaserPointers, OnABareTableALasersTracedCircleBecomesABubbleOfItsArea) {
    Session s("layout off\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    ScriptedLaser circle{{960, 540}, 0.3, 4.8, {{1.0, 3.5}}};
    std::ostringstream motion;
    motion << "\"lissajous\": {\"centre\": [320, 240], \"radius\": [" << 150 * camera_per_table_x
           << ", " << 150 * camera_per_table_y
           << "], \"frequency\": [0.5, 0.5], \"phase\": [1.5707963, 0]}, " << camera_dot();
    circle.more = motion.str();
    point_lasers(s, {circle}, "");
    const auto made = s.wait_list([](const json& l) { return l.size() == 1; }, 20);
    ASSERT_TRUE(made) << s.compositor().err() << interaction(s).dump();
    const double area = polygon_area((*made)[0]["shape_table"]);
    std::printf("traced: %.0f px² of the circle's %.0f (%.1f %%), %zu points\n", area,
                M_PI * 150 * 150, 100 * area / (M_PI * 150 * 150),
                (*made)[0]["shape_table"].size());
    EXPECT_NEAR(area / (M_PI * 150 * 150), 1.0, 0.05) << (*made)[0]["shape_table"].dump();
    const Point c = shape_centre((*made)[0]);
    EXPECT_NEAR(c.first, 960, 10);
    EXPECT_NEAR(c.second, 540, 10);
    const json laser = pointer_state(s, "laser-1");
    ASSERT_TRUE(laser.is_object()) << interaction(s).dump();
    EXPECT_FALSE(laser.contains("menu")) << "the trace left a menu behind: " << laser.dump();
    EXPECT_EQ(laser["mode"], "navigate");
    EXPECT_TRUE(s.compositor().alive());
}

// The same trigger held still for a blink opens the menu there, drawn, to be pointed at; it
// traces nothing.
TEST(LaserPointers, OnABareTableATriggerWithoutMotionOpensTheMenu) {
    Session s("layout off\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    ScriptedLaser still{{1500, 800}, 0.3, 3.0, {{1.0, 1.3}}};
    still.more = camera_dot();
    point_lasers(s, {still}, "");
    ASSERT_TRUE(wait_until(
        [&] {
            const json p = pointer_state(s, "laser-1");
            return p.is_object() && p.contains("menu") && p["menu"]["shown"].get<bool>();
        },
        15))
        << interaction(s).dump() << s.compositor().err();
    const json menu = pointer_state(s, "laser-1")["menu"];
    EXPECT_NEAR(menu["x"].get<double>(), 1500, 6);
    EXPECT_NEAR(menu["y"].get<double>(), 800, 6);
    EXPECT_EQ(pointer_state(s, "laser-1")["stroke"], 0);
    EXPECT_TRUE(s.list().empty()) << s.list().dump();
}

// A laser of another hue (a yellow second colour of a dual pointer, which the default colours
// take for red) is measured by `bubblectl laser calibrate green`, kept in the state directory's
// laser-colours file and used at once; a bad file is named with its line when sensing starts.
TEST(LaserPointers, ALaserColourIsMeasuredByBubblectlKeptAndUsed) {
    Session s("layout off\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const std::string ctl = bubblectl();
    ScriptedLaser yellow{{960, 540}, 0.2, 60, {}, "colour", camera_dot("[1, 0.85, 0.1]")};
    point_lasers(s, {yellow}, "laser-trigger colour\n");
    const auto laser_1 = [&] {
        const json st = laser_status(s);
        return st.is_object() && !st["lasers"].empty() ? st["lasers"][0] : json();
    };
    ASSERT_TRUE(wait_until([&] { return laser_1().is_object() && laser_1()["present"]; }, 15))
        << laser_status(s).dump();
    EXPECT_FALSE(laser_1()["button"].get<bool>()) << "yellow is read as red at first";
    const CommandResult mauve = s.run(ctl + " laser calibrate mauve");
    EXPECT_NE(mauve.status, 0);
    EXPECT_NE(mauve.err.find("red or green"), std::string::npos) << mauve.err;
    EXPECT_EQ(std::count(mauve.err.begin(), mauve.err.end(), '\n'), 1) << mauve.err;
    const CommandResult started = s.run(ctl + " laser calibrate green");
    ASSERT_EQ(started.status, 0) << started.err;
    const auto sensing = [&] {
        const CommandResult r = s.run(ctl + " --json sensing status");
        return r.status == 0 ? json::parse(r.out) : json();
    };
    ASSERT_TRUE(wait_until(
        [&] {
            return sensing()["laser_colours"]["calibration"].get<std::string>().find(
                       "written to") != std::string::npos;
        },
        15))
        << sensing().dump();
    const json colours = sensing()["laser_colours"];
    EXPECT_GT(colours["green"][1].get<double>(), 0.6) << colours.dump();
    EXPECT_LT(colours["green"][2].get<double>(), 0.3) << colours.dump();
    const std::string file = s.state_home + "/bubbles/laser-colours";
    EXPECT_EQ(colours["file"], file);
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_NE(text.str().find("\ngreen 1.0000 0."), std::string::npos) << text.str();
    ASSERT_TRUE(wait_until([&] { return laser_1()["button"].get<bool>(); }, 10))
        << "the yellow dot is not read as green: " << laser_status(s).dump();
    // A bad laser-colours file: named with its line when sensing starts again, the defaults
    // used.
    std::ofstream(file) << "red 1 0.2 0.1\ngreen 1 0.85\n";
    point_lasers(s, {yellow}, "laser-trigger colour\nlaser-lost-frames 12\n");
    ASSERT_TRUE(wait_until(
        [&] { return s.compositor().err().find(file + ":2:") != std::string::npos; }, 10))
        << s.compositor().err();
    EXPECT_NE(sensing()["laser_colours"]["calibration"].get<std::string>().find(file + ":2:"),
              std::string::npos);
    EXPECT_TRUE(s.compositor().alive());
}

} // namespace
} // namespace bubbles::test
