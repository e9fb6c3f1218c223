// Input through the inverse warp: the virtual-pointer protocol moves the pointer to table
// points, and real clients report where they were hit.
#include "harness.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <utility>

namespace bubbles::test {
namespace {

namespace fs = std::filesystem;

// Table points on a bubble, sorted by the region bubblectl says they fall in.
std::map<std::string, std::vector<Point>> sample_regions(Session& s, const json& b, int nx,
                                                         int ny) {
    std::map<std::string, std::vector<Point>> out;
    const auto& bounds = b["bounds"];
    const double x0 = bounds["x"].get<double>(), y0 = bounds["y"].get<double>();
    const double w = bounds["width"].get<double>(), h = bounds["height"].get<double>();
    for (int j = 1; j < ny; ++j)
        for (int i = 1; i < nx; ++i) {
            const double x = std::round(x0 + w * i / nx), y = std::round(y0 + h * j / ny);
            const auto m = s.map(b["id"].get<uint32_t>(), x, y);
            if (m && !m->is_null()) out[(*m)["region"].get<std::string>()].push_back({x, y});
        }
    return out;
}

TEST(Input, PointerReachesTheSurfacePointThatBubblectlPredicts) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    // Without its frame, so that every point of the surface is the demo's own widget.
    Process& demo =
        s.spawn("stdbuf -oL weston-eventdemo --no-border --log-motion --log-button --log-axis");
    // Without its frame the demo sets no app_id; it is the session's only bubble.
    const auto b = s.wait_bubble("", 30);
    ASSERT_TRUE(b) << s.compositor().err();
    const uint32_t id = (*b)["id"].get<uint32_t>();
    auto regions = sample_regions(s, *b, 12, 10);
    ASSERT_GE(regions["S"].size(), 4u);
    ASSERT_GE(regions["C"].size(), 4u);

    int checked = 0;
    for (const std::string region : {"S", "C"}) {
        const auto& points = regions[region];
        for (size_t k = 0; k < points.size(); k += std::max<size_t>(1, points.size() / 6)) {
            const auto [x, y] = points[k];
            const auto predicted = s.map(id, x, y);
            ASSERT_TRUE(predicted && !predicted->is_null());
            // A pointer that enters a surface gets no motion event for the point it entered
            // at: come from a neighbouring point.
            std::ostringstream steps;
            steps << "move " << x + 1 << " " << y << " move " << x << " " << y;
            ASSERT_EQ(s.pointer(steps.str()).status, 0);
            std::optional<Point> got;
            for (int tries = 0; tries < 50; ++tries) {
                got = last_eventdemo_motion(demo.out());
                if (got && std::abs(got->first - (*predicted)["x"].get<double>()) < 1e-6 + 0.05 &&
                    std::abs(got->second - (*predicted)["y"].get<double>()) < 0.05)
                    break;
                sleep_for(0.05);
            }
            ASSERT_TRUE(got) << "no motion reached weston-eventdemo";
            const Point at = got.value_or(Point{});
            // The compositor hands the client the point of the same mesh that bubblectl
            // maps with; wl_fixed_t has 1/256 px resolution.
            EXPECT_NEAR(at.first, (*predicted)["x"].get<double>(), 0.01)
                << region << " at " << x << "," << y;
            EXPECT_NEAR(at.second, (*predicted)["y"].get<double>(), 0.01)
                << region << " at " << x << "," << y;
            // And the point maps forward onto where the pointer is: within 1 px in S (the
            // identity there) and within a fraction of a pixel in C.
            const json back = s.map_surface(id, at.first, at.second).value_or(nullptr);
            ASSERT_TRUE(back.is_object());
            EXPECT_EQ(back["region"], region);
            EXPECT_NEAR(back["x"].get<double>(), x, region == "S" ? 0.02 : 0.5);
            EXPECT_NEAR(back["y"].get<double>(), y, region == "S" ? 0.02 : 0.5);
            if (region == "S") {
                // Inside S the warp is the identity: table minus pose, plus the geometry offset.
                const double sx = x - (*b)["pose"]["x"].get<double>(),
                             sy = y - (*b)["pose"]["y"].get<double>();
                EXPECT_NEAR((*predicted)["content_x"].get<double>(), sx, 1.0);
                EXPECT_NEAR((*predicted)["content_y"].get<double>(), sy, 1.0);
            }
            ++checked;
        }
    }
    EXPECT_GE(checked, 8);
    // Scrolling reaches the surface under the pointer too.
    const auto [sx, sy] = regions["S"].front();
    std::ostringstream scroll;
    scroll << "move " << sx << " " << sy << " scroll 10";
    ASSERT_EQ(s.pointer(scroll.str()).status, 0);
    for (int i = 0; i < 60 && demo.out().find("axis: vertical, value: 10.0") == std::string::npos;
         ++i)
        sleep_for(0.05);
    EXPECT_NE(demo.out().find("axis: vertical, value: 10.0"), std::string::npos)
        << "no scroll arrived";
}

TEST(Input, AClickPressesTheGtkButtonUnderTheWarpedPointer) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    Process& app = s.spawn(tool("GTK_BUTTONS", "gtk-buttons"));
    const auto b = s.wait_bubble("gtk-buttons", 30);
    ASSERT_TRUE(b) << s.compositor().err() << app.err();
    for (int i = 0; i < 100 && app.out().find("ready") == std::string::npos; ++i) sleep_for(0.05);
    const auto buttons = gtk_buttons_of(app.out());
    ASSERT_EQ(buttons.size(), 13u) << app.out();
    const uint32_t id = (*b)["id"].get<uint32_t>();

