// Ordinary apps as people run them: a GTK 4 header bar in the context ring that stays put,
// popups drawn one to one where their anchor shows, a configuration written after start,
// Qt on Wayland, and X windows that set no cursor.
#include "harness.hpp"
#include "shipped_config.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <csignal>
#include <sstream>
#include <tuple>

namespace bubbles::test {
namespace {

// The bubble's entry in a fresh list.
json entry_of(Session& s, uint32_t id) {
    return list_entry(s.list(), id);
}

Point focus_of(const json& b) {
    return {b["focus"][0].get<double>(), b["focus"][1].get<double>()};
}

// S's bounding box in the content frame: x0, y0, x1, y1.
std::array<double, 4> shape_box(const json& b) {
    std::array<double, 4> box{1e300, 1e300, -1e300, -1e300};
    for (const auto& p : b["shape"]) {
        box[0] = std::min(box[0], p[0].get<double>());
        box[1] = std::min(box[1], p[1].get<double>());
        box[2] = std::max(box[2], p[0].get<double>());
        box[3] = std::max(box[3], p[1].get<double>());
    }
    return box;
}

// Whether the content, slid by its focus offset, still covers S's box.
bool content_covers_s(const json& b) {
    const auto box = shape_box(b);
    const auto [fx, fy] = focus_of(b);
    const double w = b["content"]["width"].get<double>(), h = b["content"]["height"].get<double>();
    constexpr double slack = 0.5;
    return fx <= box[0] + slack && fy <= box[1] + slack && fx + w >= box[2] - slack &&
           fy + h >= box[3] - slack;
}

// The one popup of the bubble, once it has one (none: it never came).
std::optional<json> one_popup(Session& s, uint32_t id) {
    json popup;
    if (!wait_until(
            [&] {
                const json e = entry_of(s, id);
                if (e["popups"].size() != 1) return false;
                popup = e["popups"][0];
                return true;
            },
            10))
        return std::nullopt;
    return popup;
}

// For `seconds`, the focus offset stays where it was, the content covers S, and edge
// scrolling never starts; false (with why) at the first time one fails.
::testing::AssertionResult stays_put(Session& s, uint32_t id, Point focus, double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
        const json b = entry_of(s, id);
        const Point f = focus_of(b);
        if (std::hypot(f.first - focus.first, f.second - focus.second) > 0.01)
            return ::testing::AssertionFailure()
                   << "the focus offset went from " << focus.first << "," << focus.second << " to "
                   << f.first << "," << f.second;
        if (!content_covers_s(b))
            return ::testing::AssertionFailure() << "the content left S: " << b.dump();
        const json st = s.stats();
        if (st["seat"]["edge_scroll"] == "scrolling")
            return ::testing::AssertionFailure() << "edge scrolling started";
        sleep_for(0.1);
    }
    return ::testing::AssertionSuccess();
}

TEST(Apps, AGtk4HeaderBarInTheRingStaysPutWhenPressedWithAPopoverOpenAndUnderAResting) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    Process& app = s.spawn("gnome-calculator");
    const auto found = s.wait_bubble("calculator", 40);
    ASSERT_TRUE(found) << s.compositor().err() << app.err();
    const uint32_t id = (*found)["id"].get<uint32_t>();
    // Its size settles once GTK has laid it out.
    json b;
    ASSERT_TRUE(wait_until(
        [&] {
            b = entry_of(s, id);
            return b.contains("content") && b["content"]["width"].get<double>() >= 300;
        },
        20))
        << b.dump();
    const double gx = b["geometry"]["x"].get<double>(), gy = b["geometry"]["y"].get<double>();
    const double w = b["content"]["width"].get<double>();
    const auto at_window = [&](double x, double y) { return shown_at(s, id, gx + x, gy + y); };
    const Point start = focus_of(b);
    const Point middle = centroid_table(b);
    // The header bar lies in the ring: its empty part left of the title, and the title's
    // popover button.
    const Point bar = at_window(w * 0.28, 22);
    const Point title = at_window(w / 2, 22);
    ASSERT_EQ((*s.map(id, bar.first, bar.second))["region"], "C");

    // Brought up from S to the header bar and pressed there (as to drag the window).
    ASSERT_EQ(s.pointer(path_steps(middle, bar, 12) + "click 272").status, 0);
    EXPECT_TRUE(stays_put(s, id, start, 3)) << "after a press on the header bar";

