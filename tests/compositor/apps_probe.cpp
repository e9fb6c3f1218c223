// The apps probe: ordinary apps of Debian 12, as a new user starts them from bubbles. Each
// is started by the compositor (bubblectl exec, its environment), must become a bubble of the
// kind it should be, show a picture that is not blank, do what it is asked by a key or a
// click, and close with its bubble. Slow (each app starts for real): `make test-apps`, which
// installs the apps first (scripts/install-deps apps). docs/apps.md lists what it runs.
#include "harness.hpp"
#include "picture_checks.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>

namespace bubbles::test {
namespace {

namespace fs = std::filesystem;

// Started by the compositor; its bubble once it shows, of the kind it must be.
std::optional<json> start(Session& s, const std::string& command, const std::string& app_id,
                          const std::string& kind) {
    const CommandResult r = s.run(bubblectl() + " exec '" + command + "'");
    if (r.status != 0) {
        ADD_FAILURE() << "bubblectl exec failed: " << r.err;
        return std::nullopt;
    }
    const auto b = s.wait_bubble(app_id, 60);
    if (!b) {
        ADD_FAILURE() << app_id << " never became a bubble: " << s.list().dump() << "\n"
                      << s.compositor().err();
        return std::nullopt;
    }
    EXPECT_EQ((*b)["kind"], kind) << b->dump();
    return b;
}

// The bubble's picture is not blank: of the points sampled inside its outline, a share
// differ from their commonest colour (text, a toolbar, a video).
void expect_a_picture(Session& s, uint32_t id, const std::string& name, double min_share) {
    double share = 0;
    EXPECT_TRUE(wait_until(
        [&] {
            const auto shot = s.screenshot(name);
            if (!shot) return false;
            const json b = list_entry(s.list(), id);
            if (!b.contains("outline")) return false;
            const std::vector<Point> outline = polygon_of(b["outline"]);
            std::map<uint32_t, int> colours;
            int samples = 0;
            const auto& box = b["bounds"];
            for (double y = box["y"].get<double>();
                 y < box["y"].get<double>() + box["height"].get<double>(); y += 2)
                for (double x = box["x"].get<double>();
                     x < box["x"].get<double>() + box["width"].get<double>(); x += 2) {
                    if (!polygon_contains(outline, x, y) ||
                        distance_to_polygon(outline, x, y) < 3 ||
                        !shot->contains(static_cast<int>(x), static_cast<int>(y)))
                        continue;
                    ++colours[shot->at(static_cast<int>(x), static_cast<int>(y))];
                    ++samples;
                }
            int commonest = 0;
            for (const auto& [colour, n] : colours) commonest = std::max(commonest, n);
            share = samples > 1000 ? 1.0 - static_cast<double>(commonest) / samples : 0;
            return share >= min_share;
        },
        20))
        << name << ": " << share * 100 << " % of the bubble differs from its commonest colour";
}

void type(Session& s, uint32_t id, const std::string& wtype_args) {
    ASSERT_EQ(s.run(bubblectl() + " focus " + std::to_string(id)).status, 0);
    ASSERT_TRUE(wait_until(
        [&] {
            const json e = list_entry(s.list(), id);
            return e["focused"] == true;
        },
        5));
    const CommandResult r = s.run("wtype " + wtype_args);
    ASSERT_EQ(r.status, 0) << r.err;
}

void close_and_wait(Session& s, uint32_t id) {
    ASSERT_EQ(s.run(bubblectl() + " close " + std::to_string(id)).status, 0);
    EXPECT_TRUE(s.wait_list(
        [&](const json& l) {
            for (const auto& b : l)
                if (b["id"] == id) return false;
            return true;
        },
        20))
        << "its bubble stays: " << s.list().dump();
}

std::string paste(Session& s) {
    return s.run("wl-paste --no-newline", 5).out;
}

TEST(AppsProbe, Gtk4AndLibadwaitaGnomeCalculatorComputesWhatIsTyped) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const auto b = start(s, "gnome-calculator", "calculator", "xdg");
    ASSERT_TRUE(b);
    const uint32_t id = (*b)["id"].get<uint32_t>();
    expect_a_picture(s, id, "probe-gnome-calculator", 0.05);
    // 6 × 7, then the result copied (Ctrl+C copies what the display shows).
    type(s, id, "'6*7' -k Return");
    EXPECT_TRUE(wait_until(
        [&] {
            s.run("wtype -M ctrl c -m ctrl");
            return paste(s) == "42";
        },
        10))
        << "the clipboard holds '" << paste(s) << "'";
    close_and_wait(s, id);
}

TEST(AppsProbe, Qt5FeatherPadRunsOnWaylandAndSavesWhatIsTyped) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const std::string file = s.runtime_dir + "/typed-into-qt.txt";
    ASSERT_TRUE(write_text(file, ""));
    const auto b = start(s, "featherpad " + file, "featherpad", "xdg");
    ASSERT_TRUE(b);
    const uint32_t id = (*b)["id"].get<uint32_t>();
    expect_a_picture(s, id, "probe-featherpad", 0.005);
    // Typed, then saved with its own key.
    type(s, id, "'typed into Qt' -M ctrl s -m ctrl");
    EXPECT_TRUE(wait_until([&] { return read_text(file).rfind("typed into Qt", 0) == 0; }, 10))
        << "the file holds '" << read_text(file) << "'";
    close_and_wait(s, id);
}

