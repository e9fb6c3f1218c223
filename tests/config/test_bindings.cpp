// Key bindings in the configuration: what `bind` accepts, what it refuses (with its file and
// line, the other lines applying), and the bindings of the configuration that is installed.
#include "compositor/config/config.hpp"

#include <xkbcommon/xkbcommon.h>

#include <gtest/gtest.h>

namespace bubbles {
namespace {

using Kind = BindingAction::Kind;
constexpr uint32_t shift = 1, ctrl = 4, alt = 8, logo = 64; // wlroots' modifier bits

// The binding of those keys; a failure and an empty binding when there is none.
const Binding* find(const Config& c, uint32_t mods, xkb_keysym_t sym) {
    static const Binding none;
    for (const auto& b : c.bindings)
        if (b.modifiers == mods && b.keysym == sym) return &b;
    ADD_FAILURE() << "no binding for " << mods << "+" << sym;
    return &none;
}

bool bound(const Config& c, uint32_t mods, xkb_keysym_t sym) {
    for (const auto& b : c.bindings)
        if (b.modifiers == mods && b.keysym == sym) return true;
    return false;
}

TEST(Bindings, ModifiersKeysAndEveryKindOfAction) {
    const Config c = Config::parse("bind Super+Return exec foot -e sh -c 'echo hi'\n"
                                   "bind super+SHIFT+e exit\n"
                                   "bind Ctrl+Alt+q close\n"
                                   "bind Alt+Tab focus next\n"
                                   "bind Alt+Shift+Tab focus prev\n"
                                   "bind Mod4+f plain\n"
                                   "bind Logo+m menu\n"
                                   "bind Super+r reload\n"
                                   "bind Super+bracketright rotate 15\n"
                                   "bind Super+Left focus -40 0\n"
                                   "bind Super+p pin on\n"
                                   "bind F1 delete\n",
                                   "bindings");
    ASSERT_TRUE(c.problems.empty()) << c.problems[0].text();
    ASSERT_EQ(c.bindings.size(), 12u);
    const Binding* term = find(c, logo, XKB_KEY_Return);
    EXPECT_EQ(term->action.kind, Kind::exec);
    EXPECT_EQ(term->action.command, "foot -e sh -c 'echo hi'");
    // Key names are case-insensitive and kept in lower case: Shift+E is the key e.
    EXPECT_EQ(find(c, logo | shift, XKB_KEY_e)->action.kind, Kind::exit);
    EXPECT_EQ(find(c, ctrl | alt, XKB_KEY_q)->action.kind, Kind::close);
    EXPECT_EQ(find(c, alt, XKB_KEY_Tab)->action.kind, Kind::focus_next);
    EXPECT_EQ(find(c, alt | shift, XKB_KEY_Tab)->action.kind, Kind::focus_prev);
    EXPECT_EQ(find(c, logo, XKB_KEY_f)->action.kind, Kind::plain);
    EXPECT_EQ(find(c, logo, XKB_KEY_m)->action.kind, Kind::menu);
    EXPECT_EQ(find(c, logo, XKB_KEY_r)->action.kind, Kind::reload);
    const Binding* turn = find(c, logo, XKB_KEY_bracketright);
    EXPECT_EQ(turn->action.kind, Kind::operation);
    EXPECT_EQ(turn->action.operation, "rotate");
    EXPECT_EQ(turn->action.args, std::vector<std::string>{"15"});
    // focus with two numbers is the focus change, an operation.
    EXPECT_EQ(find(c, logo, XKB_KEY_Left)->action.operation, "focus");
    EXPECT_EQ(find(c, logo, XKB_KEY_p)->action.args, std::vector<std::string>{"on"});
    EXPECT_EQ(find(c, 0, XKB_KEY_F1)->action.operation, "delete");
}

TEST(Bindings, ABadLineIsReportedWithItsLineAndTheOthersApply) {
    const Config c = Config::parse("bind Super+Return exec foot\n"
                                   "bind Super+NoSuchKey close\n"
                                   "bind Hyper+q close\n"
                                   "bind Super+x dance\n"
                                   "bind Super+r rotate\n"
                                   "bind Super+s scale big\n"
                                   "bind Super+e exec\n"
                                   "bind Super+t\n"
                                   "bind Super+f focus sideways\n"
                                   "bind Super+q close\n",
                                   "my.conf");
    ASSERT_EQ(c.problems.size(), 8u);
    const char* expected[] = {"my.conf:2: 'NoSuchKey' is no key name",
                              "my.conf:3: 'Hyper' is no modifier",
                              "my.conf:4: unknown action 'dance'",
                              "my.conf:5: 'rotate' takes 1 argument after the bubble, not 0",
                              "my.conf:6: 'scale' wants numbers, not 'big'",
                              "my.conf:7: 'exec' wants a command",
                              "my.conf:8: 'bind' wants MODS+KEY ACTION",
                              "my.conf:9: 'focus' wants next or prev"};
    for (size_t i = 0; i < 8; ++i)
        EXPECT_EQ(c.problems[i].text().rfind(expected[i], 0), 0u) << c.problems[i].text();
    ASSERT_EQ(c.bindings.size(), 2u);
    EXPECT_TRUE(bound(c, logo, XKB_KEY_Return));
    EXPECT_TRUE(bound(c, logo, XKB_KEY_q));
}

TEST(Bindings, ALaterBindOfTheSameKeysReplacesTheEarlierOne) {
    const Config c = Config::parse("bind Super+Return exec foot\n"
                                   "bind Super+Return exec weston-terminal\n",
                                   "twice");
    ASSERT_EQ(c.bindings.size(), 1u);
    EXPECT_EQ(c.bindings[0].action.command, "weston-terminal");
}

TEST(Bindings, TheInstalledConfigurationParsesCleanlyAndBindsTheSessionKeys) {
    const Config c = Config::defaults();
    for (const auto& p : c.problems) ADD_FAILURE() << p.text();
    EXPECT_EQ(find(c, logo, XKB_KEY_Return)->action.command, "foot");
    EXPECT_EQ(find(c, logo, XKB_KEY_d)->action.command, "fuzzel");
    EXPECT_EQ(find(c, logo, XKB_KEY_q)->action.kind, Kind::close);
    EXPECT_EQ(find(c, alt, XKB_KEY_Tab)->action.kind, Kind::focus_next);
    EXPECT_EQ(find(c, alt | shift, XKB_KEY_Tab)->action.kind, Kind::focus_prev);
    EXPECT_EQ(find(c, logo, XKB_KEY_f)->action.kind, Kind::plain);
    EXPECT_EQ(find(c, logo, XKB_KEY_m)->action.kind, Kind::menu);
    EXPECT_EQ(find(c, logo, XKB_KEY_l)->action.command.rfind("swaylock", 0), 0u);
    EXPECT_EQ(find(c, logo | shift, XKB_KEY_e)->action.kind, Kind::exit);
    // Its settings are the defaults: everything else in it is a comment.
    const Config plain = Config::parse("", "empty");
    EXPECT_EQ(c.background, plain.background);
    EXPECT_EQ(c.focus_shape, plain.focus_shape);
    EXPECT_TRUE(c.autostart.empty());
}

} // namespace
} // namespace bubbles