    // The title's popover open for three seconds.
    ASSERT_EQ(s.pointer(path_steps(bar, title, 6) + "click 272").status, 0);
    // (A tooltip is a popup too, a short one: the popover is the tall one.)
    const auto popover_open = [&](const json& l) {
        const json e = list_entry(l, id);
        return std::any_of(e["popups"].begin(), e["popups"].end(),
                           [](const json& p) { return p["height"].get<double>() > 100; });
    };
    ASSERT_TRUE(s.wait_list(popover_open, 10)) << "no popover opened: " << entry_of(s, id).dump();
    EXPECT_TRUE(stays_put(s, id, start, 3)) << "with the popover open";
    EXPECT_FALSE(entry_of(s, id)["popups"].empty()) << "the popover went by itself";

    // Closed again from its button, and the pointer resting on the header bar.
    ASSERT_EQ(s.click_at(title.first, title.second).status, 0);
    ASSERT_TRUE(s.wait_list([&](const json& l) { return !popover_open(l); }, 10))
        << "the popover stays: " << entry_of(s, id).dump();
    EXPECT_TRUE(stays_put(s, id, start, 3)) << "with the pointer resting on the header bar";

    // Brought to the left edge beside the display (no control there) and resting, the
    // pointer still scrolls: as far as the content's edge reaches S's edge, and undo
    // takes the whole scroll back.
    const Point side = at_window(2, 150);
    ASSERT_EQ(s.pointer(path_steps(middle, side, 16)).status, 0);
    ASSERT_TRUE(s.wait_seat([](const json& seat) { return seat["edge_scroll"] == "scrolling"; }, 5))
        << s.stats()["seat"].dump();
    ASSERT_TRUE(s.wait_seat([](const json& seat) { return seat["edge_scroll"] == "idle"; }, 10))
        << "the scroll does not end: " << entry_of(s, id).dump();
    b = entry_of(s, id);
    const Point scrolled = focus_of(b);
    EXPECT_GT(scrolled.first, start.first + 10) << b.dump();
    EXPECT_NEAR(scrolled.first, shape_box(b)[0], 1.0) << "it stops where the content meets S";
    EXPECT_TRUE(content_covers_s(b)) << b.dump();
    ASSERT_EQ(s.run(bubblectl() + " undo " + std::to_string(id)).status, 0);
    const Point undone = focus_of(entry_of(s, id));
    EXPECT_NEAR(undone.first, start.first, 0.01);
    EXPECT_NEAR(undone.second, start.second, 0.01);
}

TEST(Apps, APopupNearTheEdgeOfSIsDrawnOneToOneWhereItsAnchorShowsAndTakesClicksThere) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    Process& app = s.spawn(tool("POPUP_CLIENT", "popup-client"));
    const auto found = s.wait_bubble("popups", 20);
    ASSERT_TRUE(found) << s.compositor().err() << app.err();
    const uint32_t id = (*found)["id"].get<uint32_t>();
    // A point of S 20 px inside its rightmost point: the popup reaches over the ring.
    const std::vector<Point> s_table = polygon_of((*found)["shape_table"]);
    const Point right = *std::max_element(s_table.begin(), s_table.end());
    const Point anchor{std::round(right.first - 20), std::round(right.second)};
    ASSERT_EQ((*s.map(id, anchor.first, anchor.second))["region"], "S");
    ASSERT_EQ(
        s.pointer(path_steps({anchor.first - 30, anchor.second}, anchor, 3) + "click 273").status,
        0);
    const json popup = one_popup(s, id).value_or(nullptr);
    ASSERT_TRUE(popup.is_object()) << entry_of(s, id).dump() << app.out();
    ASSERT_EQ(popup["width"], 240);
    ASSERT_EQ(popup["height"], 180);
    const int x0 = popup["x"].get<int>(), y0 = popup["y"].get<int>();
    // It hangs from the pointer (the client anchors it one pixel past the point pressed) and
    // reaches past the outline.
    EXPECT_NEAR(x0, anchor.first + 1, 1.5);
    EXPECT_NEAR(y0, anchor.second + 1, 1.5);
    EXPECT_GT(x0 + 240, right.first + 100);
    // Every pixel is the popup's own, one to one (the pointer off it first: its arrow would
    // cover some).
    s.move_pointer(60, 60);
    const auto shot = s.settled_screenshot("popup-one-to-one", 3);
    ASSERT_TRUE(shot);
    int exact = 0, read = 0;
    std::string first_wrong;
    for (int y = 0; y < 180; ++y)
        for (int x = 0; x < 240; ++x) {
            if (!shot->contains(x0 + x, y0 + y)) continue;
            ++read;
            const uint32_t want =
                static_cast<uint32_t>(x) << 16 | static_cast<uint32_t>(y) << 8 | 200;
            const uint32_t got = shot->at(x0 + x, y0 + y);
            if (got == want)
                ++exact;
            else if (first_wrong.empty())
                first_wrong =
                    std::to_string(x) + "," + std::to_string(y) + " shows " + std::to_string(got);
        }
    EXPECT_EQ(read, 240 * 180);
    EXPECT_EQ(exact, read) << "first wrong popup pixel: " << first_wrong;
    // A press near its far corner reaches it at that point.
    ASSERT_EQ(s.click_at(x0 + 230, y0 + 170).status, 0);
    EXPECT_TRUE(
        wait_until([&] { return app.out().find("popup press 230 170") != std::string::npos; }, 5))
        << app.out();
}