TEST(AppsProbe, ChromiumOnWaylandRunsAPageThatTakesTyping) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const std::string profile = s.runtime_dir + "/chromium";
    fs::create_directories(profile);
    // The page names itself after what is typed into its field.
    const std::string command =
        "chromium --ozone-platform=wayland --no-sandbox --disable-gpu --no-first-run "
        "--disable-background-networking --disable-component-update --disable-sync "
        "--disable-quic --user-data-dir=" +
        profile +
        " \"data:text/html,<title>ready</title><input autofocus "
        "oninput=document.title=this.value>\"";
    const auto b = start(s, command, "chromium", "xdg");
    ASSERT_TRUE(b);
    const uint32_t id = (*b)["id"].get<uint32_t>();
    ASSERT_TRUE(s.wait_list(
        [&](const json& l) {
            return list_entry(l, id)["title"].get<std::string>().find("ready") == 0;
        },
        30))
        << s.list().dump();
    expect_a_picture(s, id, "probe-chromium", 0.01);
    type(s, id, "typedinchromium");
    EXPECT_TRUE(s.wait_list(
        [&](const json& l) {
            return list_entry(l, id)["title"].get<std::string>().find("typedinchromium") == 0;
        },
        10))
        << s.list().dump();
    close_and_wait(s, id);
}

TEST(AppsProbe, XtermOverXwaylandRunsWhatIsTyped) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    ASSERT_FALSE(s.x_display.empty()) << "Xwayland did not start";
    // A plain shell: a login shell's startup files are the user's, and may take their time.
    const auto b = start(s,
                         "xterm -fa Monospace -fs 12 -e sh -c \"echo an xterm over Xwayland, "
                         "ready for a command; exec sh\"",
                         "XTerm", "xwayland");
    ASSERT_TRUE(b);
    const uint32_t id = (*b)["id"].get<uint32_t>();
    expect_a_picture(s, id, "probe-xterm", 0.001);
    const std::string file = s.runtime_dir + "/typed-into-xterm";
    // The first key too (it once came with the virtual keyboard's keymap, and Xwayland
    // dropped it).
    type(s, id, "'echo probe > " + file + "' -k Return");
    EXPECT_TRUE(wait_until([&] { return read_text(file) == "probe\n"; }, 10))
        << "xterm did not run what was typed";
    close_and_wait(s, id);
}

TEST(AppsProbe, MpvPlaysAVideoAndQuitsOnItsKey) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const auto b = start(s,
                         "mpv --vo=wlshm --ao=null --no-config --loop "
                         "av://lavfi:testsrc=size=320x240:rate=25",
                         "mpv", "xdg");
    ASSERT_TRUE(b);
    const uint32_t id = (*b)["id"].get<uint32_t>();
    expect_a_picture(s, id, "probe-mpv", 0.3);
    // Its own key to quit: the window goes with it.
    type(s, id, "q");
    EXPECT_TRUE(s.wait_list([&](const json& l) { return l.empty(); }, 20)) << s.list().dump();
}

} // namespace
} // namespace bubbles::test
