// Bad input loses nothing: a killed client takes only its own bubble, many clients come and
// go without leftovers, a bad config line is reported with file and line and skipped, and a
// failed control request is an answer, not a disconnect.
#include "harness.hpp"
#include "picture_checks.hpp"

#include <gtest/gtest.h>

#include <cerrno>
#include <csignal>
#include <fstream>
#include <set>

namespace bubbles::test {
namespace {

size_t count_app(const json& list, const std::string& app_id) {
    size_t n = 0;
    for (const auto& b : list)
        if (b["app_id"] == app_id) ++n;
    return n;
}

constexpr uint32_t background = 0x202830; // the compositor's default

// The survivor shows its window; where the gone bubble was (off the survivor) is table again.
void expect_drawn_and_gone(const Image& shot, const json& survivor, const json& gone,
                           const json& now) {
    const BubblePicture kept = check_bubble_picture(shot, survivor, now, background);
    ASSERT_GT(kept.inside_samples, 200);
    EXPECT_GE(kept.inside_content, kept.inside_samples * 95 / 100) << "the survivor is not drawn";
    const BubblePicture left = check_bubble_picture(shot, gone, now, background);
    ASSERT_GT(left.inside_samples, 200) << "the two bubbles overlap too much to tell";
    EXPECT_LE(left.inside_content, left.inside_samples * 5 / 100)
        << "the killed client's window is still drawn: " << left.inside_content << " of "
        << left.inside_samples;
}

TEST(Robustness, AKilledClientTakesOnlyItsOwnBubble) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    Process& victim = s.spawn("foot --app-id=victim sh -c 'exec sleep 600'");
    s.spawn("foot --app-id=survivor sh -c 'exec sleep 600'");
    const auto both = s.wait_list(
        [](const json& l) { return count_app(l, "victim") == 1 && count_app(l, "survivor") == 1; });
    ASSERT_TRUE(both) << s.compositor().err();
    json survivor_before;
    for (const auto& b : *both)
        if (b["app_id"] == "survivor") survivor_before = b;

    victim.signal(SIGKILL);
    const auto after = s.wait_list([](const json& l) { return count_app(l, "victim") == 0; });
    ASSERT_TRUE(after) << "the killed client's bubble stayed";
    ASSERT_EQ(after->size(), 1u);
    const json& survivor = (*after)[0];
    EXPECT_EQ(survivor["id"], survivor_before["id"]);
    EXPECT_EQ(survivor["pose"], survivor_before["pose"]);
    EXPECT_EQ(survivor["outline"], survivor_before["outline"]);
    EXPECT_TRUE(s.compositor().alive());
    // The picture says the same: the survivor still shows its window, and where the victim
    // was is table again.
    const auto shot = s.settled_screenshot("after-sigkill");
    ASSERT_TRUE(shot) << "the compositor no longer draws";
    json victim_before;
    for (const auto& b : *both)
        if (b["app_id"] == "victim") victim_before = b;
    expect_drawn_and_gone(*shot, survivor, victim_before, *after);
}

TEST(Robustness, AClientThatBreaksTheProtocolIsCutOffAndNothingElse) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    s.spawn("foot --app-id=innocent sh -c 'exec sleep 600'");
    const auto innocent = s.wait_bubble("innocent");
    ASSERT_TRUE(innocent);
    Process& bad = s.spawn(tool("BAD_CLIENT", "bad-client"));
    ASSERT_TRUE(s.wait_bubble("bad-client")) << bad.err();
    // It breaks the protocol a second after mapping: it is disconnected, its bubble goes.
    EXPECT_TRUE(bad.wait(10)) << "the misbehaving client was not disconnected";
    EXPECT_NE(bad.out().find("disconnected: " + std::to_string(EPROTO)), std::string::npos)
        << "it must be cut off for a protocol error: " << bad.out();
    const auto after = s.wait_list([](const json& l) { return l.size() == 1; });
    ASSERT_TRUE(after) << s.list().dump();
    EXPECT_EQ((*after)[0]["app_id"], "innocent");
    EXPECT_EQ((*after)[0]["outline"], (*innocent)["outline"]);
    EXPECT_TRUE(s.compositor().alive());
    const auto shot = s.settled_screenshot("after-protocol-error");
    ASSERT_TRUE(shot) << "the compositor no longer draws";
    const BubblePicture p = check_bubble_picture(*shot, (*after)[0], *after, background);
    ASSERT_GT(p.inside_samples, 200);
    EXPECT_GE(p.inside_content, p.inside_samples * 95 / 100) << "the innocent bubble is not drawn";
}