TEST(Apps, APopupThatWouldLeaveTheOutputFlipsAsItsPositionerAllows) {
    Session s("layout off\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    Process& app = s.spawn(tool("POPUP_CLIENT", "popup-client"));
    const auto found = s.wait_bubble("popups", 20);
    ASSERT_TRUE(found) << s.compositor().err() << app.err();
    const uint32_t id = (*found)["id"].get<uint32_t>();
    // The bubble low on the table: a menu opened near S's bottom would reach past its edge.
    ASSERT_EQ(s.run(bubblectl() + " move " + std::to_string(id) + " 960 900").status, 0);
    json b;
    ASSERT_TRUE(wait_until(
        [&] {
            b = entry_of(s, id);
            return std::abs(centroid_table(b).second - 900) < 40;
        },
        10))
        << b.dump();
    const std::vector<Point> s_table = polygon_of(b["shape_table"]);
    const Point bottom =
        *std::max_element(s_table.begin(), s_table.end(),
                          [](const Point& p, const Point& q) { return p.second < q.second; });
    const Point at{std::round(bottom.first), std::round(bottom.second - 10)};
    ASSERT_GT(at.second + 180, s.table_height) << "the test wants a popup that would not fit";
    ASSERT_EQ((*s.map(id, at.first, at.second))["region"], "S");
    ASSERT_EQ(s.pointer(path_steps({at.first - 20, at.second}, at, 2) + "click 273").status, 0);
    const json popup = one_popup(s, id).value_or(nullptr);
    ASSERT_TRUE(popup.is_object()) << app.out();
    // Flipped above the pointer, whole on the output.
    EXPECT_LE(popup["y"].get<double>() + 180, s.table_height) << popup.dump();
    EXPECT_NEAR(popup["y"].get<double>() + 180, at.second, 2) << popup.dump();
    EXPECT_NEAR(popup["x"].get<double>(), at.first + 1, 2) << popup.dump();
}

TEST(Apps, AnXMenuShowsUnwarpedWhereItOpened) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    ASSERT_FALSE(s.x_display.empty()) << "Xwayland did not start";
    Process& app = s.spawn("xterm -class menu-xterm -geometry 80x24 -e sleep 600");
    const auto b = s.wait_bubble("menu-xterm", 30);
    ASSERT_TRUE(b) << s.compositor().err() << app.err();
    const uint32_t id = (*b)["id"].get<uint32_t>();
    // Its main menu: Ctrl and the left button, held. The pointer goes there first.
    const std::vector<Point> s_table = polygon_of((*b)["shape_table"]);
    const Point right = *std::max_element(s_table.begin(), s_table.end());
    const Point at{std::round(right.first - 30), std::round(right.second)};
    ASSERT_EQ(s.pointer(path_steps({at.first - 30, at.second}, at, 3)).status, 0);
    HeldModifier ctrl(s, "ctrl");
    ASSERT_TRUE(ctrl.held());
    ASSERT_EQ(s.pointer("press 272").status, 0);
    json popup;
    ASSERT_TRUE(wait_until(
        [&] {
            const json e = entry_of(s, id);
            if (e["popups"].empty()) return false;
            popup = e["popups"][0];
            return true;
        },
        10))
        << entry_of(s, id).dump();
    // It opens about the pointer (X menus centre themselves on it) and reaches past S over
    // the ring, drawn whole and one to one: its one-pixel frame lies on the box's four edges.
    const double x0 = popup["x"].get<double>(), y0 = popup["y"].get<double>();
    const double w = popup["width"].get<double>(), h = popup["height"].get<double>();
    EXPECT_TRUE(at.first >= x0 && at.first < x0 + w && at.second >= y0 && at.second < y0 + h)
        << popup.dump();
    EXPECT_GT(x0 + w, right.first + 20) << "the menu does not reach over the ring";
    const auto shot = s.settled_screenshot("x-menu", 3);
    ASSERT_TRUE(shot);
    // (The frame is black; the table's background is dark but not black.)
    const auto dark = [&](int x, int y) { return shot->contains(x, y) && shot->at(x, y) == 0; };
    const int ix = static_cast<int>(x0), iy = static_cast<int>(y0);
    const int iw = static_cast<int>(w), ih = static_cast<int>(h);
    int frame = 0, frame_points = 0;
    for (int y = iy + 4; y < iy + ih - 4; ++y, frame_points += 2)
        frame += dark(ix, y) + dark(ix + iw - 1, y);
    for (int x = ix + 4; x < ix + iw - 4; ++x, frame_points += 2)
        frame += dark(x, iy) + dark(x, iy + ih - 1);
    EXPECT_GT(frame, frame_points * 95 / 100)
        << frame << " of " << frame_points << " points of the menu's frame where it shows";
    ASSERT_EQ(s.pointer("release 272").status, 0);
}