    std::map<std::string, int> regions_clicked;
    for (const std::string name : {"b5", "b6", "b0", "b11"}) {
        const GtkButtonBox& g = buttons.at(name);
        const json where = s.map_surface(id, g.x, g.y).value_or(nullptr);
        ASSERT_TRUE(where.is_object()) << name << " is not on the bubble";
        ASSERT_EQ(s.click_at(where["x"].get<double>(), where["y"].get<double>()).status, 0);
        const std::string expected = "clicked " + name + "\n";
        for (int i = 0; i < 60 && app.out().find(expected) == std::string::npos; ++i)
            sleep_for(0.05);
        EXPECT_NE(app.out().find(expected), std::string::npos)
            << name << " (" << where["region"] << ") was not pressed; the app says:\n"
            << app.out();
        ++regions_clicked[where["region"].get<std::string>()];
    }
    // The corner buttons sit in the compressed context ring, the middle ones in S.
    EXPECT_GE(regions_clicked["S"], 1);
    EXPECT_GE(regions_clicked["C"], 1);
}

TEST(Input, APopupMenuOpensUnwarpedBesideItsButtonAndTakesInputThere) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    Process& app = s.spawn(tool("GTK_BUTTONS", "gtk-buttons"));
    const auto b = s.wait_bubble("gtk-buttons", 30);
    ASSERT_TRUE(b) << s.compositor().err() << app.err();
    ASSERT_TRUE(wait_until([&] { return app.out().find("ready") != std::string::npos; }, 10));
    const auto buttons = gtk_buttons_of(app.out());
    ASSERT_TRUE(buttons.count("menu")) << app.out();
    const uint32_t id = (*b)["id"].get<uint32_t>();
    const GtkButtonBox& menu = buttons.at("menu");
    const Point button = shown_at(s, id, menu.x, menu.y);
    const auto closed = s.settled_screenshot("gtk-popup-closed");
    ASSERT_TRUE(closed);
    ASSERT_EQ(s.click_at(button.first, button.second).status, 0);
    // The menu is a popup of the bubble, not a bubble of its own, nor a warped surface of it.
    const std::optional<json> with_popup = s.wait_list([&](const json& l) {
        return l.size() == 1 && l[0]["id"] == id && l[0]["popups"].size() == 1;
    });
    ASSERT_TRUE(with_popup) << "no popup appeared: " << s.list().dump();
    EXPECT_EQ((*with_popup)[0]["surfaces"].size(), 1u);
    const json& popup = (*with_popup)[0]["popups"][0];
    // It hangs from the button's lower edge where the bubble shows it (its surface begins
    // above that by the width of its shadow).
    const Point lower_edge = shown_at(s, id, menu.x, menu.y + menu.h / 2);
    EXPECT_LE(popup["y"].get<double>(), lower_edge.second + 1) << popup.dump();
    EXPECT_GE(popup["y"].get<double>() + popup["height"].get<double>(), lower_edge.second + 20)
        << popup.dump();
    // Drawn where it is listed: most of its box looks other than before it opened.
    const auto shot = s.settled_screenshot("gtk-popup");
    ASSERT_TRUE(shot);
    const double px = popup["x"], py = popup["y"], pw = popup["width"], ph = popup["height"];
    int inside = 0, changed = 0;
    for (int y = int(py) + 4; y < int(py + ph) - 4; y += 2)
        for (int x = int(px) + 4; x < int(px + pw) - 4; x += 2) {
            if (!shot->contains(x, y)) continue;
            ++inside;
            if (shot->at(x, y) != closed->at(x, y)) ++changed;
        }
    EXPECT_GT(inside, 50);
    EXPECT_GT(changed, inside / 2) << "the popup is not drawn where it is listed";
    // Its one item fills it: a click at its centre, on the table as it shows.
    ASSERT_EQ(s.click_at(popup["x"].get<double>() + popup["width"].get<double>() / 2,
                         popup["y"].get<double>() + popup["height"].get<double>() / 2)
                  .status,
              0);
    EXPECT_TRUE(
        wait_until([&] { return app.out().find("activated menu-item") != std::string::npos; }, 10))
        << app.out();
}

