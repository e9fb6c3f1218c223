// Input methods: the input-method client (input-method-v2, as fcitx5 speaks it) composes
// text for foot (text-input-v3) through the compositor's relay. Keys go to the input method
// while it grabs the keyboard; what it commits reaches the terminal, and from there the file
// that cat in it writes. Its candidate window shows below the terminal's text cursor.
#include "harness.hpp"
#include "picture_checks.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace bubbles::test {
namespace {

// A terminal whose typed text cat writes to `typed`, with the keyboard: the first keyboard
// (wtype's) brings it there, with a line of its own. Its bubble, or null.
std::optional<json> start_terminal(Session& s, const std::string& app_id,
                                   const std::string& typed) {
    s.spawn("foot --app-id=" + app_id + " sh -c 'cat > " + typed + "'");
    const auto terminal = s.wait_bubble(app_id, 30);
    if (!terminal || s.run("wtype -k Return").status != 0 ||
        !wait_until([&] { return read_text(typed) == "\n"; }, 10)) {
        ADD_FAILURE() << "the terminal did not take the keyboard: '" << read_text(typed) << "'";
        return std::nullopt;
    }
    return terminal;
}

TEST(InputMethod, AnInputMethodTypesJapaneseIntoTheTerminalWithTheKeyboard) {
    Session s("edge-scroll off\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const std::string typed = s.runtime_dir + "/typed";
    const auto terminal = start_terminal(s, "ime-target", typed);
    ASSERT_TRUE(terminal);

    Process& im = s.spawn(tool("INPUT_METHOD", "input-method") + " 日本語");
    // The terminal enables its text input as it has the keyboard: the method is active.
    ASSERT_TRUE(wait_until([&] { return im.out().find("activate") != std::string::npos; }, 10))
        << im.out() << im.err();
    ASSERT_EQ(s.run("wtype -k a").status, 0);
    ASSERT_TRUE(wait_until([&] { return im.out().find("committed") != std::string::npos; }, 10))
        << im.out();
    EXPECT_NE(im.out().find("key a"), std::string::npos) << im.out();
    ASSERT_EQ(s.run("wtype -k Return").status, 0);
    // The key went to the method, not the terminal: the line holds what it composed alone.
    EXPECT_TRUE(wait_until([&] { return read_text(typed) == "\n日本語\n"; }, 10))
        << "typed: '" << read_text(typed) << "'";

    // Another window takes the keyboard: the method is told; back, it is active again.
    Process& other = s.spawn(coordinate_app("no-text-input"));
    const auto b = s.wait_bubble("no-text-input");
    ASSERT_TRUE(b) << other.err();
    ASSERT_TRUE(s.wait_list(
        [](const json& l) {
            for (const auto& e : l)
                if (e["app_id"] == "no-text-input") return e["focused"].get<bool>();
            return false;
        },
        10));
    EXPECT_TRUE(wait_until([&] { return im.out().find("deactivate") != std::string::npos; }, 10))
        << im.out();
    const std::string id = std::to_string((*terminal)["id"].get<uint32_t>());
    ASSERT_EQ(s.run(bubblectl() + " focus " + id).status, 0);
    // Each wtype's keyboard goes with it: a key brings one, and with it the keyboard's focus.
    ASSERT_EQ(s.run("wtype -k Shift_L").status, 0);
    EXPECT_TRUE(wait_until(
        [&] {
            const std::string out = im.out();
            return out.rfind("activate") > out.rfind("deactivate") + 2;
        },
        10))
        << im.out();

    // A second input method on the seat is told it is unavailable.
    const CommandResult second = s.run(tool("INPUT_METHOD", "input-method") + " x", 10);
    EXPECT_EQ(second.status, 1);
    EXPECT_NE(second.out.find("unavailable"), std::string::npos) << second.out;
}

// The real thing: fcitx5 with Anthy, active from the start, turns what is typed into kana and
// converts it; what it commits reaches the terminal, and the keys of the romaji never do.
TEST(InputMethod, Fcitx5WithAnthyConvertsWhatIsTypedIntoJapaneseForTheTerminal) {
    Session s("edge-scroll off\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const std::string typed = s.runtime_dir + "/typed";
    ASSERT_TRUE(start_terminal(s, "fcitx5-target", typed));
    const std::string config = s.runtime_dir + "/config-home/fcitx5";
    ASSERT_TRUE(write_text(config + "/profile",
                           "[Groups/0]\nName=Default\nDefault Layout=us\n"
                           "DefaultIM=anthy\n\n[Groups/0/Items/0]\nName=keyboard-us\n\n"
                           "[Groups/0/Items/1]\nName=anthy\n\n[GroupOrder]\n0=Default\n"));
    ASSERT_TRUE(write_text(config + "/config", "[Behavior]\nActiveByDefault=True\n"));
    // Its dictionaries and history stay in the session's directory.
    Process& fcitx5 = s.spawn("HOME=" + s.runtime_dir + " XDG_DATA_HOME=" + s.runtime_dir +
                              "/data fcitx5 --disable=dbus,notificationitem");
    ASSERT_TRUE(s.wait_seat(
        [](const json& seat) {
            return seat["input_method"].is_object() && seat["input_method"]["grabs_keyboard"];
        },
        20))
        << fcitx5.err();
    // Romaji, Space to convert, Return to take the conversion, Return for the line.
    ASSERT_EQ(s.run("wtype nihongo && wtype -k space && wtype -k Return && wtype -k Return").status,
              0);
    EXPECT_TRUE(wait_until([&] { return read_text(typed) == "\n日本語\n"; }, 10))
        << "typed: '" << read_text(typed) << "'";
    EXPECT_TRUE(fcitx5.alive()) << fcitx5.err();
}

TEST(InputMethod, ItsCandidateWindowShowsUnwarpedBelowTheTextCursor) {
    Session s("edge-scroll off\nlayout off\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const auto terminal = start_terminal(s, "ime-popup", s.runtime_dir + "/typed");
    ASSERT_TRUE(terminal);
    Process& im = s.spawn(tool("INPUT_METHOD", "input-method") + " 日本語 --popup");
    ASSERT_TRUE(wait_until([&] { return im.out().find("rectangle") != std::string::npos; }, 10))
        << im.out() << im.err();
    // Where the compositor puts it: at the bottom-left of the terminal's text cursor, as the
    // bubble's warp shows that point.
    json composing;
    ASSERT_TRUE(s.wait_seat(
        [&](const json& seat) {
            composing = seat["input_method"];
            return composing.is_object() && composing["popup_at"].is_array();
        },
        10))
        << s.stats().dump();
    const auto& cursor = composing["cursor"];
    const uint32_t id = (*terminal)["id"];
    const Point below =
        shown_at(s, id, cursor[0].get<double>(), cursor[1].get<double>() + cursor[3].get<double>());
    const double px = composing["popup_at"][0], py = composing["popup_at"][1];
    EXPECT_NEAR(px, below.first, 0.01);
    EXPECT_NEAR(py, below.second, 0.01);
    // The input method is told the cursor is just above its window's corner.
    EXPECT_NE(im.out().find("rectangle 0 -" + std::to_string(cursor[3].get<int>())),
              std::string::npos)
        << im.out() << composing.dump();
    // Drawn there whole, 120×40, upright and unwarped, over the terminal.
    const auto shot = s.settled_screenshot("ime-popup", 4);
    ASSERT_TRUE(shot);
    int wrong = 0, read = 0;
    for (int y = 3; y < 38; y += 4)
        for (int x = 3; x < 118; x += 4) {
            const int tx = int(std::lround(px)) + x, ty = int(std::lround(py)) + y;
            if (!shot->contains(tx, ty)) continue;
            ++read;
            if (shot->at(tx, ty) != 0xc040c0u) ++wrong;
        }
    EXPECT_GE(read, 200);
    EXPECT_EQ(wrong, 0) << "the candidate window is not where the compositor says";
}

} // namespace
} // namespace bubbles::test