TEST(Robustness, FiftyClientsOpenAndCloseWithoutLeftovers) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    std::set<uint32_t> ids; // every bubble the compositor made, by its id
    // Ten at a time, half ended politely and half killed.
    for (int round = 0; round < 5; ++round) {
        std::vector<Process*> clients;
        for (int i = 0; i < 10; ++i) clients.push_back(&s.spawn("weston-simple-shm"));
        const auto up = s.wait_list(
            [](const json& l) { return count_app(l, "org.freedesktop.weston.simple-shm") == 10; },
            30);
        ASSERT_TRUE(up) << "round " << round << ": only "
                        << count_app(s.list(), "org.freedesktop.weston.simple-shm")
                        << " of 10 clients became bubbles";
        for (const auto& b : *up) ids.insert(b["id"].get<uint32_t>());
        for (size_t i = 0; i < clients.size(); ++i) clients[i]->signal(i % 2 ? SIGKILL : SIGTERM);
        const auto gone = s.wait_list([](const json& l) { return l.empty(); }, 30);
        ASSERT_TRUE(gone) << "round " << round << ": " << s.list().size() << " bubbles left over";
        ASSERT_TRUE(s.compositor().alive());
    }
    // Fifty bubbles were made, none left: an id the compositor gave twice would show fewer.
    EXPECT_EQ(ids.size(), 50u);
    EXPECT_TRUE(s.list().empty());
}

TEST(Robustness, ABadConfigLineIsReportedWithFileAndLineAndSkipped) {
    const std::string config = "# a test configuration\n"
                               "background #ff0000\n"
                               "no-such-directive 3\n"
                               "repeat-rate fast\n"
                               "focus-shape kidney\n";
    Session s(config);
    ASSERT_TRUE(s.started()) << "the compositor must start despite bad lines:\n"
                             << s.compositor().err();
    const std::string err = s.compositor().err();
    EXPECT_NE(err.find(s.config_path + ":3: unknown directive 'no-such-directive'"),
              std::string::npos)
        << err;
    EXPECT_NE(err.find(s.config_path + ":4: 'repeat-rate' wants a whole number"), std::string::npos)
        << err;
    // The good lines apply: the background is red.
    const auto img = s.screenshot("config-background");
    ASSERT_TRUE(img);
    EXPECT_EQ(img->at(5, 5), 0xff0000u);
    // The checker says the same and fails.
    const CommandResult check =
        s.run(tool("BUBBLES", "bubbles") + " --check-config -c " + s.config_path);
    EXPECT_EQ(check.status, 1);
    EXPECT_NE(check.err.find(s.config_path + ":3:"), std::string::npos) << check.err;
}

TEST(Robustness, SighupReloadsTheConfigAndKeepsEveryBubble) {
    Session s("background #ff0000\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    s.spawn("foot --app-id=kept sh -c 'exec sleep 600'");
    const auto before = s.wait_bubble("kept");
    ASSERT_TRUE(before);
    std::ofstream(s.config_path) << "background #00ff00\n";
    s.compositor().signal_process(SIGHUP);
    bool green = false;
    for (int i = 0; i < 50 && !green; ++i) {
        const auto img = s.screenshot("config-reloaded");
        green = img && img->at(5, 5) == 0x00ff00u;
        if (!green) sleep_for(0.1);
    }
    EXPECT_TRUE(green) << "SIGHUP did not apply the new background";
    const auto after = s.wait_bubble("kept");
    ASSERT_TRUE(after);
    EXPECT_EQ((*after)["id"], (*before)["id"]);
    EXPECT_EQ((*after)["pose"], (*before)["pose"]);
}

TEST(Robustness, AFailedControlRequestIsAnAnswerNotADisconnect) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const CommandResult r = s.run(bubblectl() + " map 999 10 10 --json");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("no bubble 999"), std::string::npos) << r.err;
    const CommandResult bad = s.run(bubblectl() + " map one two three");
    EXPECT_EQ(bad.status, 1);
    EXPECT_NE(bad.err.find("bubblectl: "), std::string::npos) << bad.err;
    const CommandResult help = s.run(bubblectl() + " edit --help");
    EXPECT_EQ(help.status, 0);
    EXPECT_NE(help.out.find("edit ID X0 Y0 X1 Y1"), std::string::npos) << help.out;
    EXPECT_TRUE(s.compositor().alive());
    // The same connection's next requests are answered: nothing was cut off.
    EXPECT_EQ(s.stats()["bubbles"], 0);
    EXPECT_TRUE(s.list().empty());
}

} // namespace
} // namespace bubbles::test