std::string read_text(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

bool wait_for_text(const std::string& path, const std::string& text, double seconds = 10) {
    for (int i = 0; i < seconds * 20; ++i) {
        if (read_text(path).find(text) != std::string::npos) return true;
        sleep_for(0.05);
    }
    return false;
}

TEST(Input, WtypeTypesIntoTheFocusedBubbleAndFocusFollowsClick) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const std::string a = s.runtime_dir + "/typed-a", b = s.runtime_dir + "/typed-b";
    s.spawn("foot --app-id=typing-a sh -c 'cat > " + a + "'");
    const auto bubble_a = s.wait_bubble("typing-a", 30);
    ASSERT_TRUE(bubble_a);
    s.spawn("foot --app-id=typing-b sh -c 'cat > " + b + "'");
    ASSERT_TRUE(s.wait_bubble("typing-b", 30));
    // Both shells have run as far as cat (the redirections made the files).
    ASSERT_TRUE(wait_until([&] { return fs::exists(a) && fs::exists(b); }, 10));

    // The newest bubble has the keyboard.
    const CommandResult typed = s.run("wtype 'hello bubbles' && wtype -k Return");
    ASSERT_EQ(typed.status, 0) << typed.err;
    EXPECT_TRUE(wait_for_text(b, "hello bubbles\n")) << "typed: '" << read_text(b) << "'";
    EXPECT_EQ(read_text(a), "");

    // A click on the other bubble (in its focus shape) gives it the keyboard.
    const auto& shape = (*bubble_a)["shape"];
    double cx = 0, cy = 0;
    for (const auto& p : shape) cx += p[0].get<double>(), cy += p[1].get<double>();
    const Point centre = pose_apply((*bubble_a)["pose"], cx / shape.size(), cy / shape.size());
    s.move_pointer(centre.first, centre.second);
    s.click();
    ASSERT_TRUE(s.wait_list([](const json& l) {
        for (const auto& x : l)
            if (x["app_id"] == "typing-a") return x["focused"].get<bool>();
        return false;
    })) << "the click did not focus typing-a";
    const CommandResult typed_again = s.run("wtype 'second line' && wtype -k Return");
    ASSERT_EQ(typed_again.status, 0) << typed_again.err;
    EXPECT_TRUE(wait_for_text(a, "second line\n")) << "typed: '" << read_text(a) << "'";
    EXPECT_EQ(read_text(b), "hello bubbles\n");
}

TEST(Input, CopyAndPasteBetweenClients) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    // wl-copy serves the selection from the background until another client replaces it.
    s.spawn("wl-copy --foreground 'a line from one client'");
    CommandResult pasted;
    for (int i = 0; i < 40; ++i) {
        pasted = s.run("wl-paste --no-newline", 5);
        if (pasted.out == "a line from one client") break;
        sleep_for(0.1);
    }
    EXPECT_EQ(pasted.status, 0) << pasted.err;
    EXPECT_EQ(pasted.out, "a line from one client");
    s.spawn("wl-copy --foreground --primary 'the primary selection'");
    for (int i = 0; i < 40; ++i) {
        pasted = s.run("wl-paste --primary --no-newline", 5);
        if (pasted.out == "the primary selection") break;
        sleep_for(0.1);
    }
    EXPECT_EQ(pasted.out, "the primary selection");
}

} // namespace
} // namespace bubbles::test