TEST(Apps, AGtkContextMenuOpenedNearTheEdgeOfSShowsAsItDoesInSAndItsLastItemTakesTheClick) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    Process& app = s.spawn(tool("GTK_BUTTONS", "gtk-buttons"));
    const auto found = s.wait_bubble("gtk-buttons", 30);
    ASSERT_TRUE(found) << s.compositor().err() << app.err();
    ASSERT_TRUE(wait_until([&] { return app.out().find("ready") != std::string::npos; }, 10));
    const uint32_t id = (*found)["id"].get<uint32_t>();
    const std::vector<Point> s_table = polygon_of((*found)["shape_table"]);
    const Point middle = centroid_table(*found);
    const Point bottom =
        *std::max_element(s_table.begin(), s_table.end(),
                          [](const Point& a, const Point& b) { return a.second < b.second; });
    // Opened at a point, its picture; then closed by a press on the window.
    const auto open_menu = [&](Point at, const std::string& shot_name) -> std::optional<Image> {
        const size_t before = app.out().size();
        if (s.pointer(path_steps({at.first + 20, at.second}, at, 2) + "click 273").status != 0)
            return std::nullopt;
        json popup;
        if (!wait_until(
                [&] {
                    const json e = entry_of(s, id);
                    if (e["popups"].empty()) return false;
                    popup = e["popups"].back();
                    return app.out().find("context", before) != std::string::npos;
                },
                10)) {
            ADD_FAILURE() << "no context menu at " << at.first << "," << at.second << ": "
                          << entry_of(s, id).dump();
            return std::nullopt;
        }
        s.move_pointer(40, 40);
        const auto shot = s.settled_screenshot(shot_name, 3);
        if (!shot) return std::nullopt;
        // The menu's own pixels, cut out where it shows.
        Image menu;
        menu.width = popup["width"].get<int>();
        menu.height = popup["height"].get<int>();
        const int x0 = popup["x"].get<int>(), y0 = popup["y"].get<int>();
        for (int y = 0; y < menu.height; ++y)
            for (int x = 0; x < menu.width; ++x)
                menu.pixels.push_back(shot->contains(x0 + x, y0 + y) ? shot->at(x0 + x, y0 + y)
                                                                     : 0xdeadbeef);
        return menu;
    };
    const auto in_s =
        open_menu({std::round(middle.first), std::round(middle.second - 60)}, "context-menu-in-s");
    ASSERT_TRUE(in_s);
    ASSERT_EQ(s.click_at(middle.first, middle.second).status, 0);
    ASSERT_TRUE(
        s.wait_list([&](const json& l) { return list_entry(l, id)["popups"].empty(); }, 10));
    const Point near_edge{std::round(bottom.first), std::round(bottom.second - 25)};
    ASSERT_EQ((*s.map(id, near_edge.first, near_edge.second))["region"], "S");
    const auto at_edge = open_menu(near_edge, "context-menu-near-the-edge");
    ASSERT_TRUE(at_edge);
    const json popup = entry_of(s, id)["popups"].back();
    // It runs down over the ring, and every item reads as it does in S.
    EXPECT_GT(popup["y"].get<double>() + popup["height"].get<double>(), bottom.second + 100);
    ASSERT_EQ(at_edge->width, in_s->width);
    ASSERT_EQ(at_edge->height, in_s->height);
    // (Its shadow, a margin of the surface, blends with what lies beneath: left out.)
    constexpr int shadow = 24;
    int same = 0, compared = 0;
    for (int y = shadow; y < in_s->height - shadow; ++y)
        for (int x = shadow; x < in_s->width - shadow; ++x) {
            const size_t i = static_cast<size_t>(y) * in_s->width + x;
            ++compared;
            same += at_edge->pixels[i] == in_s->pixels[i];
        }
    EXPECT_GT(compared, 20000);
    EXPECT_EQ(same, compared) << same << " of " << compared << " pixels as the menu shows in S";
    // Its last item, near its bottom.
    const double x = popup["x"].get<double>() + popup["width"].get<double>() / 2;
    const double y = popup["y"].get<double>() + popup["height"].get<double>() - 14;
    ASSERT_EQ(s.pointer(path_steps({x, y - 40}, {x, y}, 4) + "click 272").status, 0);
    EXPECT_TRUE(
        wait_until([&] { return app.out().find("activated item-8") != std::string::npos; }, 5))
        << app.out();
}

