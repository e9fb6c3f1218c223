// The everyday session with the configuration that is installed: its key bindings (sent
// through a virtual keyboard), the launcher on layer-shell taking the keyboard, plain view,
// bubblectl's session commands, and a bad bind line reported while the rest applies.
#include "harness.hpp"
#include "interaction_helpers.hpp"
#include "picture_checks.hpp"
#include "shipped_config.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace bubbles::test {
namespace {

std::optional<json> focused(Session& s) {
    for (const auto& b : s.list())
        if (b["focused"] == true) return b;
    return std::nullopt;
}

TEST(SessionKeys, SuperReturnOpensATerminalAndSuperQClosesTheFocusedWindow) {
    Session s(shipped_config());
    ASSERT_TRUE(s.started()) << s.compositor().err();
    ASSERT_EQ(keys(s, {"logo"}, "Return").status, 0);
    const auto foot = s.wait_bubble("foot", 30);
    ASSERT_TRUE(foot) << s.compositor().err();
    ASSERT_TRUE(s.wait_list([](const json& l) { return l.size() == 1 && l[0]["focused"]; }, 10));
    ASSERT_EQ(keys(s, {"logo"}, "q").status, 0);
    EXPECT_TRUE(s.wait_list([](const json& l) { return l.empty(); }, 15)) << s.list().dump();
    EXPECT_TRUE(s.compositor().alive());
}

// keyboard-shortcuts-inhibit: the window with the keyboard that asks for every key gets
// Super+Return itself, no terminal opens; once it lets go, the binding works again.
TEST(SessionKeys, AWindowThatInhibitsShortcutsGetsTheKeysOfTheBindings) {
    Session s(shipped_config());
    ASSERT_TRUE(s.started()) << s.compositor().err();
    Process& client = s.spawn(tool("SHORTCUTS_CLIENT", "shortcuts-client"));
    ASSERT_TRUE(s.wait_bubble("shortcuts", 30)) << client.err();
    ASSERT_TRUE(
        wait_until([&] { return client.out().find("inhibitor active") != std::string::npos; }, 10))
        << "the inhibitor of the focused window was not made active: " << client.out();
    ASSERT_EQ(keys(s, {"logo"}, "Return").status, 0);
    // The key itself reached the window: the binding had its chance.
    ASSERT_TRUE(wait_until(
        [&] { return client.out().find("key Return pressed") != std::string::npos; }, 10))
        << client.out();
    // A terminal started after the key has had time to map shows whether the key started
    // one too: it would have come first.
    ASSERT_EQ(s.ctl("exec 'foot --app-id=later'").status, 0);
    const auto later = s.wait_bubble("later", 30);
    ASSERT_TRUE(later) << s.compositor().err();
    for (const auto& b : s.list())
        EXPECT_NE(b["app_id"], "foot") << "a terminal opened while shortcuts were inhibited";
    ASSERT_EQ(s.ctl("close " + std::to_string((*later)["id"].get<uint32_t>())).status, 0);
    ASSERT_TRUE(s.wait_list([](const json& l) { return l.size() == 1; }, 15));
    // The window that inhibits has the keyboard again.
    ASSERT_EQ(s.ctl("focus " + std::to_string(s.list()[0]["id"].get<uint32_t>())).status, 0);
    // Escape: the window destroys its inhibitor; Super+Return opens a terminal again.
    ASSERT_EQ(s.run("wtype -k Escape").status, 0);
    ASSERT_TRUE(wait_until(
        [&] { return client.out().find("inhibitor destroyed") != std::string::npos; }, 10));
    ASSERT_EQ(keys(s, {"logo"}, "Return").status, 0);
    EXPECT_TRUE(s.wait_bubble("foot", 30)) << s.compositor().err();
}

TEST(SessionKeys, AltTabGoesThroughTheBubblesAndAltShiftTabBack) {
    Session s(shipped_config());
    ASSERT_TRUE(s.started()) << s.compositor().err();
    s.spawn("foot");
    ASSERT_TRUE(s.wait_bubble("foot", 30));
    s.spawn(tool("GTK_BUTTONS", "gtk-buttons"));
    ASSERT_TRUE(s.wait_bubble("gtk-buttons", 30));
    ASSERT_TRUE(s.wait_list(
        [](const json& l) {
            return l.size() == 2 && (l[0]["focused"] == true || l[1]["focused"] == true);
        },
        10));
    const std::string first = (*focused(s))["app_id"];
    ASSERT_EQ(keys(s, {"alt"}, "Tab").status, 0);
    ASSERT_TRUE(wait_until(
        [&] {
            const auto f = focused(s);
            return f && (*f)["app_id"] != first;
        },
        10))
        << s.list().dump();
    ASSERT_EQ(keys(s, {"alt", "shift"}, "Tab").status, 0);
    EXPECT_TRUE(wait_until(
        [&] {
            const auto f = focused(s);
            return f && (*f)["app_id"] == first;
        },
        10))
        << s.list().dump();
}

std::string read_file(const std::string& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// A terminal whose keys are written to `file` (cat in foot), once it has the keyboard.
std::optional<json> start_typist(Session& s, const std::string& file) {
    s.spawn("foot --app-id typist sh -c 'cat > " + file + "'");
    const auto typist = s.wait_bubble("typist", 30);
    if (!typist || !s.wait_list([](const json& l) { return l.size() == 1 && l[0]["focused"]; }, 10))
        return std::nullopt;
    return typist;
}

TEST(SessionKeys, SuperDOpensTheLauncherWhichTakesTheKeyboardAndStartsWhatIsTyped) {
    Session s(shipped_config());
    ASSERT_TRUE(s.started()) << s.compositor().err();
    // A terminal has the keyboard first: what reaches it is written to a file.
    const std::string typed = s.runtime_dir + "/typed";
    const auto typist = start_typist(s, typed);
    ASSERT_TRUE(typist);
    const auto before = s.settled_screenshot("launcher-before");
    ASSERT_EQ(keys(s, {"logo"}, "d").status, 0);
    // The launcher shows (a layer surface over the table)...
    std::optional<Image> shown;
    int changed = 0;
    ASSERT_TRUE(before);
    ASSERT_TRUE(wait_until(
        [&] {
            shown = s.screenshot("launcher-shown");
            changed = shown ? differing(*before, *shown, {960, 540}, 150) : 0;
            // fuzzel's box covers the whole disc (70,681 of its 70,686 pixels changed).
            return changed > 0.8 * M_PI * 150 * 150;
        },
        15))
        << "fuzzel did not show: " << changed << " pixels changed about the output's centre";
    // ...and what is typed goes to it: foot, Return, and foot starts.
    ASSERT_EQ(s.run("wtype foot").status, 0);
    ASSERT_EQ(s.run("wtype -k Return").status, 0);
    ASSERT_TRUE(s.wait_list([](const json& l) { return l.size() == 2; }, 30)) << s.list().dump();
    EXPECT_EQ(read_file(typed), "") << "the terminal below got the keys";
    // The launcher gone, the keyboard goes where it is given: the same keys now reach the
    // terminal.
    ASSERT_EQ(
        s.run(bubblectl() + " focus " + std::to_string((*typist)["id"].get<uint32_t>())).status, 0);
    ASSERT_EQ(s.run("wtype foot").status, 0);
    ASSERT_EQ(s.run("wtype -k Return").status, 0);
    EXPECT_TRUE(wait_until([&] { return read_file(typed) == "foot\n"; }, 10)) << read_file(typed);
}

json session_lock(Session& s) {
    return s.stats()["session_lock"];
}

// swaylock 1.7 locks through ext-session-lock-v1: the session stays locked when it dies, and
// only a locker's unlock opens it again.
TEST(SessionKeys, SwaylockLocksTheSessionAndItStaysLockedWhenSwaylockIsKilled) {
    Session s(shipped_config());
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const std::string typed = s.runtime_dir + "/typed";
    ASSERT_TRUE(start_typist(s, typed));
    // Locked (in red, to be told from the table), the whole output is the lock screen...
    Process& lock = s.spawn("swaylock -c ff0000");
    std::optional<Image> shot;
    ASSERT_TRUE(wait_until(
        [&] {
            shot = s.screenshot("locked");
            return shot && shot->at(5, 5) == 0xff0000u &&
                   shot->at(shot->width - 5, shot->height - 5) == 0xff0000u;
        },
        15))
        << "swaylock does not cover the output: " << lock.err();
    EXPECT_TRUE(lock.alive()) << lock.err();
    const json locked = session_lock(s);
    EXPECT_EQ(locked["locked"], true) << locked.dump();
    EXPECT_EQ(locked["abandoned"], false) << locked.dump();
    // ...keys typed go to it, not to the terminal, and no binding runs (Super+Return would
    // open a terminal), nor does a right click open the menu.
    const auto nothing_gets_through = [&](const std::string& when) {
        SCOPED_TRACE(when);
        ASSERT_EQ(s.run("wtype foot").status, 0);
        ASSERT_EQ(s.run("wtype -k Return").status, 0);
        ASSERT_EQ(keys(s, {"logo"}, "Return").status, 0);
        ASSERT_EQ(s.pointer("move 300 700 press 273 release 273").status, 0);
        EXPECT_EQ(read_file(typed), "") << "the terminal got keys typed into the lock";
        EXPECT_EQ(s.list().size(), 1u) << "a binding ran while locked";
        const CommandResult status = s.run(bubblectl() + " --json interaction status");
        ASSERT_EQ(status.status, 0);
        EXPECT_EQ(json::parse(status.out)["menus_opened"], 0) << "the menu opened while locked";
    };
    nothing_gets_through("swaylock up");
    // Killed: the session stays locked, in the solid lock colour, and still takes nothing.
    lock.signal(SIGKILL);
    ASSERT_TRUE(wait_until([&] { return !lock.alive(); }, 10));
    ASSERT_TRUE(wait_until([&] { return session_lock(s)["abandoned"] == true; }, 10))
        << session_lock(s).dump();
    EXPECT_EQ(session_lock(s)["locked"], true);
    ASSERT_TRUE(wait_until(
        [&] {
            shot = s.screenshot("locker-killed");
            return shot && shot->at(shot->width / 2, shot->height / 2) == 0x000000u &&
                   shot->at(shot->width - 5, shot->height - 5) == 0x000000u;
        },
        10))
        << "the session shows after its locker died";
    nothing_gets_through("swaylock killed");
    // A new locker locks the abandoned session and unlocks it: input comes back.
    Process& locker = s.spawn(tool("SESSION_LOCKER", "session-locker") + " 00ff00 1500");
    ASSERT_TRUE(wait_until([&] { return locker.out().find("locked") != std::string::npos; }, 10))
        << locker.err();
    ASSERT_TRUE(wait_until([&] { return locker.out().find("unlocked") != std::string::npos; }, 10))
        << locker.out() << locker.err();
    EXPECT_EQ(session_lock(s)["locked"], false);
    ASSERT_TRUE(wait_until(
        [&] {
            const auto after = s.screenshot("unlocked");
            return after && after->at(5, 5) == 0x202830u;
        },
        10));
    ASSERT_EQ(s.run("wtype back").status, 0);
    ASSERT_EQ(s.run("wtype -k Return").status, 0);
    EXPECT_TRUE(wait_until([&] { return read_file(typed) == "back\n"; }, 10)) << read_file(typed);
}

// A menu open with its grab when the session locks: the grab ends, and what is typed
// reaches the locker, not the app (whose menu would take a password, and act on Return).
TEST(SessionKeys, LockingWhileAMenuHoldsItsGrabSendsNoKeyToTheApp) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    Process& app = s.spawn(tool("POPUP_CLIENT", "popup-client"));
    const auto b = s.wait_bubble("popups", 20);
    ASSERT_TRUE(b) << app.err();
    // The app has the keyboard (a first key makes the keyboard there is none of headless)...
    ASSERT_EQ(s.run("wtype x").status, 0);
    ASSERT_TRUE(wait_until([&] { return app.out().find("key ") != std::string::npos; }, 10))
        << "the app does not get keys: " << app.out();
    // ...and keeps it through its menu's grab.
    const Point middle = centroid_table(*b);
    ASSERT_EQ(
        s.pointer(path_steps({middle.first - 20, middle.second}, middle, 2) + "click 273").status,
        0);
    ASSERT_TRUE(wait_until([&] { return app.out().find("popup ") != std::string::npos; }, 10))
        << app.out();
    const size_t opened = app.out().size();
    ASSERT_EQ(s.run("wtype a").status, 0);
    ASSERT_TRUE(wait_until([&] { return app.out().find("key ", opened) != std::string::npos; }, 10))
        << "the app does not get keys while its menu is open: " << app.out();
    const size_t before = app.out().size();
    Process& locker = s.spawn(tool("SESSION_LOCKER", "session-locker") + " 00ff00");
    ASSERT_TRUE(wait_until([&] { return locker.out().find("shown") != std::string::npos; }, 10))
        << locker.err();
    ASSERT_TRUE(
        wait_until([&] { return app.out().find("popup done", before) != std::string::npos; }, 10))
        << "the menu's grab outlived the lock: " << app.out();
    ASSERT_EQ(s.run("wtype secret").status, 0);
    ASSERT_EQ(s.run("wtype -k Return").status, 0);
    // The locker gets all seven (wtype numbers the keys of a keymap of its own); the app none.
    const auto keys_of = [](const std::string& out) {
        size_t n = 0;
        for (size_t at = out.find("key "); at != std::string::npos; at = out.find("key ", at + 1))
            ++n;
        return n;
    };
    EXPECT_TRUE(wait_until([&] { return keys_of(locker.out()) == 7; }, 10))
        << "the locker did not get the keys: " << locker.out();
    EXPECT_EQ(app.out().find("key ", before), std::string::npos)
        << "keys typed into the lock reached the app: " << app.out().substr(before);
}

TEST(SessionKeys, OneLockerAtATimeAndAnOutputWithoutALockSurfaceShowsTheLockColour) {
    Session s("lock-colour #0000ff\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    Process& first = s.spawn(tool("SESSION_LOCKER", "session-locker") + " 00ff00");
    ASSERT_TRUE(wait_until([&] { return first.out().find("shown") != std::string::npos; }, 10))
        << first.err();
    // A second locker is refused while the first one lives.
    Process& second = s.spawn(tool("SESSION_LOCKER", "session-locker") + " ff00ff 100");
    EXPECT_TRUE(wait_until([&] { return second.out().find("finished") != std::string::npos; }, 10))
        << second.out() << second.err();
    std::optional<Image> shot;
    EXPECT_TRUE(wait_until(
        [&] {
            shot = s.screenshot("first-locker");
            return shot && shot->at(shot->width / 2, shot->height / 2) == 0x00ff00u;
        },
        10));
    // A new output while locked shows the lock colour until the locker covers it.
    ASSERT_EQ(s.run(bubblectl() + " output create").status, 0);
    EXPECT_TRUE(wait_until(
        [&] {
            shot = s.screenshot("new-output-while-locked");
            return shot && shot->width > 1920 && shot->at(1920 + 960, 540) == 0x0000ffu &&
                   shot->at(960, 540) == 0x00ff00u;
        },
        10))
        << "the new output shows the session";
    EXPECT_EQ(session_lock(s)["locked"], true);
}

TEST(SessionKeys, SwayidleWaitsWhileKeysAreTypedAndFiresOnceTheyStop) {
    Session s(shipped_config());
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const std::string typed = s.runtime_dir + "/typed", fired = s.runtime_dir + "/idle";
    ASSERT_TRUE(start_typist(s, typed));
    Process& idle = s.spawn("swayidle -w timeout 2 'touch " + fired + "'");
    // Idle for two seconds: it fires (so its timer runs).
    ASSERT_TRUE(wait_until([&] { return std::filesystem::exists(fired); }, 15)) << idle.err();
    // Back from idle by a pointer's move; then sixteen keys 250 ms apart from one virtual
    // keyboard (no program started between them), four seconds of typing: every key is
    // activity, so it never fires.
    std::filesystem::remove(fired);
    ASSERT_EQ(s.pointer("move 100 100 move 101 101").status, 0);
    const auto typing = std::chrono::steady_clock::now();
    ASSERT_EQ(s.run("wtype -d 250 aaaaaaaaaaaaaaaa").status, 0);
    EXPECT_GE(std::chrono::steady_clock::now() - typing, std::chrono::seconds(3))
        << "the keys came faster than asked";
    EXPECT_FALSE(std::filesystem::exists(fired)) << "idle while typing";
    ASSERT_EQ(s.run("wtype -k Return").status, 0);
    EXPECT_TRUE(wait_until([&] { return read_file(typed).find("aaaa") != std::string::npos; }, 10))
        << "the keys went nowhere";
    // The typing stopped: a second later it fires.
    EXPECT_TRUE(wait_until([&] { return std::filesystem::exists(fired); }, 10));
}

TEST(SessionKeys, SuperFShowsTheFocusedBubbleAsItsWholeWindowAndAgainWarpsItBack) {
    Session s(shipped_config());
    ASSERT_TRUE(s.started()) << s.compositor().err();
    Process& app = s.spawn(tool("GTK_BUTTONS", "gtk-buttons"));
    const auto b = s.wait_bubble("gtk-buttons", 30);
    ASSERT_TRUE(b);
    ASSERT_TRUE(wait_until([&] { return app.out().find("ready") != std::string::npos; }, 15));
    const double w = (*b)["content"]["width"], h = (*b)["content"]["height"];
    const auto warped = s.settled_screenshot("plain-before");
    ASSERT_EQ(keys(s, {"logo"}, "f").status, 0);
    const auto plain =
        s.wait_list([](const json& l) { return l.size() == 1 && l[0]["plain"] == true; }, 10);
    ASSERT_TRUE(plain) << s.list().dump();
    // The whole window, unwarped: the content's corner shows where the table is, 1:1.
    const uint32_t id = (*b)["id"];
    const auto corner = s.map_surface(id, 3, 3), far = s.map_surface(id, w - 3, h - 3);
    ASSERT_TRUE(corner && far && corner->is_object() && far->is_object());
    EXPECT_NEAR((*far)["x"].get<double>() - (*corner)["x"].get<double>(), w - 6, 1);
    EXPECT_NEAR((*far)["y"].get<double>() - (*corner)["y"].get<double>(), h - 6, 1);
    const auto m = s.map(id, (*corner)["x"].get<double>(), (*corner)["y"].get<double>());
    ASSERT_TRUE(m && m->is_object());
    EXPECT_EQ((*m)["region"], "S");
    const auto shot = s.settled_screenshot("plain-on");
    ASSERT_TRUE(warped && shot);
    const int cx = int((*corner)["x"].get<double>()) + 2,
              cy = int((*corner)["y"].get<double>()) + 2;
    EXPECT_EQ(warped->at(cx, cy), 0x202830u) << "the warped bubble covered its corner already";
    EXPECT_NE(shot->at(cx, cy), 0x202830u) << "the window's corner does not show";
    // Again: warped as before, the corner the window reached shows the table again.
    ASSERT_EQ(keys(s, {"logo"}, "f").status, 0);
    const auto back = s.wait_list(
        [&](const json& l) {
            return l.size() == 1 && l[0]["plain"] == false && l[0]["shape"] == (*b)["shape"];
        },
        10);
    ASSERT_TRUE(back) << s.list().dump();
    const auto warped_again = s.settled_screenshot("plain-off");
    ASSERT_TRUE(warped_again);
    EXPECT_EQ(warped_again->at(cx, cy), 0x202830u) << "the window still shows unwarped";
}

// The pointer goes from `from` to `to` in 20 steps, the button held, and lets it go.
std::string drag_steps(Point from, Point to) {
    std::ostringstream steps;
    for (int k = 1; k <= 20; ++k)
        steps << " move " << std::lround(from.first + (to.first - from.first) * k / 20) << " "
              << std::lround(from.second + (to.second - from.second) * k / 20);
    steps << " release 272";
    return steps.str();
}

// The left button pressed at a table point where the window decorates itself: the client
// says it asked (its `times`-th "move asked" or "resize asked"), and the seat holds the
// bubble for that.
::testing::AssertionResult press_for(Session& s, Process& app, Point at_point,
                                     const std::string& kind, int times) {
    if (s.pointer("move " + at(at_point) + " press 272").status != 0)
        return ::testing::AssertionFailure() << "pointer-script failed";
    const std::string said = kind + " asked";
    const auto count = [&] {
        const std::string out = app.out();
        int n = 0;
        for (size_t p = out.find(said); p != std::string::npos; p = out.find(said, p + 1)) ++n;
        return n;
    };
    if (!wait_until([&] { return count() >= times; }, 10))
        return ::testing::AssertionFailure() << "the client did not ask: " << app.out();
    if (!s.wait_seat([&](const json& seat) { return seat["grab"] == kind; }))
        return ::testing::AssertionFailure() << "no " << kind << " grab: " << s.stats().dump();
    return ::testing::AssertionSuccess();
}

TEST(WindowStates, AClientsTitleBarMovesItsBubbleAndItsCornerResizesIt) {
    Session s("layout off\nedge-scroll off\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    // The window decorates itself: its top 40 rows are a title bar, its bottom-right 40 × 40
    // a resize handle. Shown plain, as a window of its own size.
    Process& app = s.spawn(coordinate_app("csd", "600x400") + " 40");
    const auto b = s.wait_bubble("csd");
    ASSERT_TRUE(b) << app.err();
    const uint32_t id = (*b)["id"];
    const std::string ctl_path = bubblectl();
    ASSERT_EQ(s.run(ctl_path + " plain " + std::to_string(id)).status, 0);
    ASSERT_TRUE(s.wait_list([](const json& l) { return l.size() == 1 && l[0]["plain"] == true; }));

    // A press on the title bar: the client asks to be moved, and the window follows the
    // pointer until the button is let go; meanwhile the client gets no motion.
    const Point grip = shown_at(s, id, 300, 20);
    const Point press{std::round(grip.first), std::round(grip.second)};
    ASSERT_TRUE(press_for(s, app, press, "move", 1));
    const Point moved_to{press.first + 200, press.second + 100};
    ASSERT_EQ(s.pointer(drag_steps(press, moved_to)).status, 0);
    ASSERT_TRUE(s.wait_seat([](const json& seat) { return seat["grab"].is_null(); }));
    const Point grip_after = shown_at(s, id, 300, 20);
    EXPECT_NEAR(grip_after.first, grip.first + 200, 1);
    EXPECT_NEAR(grip_after.second, grip.second + 100, 1);
    EXPECT_NE(app.out().find("leave"), std::string::npos) << app.out();
    // Given the pointer back, the client finds it where it pressed its title bar: the
    // window came along under it (one pixel on, so that a motion event tells).
    ASSERT_EQ(s.pointer("move " + at({moved_to.first + 1, moved_to.second})).status, 0);
    const auto back = eventdemo_motion(app, 301, 20, 1.5, 5);
    ASSERT_TRUE(back) << app.out();
    EXPECT_NEAR(back->first, 301, 1.5) << app.out();
    EXPECT_NEAR(back->second, 20, 1.5) << app.out();
    EXPECT_TRUE(shows_content_as_mapped(s, "csd-moved", id));

    // A press on the corner: the client asks to be resized from there; the window takes
    // the size the pointer makes, and its top-left corner stays where it is.
    const Point origin = shown_at(s, id, 0, 0);
    const Point corner = shown_at(s, id, 590, 390);
    const Point handle{std::round(corner.first), std::round(corner.second)};
    ASSERT_TRUE(press_for(s, app, handle, "resize", 1));
    ASSERT_EQ(s.pointer(drag_steps(handle, {handle.first + 100, handle.second + 60})).status, 0);
    ASSERT_TRUE(s.wait_seat([](const json& seat) { return seat["grab"].is_null(); }));
    const auto resized = s.wait_list([](const json& l) {
        return l.size() == 1 && l[0]["content"]["width"] == 700 && l[0]["content"]["height"] == 460;
    });
    ASSERT_TRUE(resized) << s.list().dump() << app.out();
    EXPECT_NE(app.out().find("drawn 700x460"), std::string::npos) << app.out();
    EXPECT_TRUE((*resized)[0]["plain"]);
    const Point origin_after = shown_at(s, id, 0, 0);
    EXPECT_NEAR(origin_after.first, origin.first, 1);
    EXPECT_NEAR(origin_after.second, origin.second, 1);
    const Point far = shown_at(s, id, 699, 459);
    EXPECT_NEAR(far.first, origin.first + 699, 1);
    EXPECT_NEAR(far.second, origin.second + 459, 1);
    EXPECT_TRUE(shows_content_as_mapped(s, "csd-resized", id));

    // From the other corner, the bottom-right one stays.
    const Point top_left = shown_at(s, id, 10, 10);
    const Point grip_tl{std::round(top_left.first), std::round(top_left.second)};
    ASSERT_TRUE(press_for(s, app, grip_tl, "resize", 2));
    ASSERT_EQ(s.pointer(drag_steps(grip_tl, {grip_tl.first - 50, grip_tl.second - 40})).status, 0);
    ASSERT_TRUE(s.wait_seat([](const json& seat) { return seat["grab"].is_null(); }));
    ASSERT_TRUE(s.wait_list([](const json& l) {
        return l.size() == 1 && l[0]["content"]["width"] == 750 && l[0]["content"]["height"] == 500;
    })) << s.list().dump();
    const Point far_after = shown_at(s, id, 749, 499);
    EXPECT_NEAR(far_after.first, far.first, 1);
    EXPECT_NEAR(far_after.second, far.second, 1);
    const Point origin_moved = shown_at(s, id, 0, 0);
    EXPECT_NEAR(origin_moved.first, origin.first - 50, 1);
    EXPECT_NEAR(origin_moved.second, origin.second - 40, 1);
    EXPECT_TRUE(shows_content_as_mapped(s, "csd-resized-top-left", id));

    // Super and the right button resize any bubble by its nearest corner, as in sway.
    HeldModifier super(s, "logo");
    ASSERT_TRUE(super.held()) << s.stats().dump();
    const Point inner = shown_at(s, id, 600, 400);
    const Point grip_br{std::round(inner.first), std::round(inner.second)};
    ASSERT_EQ(s.pointer("move " + at(grip_br) + " press 273").status, 0);
    ASSERT_TRUE(s.wait_seat([](const json& seat) { return seat["grab"] == "resize"; }));
    std::string steps = drag_steps(grip_br, {grip_br.first + 40, grip_br.second + 30});
    steps.replace(steps.rfind("272"), 3, "273");
    ASSERT_EQ(s.pointer(steps).status, 0);
    ASSERT_TRUE(s.wait_list([](const json& l) {
        return l.size() == 1 && l[0]["content"]["width"] == 790 && l[0]["content"]["height"] == 530;
    })) << s.list().dump();
    const Point origin_kept = shown_at(s, id, 0, 0);
    EXPECT_NEAR(origin_kept.first, origin_moved.first, 1);
    EXPECT_NEAR(origin_kept.second, origin_moved.second, 1);
    EXPECT_TRUE(super.let_go());
}

TEST(Outputs, AnAppRendersAtTheScaleOfTheOutputItsBubbleIsOn) {
    Session s("edge-scroll off\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    s.spawn("foot");
    const auto scale_is = [&](int scale) {
        return s.wait_list(
            [scale](const json& l) {
                return l.size() == 1 && !l[0]["surfaces"].empty() &&
                       l[0]["surfaces"][0]["scale"] == scale;
            },
            20);
    };
    ASSERT_TRUE(scale_is(1)) << s.list().dump();
    const CommandResult randr = s.run("wlr-randr --output HEADLESS-1 --scale 2");
    ASSERT_EQ(randr.status, 0) << randr.err;
    // foot learns it is on an output of scale 2 (wl_surface.enter) and draws at scale 2.
    EXPECT_TRUE(scale_is(2)) << s.list().dump();
}

// The height in pixels of what the pointer draws over the empty table below and right of
// its hot spot at (x, y).
int pointer_height(const Image& img, int x, int y) {
    int top = -1, bottom = -1;
    for (int py = y - 4; py < y + 120 && py < img.height; ++py)
        for (int px = x - 4; px < x + 120 && px < img.width; ++px)
            if (img.at(px, py) != 0x202830u) {
                if (top < 0) top = py;
                bottom = py;
            }
    return top < 0 ? 0 : bottom - top + 1;
}

TEST(Outputs, ThePointerShowsAtEveryScaleAndIsDrawnForIt) {
    Session s("edge-scroll off\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    ASSERT_EQ(s.pointer("move 961 540 move 960 540").status, 0);
    const auto at_one = s.settled_screenshot("pointer-scale-1");
    ASSERT_TRUE(at_one);
    const int one = pointer_height(*at_one, 960, 540);
    EXPECT_GE(one, 12) << "no pointer at scale 1";
    const CommandResult randr = s.run("wlr-randr --output HEADLESS-1 --scale 2");
    ASSERT_EQ(randr.status, 0) << randr.err;
    // The same place of the output (the virtual pointer's coordinates are the layout's
    // share), now half as many table pixels across: the image is the theme's at scale 2.
    ASSERT_EQ(s.pointer("move 961 540 move 960 540").status, 0);
    const auto at_two = s.settled_screenshot("pointer-scale-2");
    ASSERT_TRUE(at_two);
    const int two = pointer_height(*at_two, 960, 540);
    EXPECT_GE(two, one * 3 / 2) << "the pointer at scale 2 is " << two << " px, at 1 " << one;
    EXPECT_LE(two, one * 5 / 2) << "the pointer at scale 2 is " << two << " px, at 1 " << one;
}

// A projector hung upside down, on its side, or behind the screen (a rear projector mirrors):
// the output's buffer is turned or mirrored, and what it shows, read back upright (grim undoes
// the transform), is the table as on a normal output.
TEST(Outputs, ARotatedOutputShowsTheTableAsANormalOneDoes) {
    Session s("edge-scroll off\nlayout off\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    // A panel along the top edge (a layer surface, drawn by another path than bubbles).
    Process& panel = s.spawn(tool("LAYER_PANEL", "layer-panel") + " cc6633");
    ASSERT_TRUE(
        wait_until([&] { return panel.out().find("configured") != std::string::npos; }, 20));
    s.spawn(coordinate_app("turned-output", "500x300"));
    const auto b = s.wait_bubble("turned-output", 30);
    ASSERT_TRUE(b);
    const uint32_t id = (*b)["id"].get<uint32_t>();
    // Near the table's corner, where any turn or mirror of the picture would move it.
    ASSERT_EQ(s.run(bubblectl() + " move " + std::to_string(id) + " 400 300").status, 0);
    const auto normal = s.settled_screenshot("output-normal");
    ASSERT_TRUE(normal);
    ASSERT_EQ(normal->at(540, 24), 0xcc6633u) << "the panel is along the top edge";
    ASSERT_TRUE(shows_content_as_mapped(s, *normal, id));
    for (const std::string turn :
         {"90", "180", "270", "flipped", "flipped-90", "flipped-180", "flipped-270"}) {
        SCOPED_TRACE("transform " + turn);
        const CommandResult randr = s.run("wlr-randr --output HEADLESS-1 --transform " + turn);
        ASSERT_EQ(randr.status, 0) << randr.err;
        const bool sideways = turn.ends_with("90") || turn.ends_with("270");
        std::optional<Image> shot;
        ASSERT_TRUE(wait_until(
            [&] {
                shot = s.settled_screenshot(std::string("output-") + turn);
                return shot && shot->width == (sideways ? 1080 : 1920);
            },
            10))
            << "the output never took the transform";
        EXPECT_EQ(shot->height, sideways ? 1920 : 1080);
        EXPECT_EQ(shot->at(540, 24), 0xcc6633u) << "the panel is along the top edge";
        EXPECT_TRUE(shows_content_as_mapped(s, *shot, id));
        // The same table, pixel for pixel, where both outputs show it.
        int same = 0, total = 0;
        for (int y = 0; y < 1080; y += 5)
            for (int x = 0; x < 1080; x += 5, ++total) same += shot->at(x, y) == normal->at(x, y);
        EXPECT_GE(same, total * 99 / 100) << same << " of " << total << " alike";
    }
}

TEST(Outputs, TheOutputDirectiveSetsTheScaleAndABadLineIsReportedWithTheRestApplied) {
    Session s("edge-scroll off\noutput HEADLESS-1 scale two\noutput HEADLESS-1 scale 2\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    ASSERT_TRUE(wait_until(
        [&] {
            return s.compositor().err().find(s.config_path + ":2: 'output' scale wants a number") !=
                   std::string::npos;
        },
        10))
        << s.compositor().err();
    s.spawn("foot");
    EXPECT_TRUE(s.wait_list(
        [](const json& l) {
            return l.size() == 1 && !l[0]["surfaces"].empty() && l[0]["surfaces"][0]["scale"] == 2;
        },
        20))
        << s.list().dump();
}

TEST(SessionKeys, BubblectlStartsFocusesClosesReloadsAndEndsTheSession) {
    Session s(shipped_config());
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const std::string ctl = bubblectl();
    ASSERT_EQ(s.run(ctl + " exec foot").status, 0);
    ASSERT_TRUE(s.wait_bubble("foot", 30));
    ASSERT_EQ(s.run(ctl + " exec " + tool("GTK_BUTTONS", "gtk-buttons")).status, 0);
    ASSERT_TRUE(s.wait_bubble("gtk-buttons", 30));
    json l;
    ASSERT_TRUE(wait_until(
        [&] {
            l = s.list();
            return l.size() == 2 && l[0]["outline"].is_array() && l[1]["outline"].is_array();
        },
        10));
    const uint32_t foot = l[0]["app_id"] == "foot" ? l[0]["id"] : l[1]["id"];
    ASSERT_EQ(s.run(ctl + " focus " + std::to_string(foot)).status, 0);
    ASSERT_TRUE(wait_until([&] { return focused(s) && (*focused(s))["id"] == foot; }, 10));
    EXPECT_EQ(s.run(ctl + " focus sideways").status, 1);
    const CommandResult closed = s.run(ctl + " close");
    ASSERT_EQ(closed.status, 0) << closed.err;
    ASSERT_TRUE(s.wait_list([](const json& x) { return x.size() == 1; }, 15)) << s.list().dump();
    EXPECT_EQ(s.list()[0]["app_id"], "gtk-buttons");
    // A reload reads the file again and says what it skipped.
    std::ofstream(s.config_path, std::ios::app) << "bind Super+nonsense close\n";
    const CommandResult reloaded = s.run(ctl + " reload");
    ASSERT_EQ(reloaded.status, 0) << reloaded.err;
    EXPECT_NE(reloaded.out.find("'nonsense' is no key name"), std::string::npos) << reloaded.out;
    EXPECT_EQ(s.list().size(), 1u);
    // exit ends the compositor, cleanly.
    s.compositor_may_end();
    ASSERT_EQ(s.run(ctl + " exit").status, 0);
    EXPECT_TRUE(wait_until([&] { return !s.compositor().alive(); }, 10));
    EXPECT_EQ(s.compositor().wait(5), 0);
}

TEST(SessionKeys, ABadBindLineIsReportedWithFileAndLineAndTheOtherBindingsWork) {
    Session s("bind Super+Return exec foot\nbind Super+q explode\nbind Super+Hyper close\n"
              "bind Super+w close\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    ASSERT_TRUE(wait_until(
        [&] {
            const std::string err = s.compositor().err();
            return err.find(s.config_path + ":2: unknown action 'explode'") != std::string::npos &&
                   err.find(s.config_path + ":3: 'Hyper' is no key name") != std::string::npos;
        },
        10))
        << s.compositor().err();
    ASSERT_EQ(keys(s, {"logo"}, "Return").status, 0);
    ASSERT_TRUE(s.wait_bubble("foot", 30));
    ASSERT_EQ(keys(s, {"logo"}, "w").status, 0);
    EXPECT_TRUE(s.wait_list([](const json& l) { return l.empty(); }, 15));
}

} // namespace
} // namespace bubbles::test