namespace bubbles::test {

// Whether the drag icon (40 × 40 magenta) shows with its corner at table point (x, y): read
// beyond the pointer's arrow, which covers the corner.
bool icon_at(const Image& img, int x, int y) {
    for (const auto& [dx, dy] : {std::pair{30, 30}, std::pair{36, 8}, std::pair{8, 36}})
        if (img.at(x + dx, y + dy) != 0xcc33ccu) return false;
    return true;
}

TEST(Input, ADragShowsItsIconAtThePointerUntilItEnds) {
    Session s("layout off\nedge-scroll off\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    Process& app = s.spawn(tool("DRAG_CLIENT", "drag-client"));
    const auto b = s.wait_bubble("dragger");
    ASSERT_TRUE(b) << app.err();
    const auto outline = polygon_of((*b)["outline"]);
    const Point c = centroid_table(*b);
    const std::vector<Point> stops = {{150, 950}, {1500, 950}};
    for (const auto& [x, y] : stops)
        ASSERT_FALSE(polygon_contains(outline, x, y)) << "the table point is on the bubble";
    // A press on the window starts a drag; the icon follows the pointer over the table.
    ASSERT_EQ(s.pointer("move " + std::to_string(std::lround(c.first) + 1) + " " +
                        std::to_string(std::lround(c.second)) + " move " +
                        std::to_string(std::lround(c.first)) + " " +
                        std::to_string(std::lround(c.second)) + " press 272")
                  .status,
              0);
    ASSERT_TRUE(wait_until([&] { return app.out().find("dragging") != std::string::npos; }, 10))
        << app.out() << app.err();
    std::optional<Image> shot;
    const auto shows = [&](const std::string& name, auto&& pred) {
        return wait_until(
            [&] {
                shot = s.screenshot(name);
                return shot && pred(*shot);
            },
            10);
    };
    ASSERT_EQ(s.pointer("move 151 950 move 150 950").status, 0);
    EXPECT_TRUE(shows("drag-icon-first", [](const Image& i) { return icon_at(i, 150, 950); }))
        << "no icon at the pointer";
    // Moved on: it shows at the new place, and is gone from the old one.
    ASSERT_EQ(s.pointer("move 1501 950 move 1500 950").status, 0);
    EXPECT_TRUE(shows("drag-icon-moved", [](const Image& i) {
        return icon_at(i, 1500, 950) && !icon_at(i, 150, 950);
    })) << "the icon did not follow the pointer";
    // Let go over the bare table: the drag ends, and its icon with it.
    ASSERT_EQ(s.pointer("release 272").status, 0);
    EXPECT_TRUE(wait_until(
        [&] {
            const std::string out = app.out();
            return out.find("cancelled") != std::string::npos ||
                   out.find("dropped") != std::string::npos;
        },
        10))
        << app.out();
    EXPECT_TRUE(shows("drag-icon-gone", [](const Image& i) { return !icon_at(i, 1500, 950); }))
        << "the icon stayed after the drag";
}

// Paper 6.4: the pointer brought to a bubble's outer edge and resting there scrolls the
// content towards it; moved into S it stops. With edge-scroll off nothing scrolls.
TEST(Input, APointerRestingAtABubblesEdgeScrollsItsContent) {
    double scroll_took = 1.5; // measured with edge-scroll on, then the wait with it off
    for (const bool on : {true, false}) {
        SCOPED_TRACE(on ? "edge-scroll on" : "edge-scroll off");
        Session s(on ? "" : "edge-scroll off\n");
        s.spawn("foot --app-id=edge sh -c 'seq 1 200; exec sleep 600'");
        const auto b = s.wait_bubble("edge", 30);
        ASSERT_TRUE(b) << s.compositor().err();
        const uint32_t id = (*b)["id"].get<uint32_t>();
        // A point 6 px inside the outline's rightmost point, towards the middle of S.
        const auto outline = polygon_of((*b)["outline"]), shape = polygon_of((*b)["shape_table"]);
        Point right = outline[0], centre{0, 0};
        for (const auto& p : outline)
            if (p.first > right.first) right = p;
        for (const auto& [x, y] : shape) centre.first += x, centre.second += y;
        centre.first /= double(shape.size()), centre.second /= double(shape.size());
        const double dx = centre.first - right.first, dy = centre.second - right.second;
        const double len = std::hypot(dx, dy);
        const Point edge{right.first + 6 * dx / len, right.second + 6 * dy / len};
        const auto at = s.map(id, edge.first, edge.second);
        ASSERT_TRUE(at);
        ASSERT_EQ((*at)["region"], "C"); // the context ring

        const auto focus_x = [&] {
            for (const auto& e : s.list())
                if (e["id"] == id) return e["focus"][0].get<double>();
            return 0.0;
        };
        const double before = focus_x();
        const auto started = std::chrono::steady_clock::now();
        // Brought there from S, as a hand does (landing there from off the bubble, or by a
        // click, scrolls nothing).
        ASSERT_EQ(s.pointer(path_steps(centre, edge, 12)).status, 0);
        if (!on) {
            // Three times as long as it took to scroll 50 px with edge-scroll on.
            sleep_for(3 * scroll_took);
            EXPECT_EQ(focus_x(), before);
            EXPECT_EQ(s.list().size(), 1u) << "the compositor answers";
            continue;
        }
        // The content under the pointer comes towards S: leftwards.
        ASSERT_TRUE(wait_until([&] { return focus_x() < before - 50; }, 10))
            << "no scrolling: " << focus_x() << " from " << before;
        scroll_took = std::max(
            0.3, std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
        s.move_pointer(centre.first, centre.second);
        // It stops: two readings the scrolling time apart are the same.
        double stopped = focus_x();
        ASSERT_TRUE(wait_until(
            [&] {
                sleep_for(scroll_took);
                const double now = focus_x();
                return std::exchange(stopped, now) == now;
            },
            10))
            << "the scrolling never stopped";
    }
}

} // namespace bubbles::test