TEST(Apps, AConfigurationWrittenAfterStartIsFoundByReloadAndBySighup) {
    Session s; // no configuration file: the built-in defaults
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const std::string path = s.runtime_dir + "/config-home/bubbles/config";
    ASSERT_TRUE(write_text(path, "background #123456\nnonsense here\n"));
    const CommandResult r = s.run(bubblectl() + " --json reload");
    ASSERT_EQ(r.status, 0) << r.err;
    const json answer = json::parse(r.out, nullptr, false);
    ASSERT_TRUE(answer.is_object()) << r.out;
    EXPECT_EQ(answer["config"], path);
    ASSERT_EQ(answer["problems"].size(), 1u) << r.out;
    EXPECT_NE(answer["problems"][0].get<std::string>().find(path + ":2:"), std::string::npos)
        << r.out;
    const auto background_is = [&](uint32_t rgb, const std::string& name) {
        return wait_until(
            [&] {
                const auto shot = s.screenshot(name);
                return shot && shot->at(5, 5) == rgb;
            },
            5);
    };
    EXPECT_TRUE(background_is(0x123456, "reloaded-background"));
    // SIGHUP reads the same file again.
    ASSERT_TRUE(write_text(path, "background #654321\n"));
    s.compositor().signal_process(SIGHUP);
    EXPECT_TRUE(background_is(0x654321, "sighup-background"));
    EXPECT_TRUE(wait_until(
        [&] {
            return s.compositor().err().find("configuration reloaded from " + path) !=
                   std::string::npos;
        },
        5))
        << s.compositor().err();
}

TEST(Apps, AQtAppStartedByBubblesRunsOnWayland) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    ASSERT_FALSE(s.x_display.empty()) << "Xwayland did not start: an X app would not show";
    // Started by the compositor, with its environment (the test's has no XDG_SESSION_TYPE).
    ASSERT_EQ(s.run(bubblectl() + " exec featherpad").status, 0);
    // Either way it comes (an X window's class is FeatherPad): then its kind tells which.
    const auto b = s.wait_bubble_where(
        [](const json& e) {
            std::string id = e["app_id"].get<std::string>();
            std::transform(id.begin(), id.end(), id.begin(), ::tolower);
            return id.find("featherpad") != std::string::npos;
        },
        40);
    ASSERT_TRUE(b) << s.compositor().err() << s.list().dump();
    EXPECT_EQ((*b)["kind"], "xdg") << b->dump();
}

// The opaque pixels of a cursor (black and white: its edges and shadow blend with what lies
// beneath) in a square about the hotspot, as an offset from the hotspot and a colour each.
std::vector<std::tuple<int, int, uint32_t>> cursor_pixels(const Image& img, Point hotspot) {
    std::vector<std::tuple<int, int, uint32_t>> out;
    const int hx = static_cast<int>(std::lround(hotspot.first));
    const int hy = static_cast<int>(std::lround(hotspot.second));
    for (int dy = -24; dy <= 32; ++dy)
        for (int dx = -24; dx <= 32; ++dx) {
            if (!img.contains(hx + dx, hy + dy)) continue;
            const uint32_t c = img.at(hx + dx, hy + dy);
            if (c == 0x000000 || c == 0xffffff) out.emplace_back(dx, dy, c);
        }
    return out;
}

TEST(Apps, AnXWindowThatSetsNoCursorShowsTheThemesArrow) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    ASSERT_FALSE(s.x_display.empty()) << "Xwayland did not start";
    // The arrow the compositor shows over the bare table.
    const Point bare{200, 200};
    s.move_pointer(bare.first, bare.second);
    const auto table_shot = s.settled_screenshot("cursor-over-the-table", 3);
    ASSERT_TRUE(table_shot);
    const auto arrow = cursor_pixels(*table_shot, bare);
    ASSERT_GT(arrow.size(), 20u) << "no cursor drawn over the table";

    Process& app = s.spawn(tool("X_WINDOW", "x-window"));
    const auto b = s.wait_bubble("x-window", 30);
    ASSERT_TRUE(b) << s.compositor().err() << app.err();
    EXPECT_EQ((*b)["kind"], "xwayland");
    const Point middle = centroid_table(*b);
    const Point at{std::round(middle.first), std::round(middle.second)};
    ASSERT_EQ(s.pointer(path_steps({at.first - 20, at.second}, at, 4)).status, 0);
    ASSERT_TRUE(wait_until(
        [&] {
            const auto shot = s.screenshot("cursor-over-an-x-window");
            return shot && cursor_pixels(*shot, at).size() > 20;
        },
        10));
    const auto x_shot = s.settled_screenshot("cursor-over-an-x-window", 3);
    ASSERT_TRUE(x_shot);
    const auto over_x = cursor_pixels(*x_shot, at);
    // The same shape and colours: the theme's arrow, not X's cross.
    size_t same = 0;
    for (const auto& p : arrow) same += std::find(over_x.begin(), over_x.end(), p) != over_x.end();
    EXPECT_GE(static_cast<double>(same), 0.95 * static_cast<double>(arrow.size()))
        << same << " of " << arrow.size() << " arrow pixels; " << over_x.size()
        << " cursor pixels over the X window";
    EXPECT_LE(over_x.size(), arrow.size() + arrow.size() / 10);
}

TEST(Apps, ADialogThatClosesHandsTheKeyboardBackToItsWindowAtOnce) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    Process& app = s.spawn(tool("GTK_DIALOG", "gtk-dialog"));
    ASSERT_TRUE(wait_until([&] { return app.out().find("dialog shown") != std::string::npos; }, 30))
        << app.err();
    // Another window above both: the keyboard must still go back to the dialog's own.
    ASSERT_EQ(s.run(bubblectl() + " exec foot").status, 0);
    uint32_t dialog = 0, window = 0;
    ASSERT_TRUE(s.wait_list(
        [&](const json& l) {
            if (l.size() != 3) return false;
            for (const auto& b : l) {
                if (b["title"] == "tip of the day") dialog = b["id"].get<uint32_t>();
                if (b["title"] == "gtk-dialog") window = b["id"].get<uint32_t>();
            }
            return l.back()["app_id"] == "foot" && l.back()["outline"].is_array();
        },
        30))
        << s.list().dump();
    ASSERT_TRUE(dialog && window);
    // A click on the dialog (its one button) closes it; at once the window has the keyboard,
    // not the terminal on top.
    const json d = list_entry(s.list(), dialog);
    const Point middle = centroid_table(d);
    ASSERT_EQ(s.click_at(middle.first, middle.second).status, 0);
    ASSERT_TRUE(
        wait_until([&] { return app.out().find("dialog closed") != std::string::npos; }, 10))
        << app.out();
    json after;
    ASSERT_TRUE(s.wait_list(
        [&](const json& l) {
            after = l;
            for (const auto& b : l)
                if (b["id"] == dialog) return false;
            return true;
        },
        10));
    EXPECT_EQ(list_entry(after, window)["focused"], true) << after.dump();
}

} // namespace
} // namespace bubbles::test
