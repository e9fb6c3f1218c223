// Faults from outside: clients that flood, hoard or overreach, and a flood of control
// requests. Each time the compositor keeps running, and a witness (a terminal whose typed
// keys are written to a file) keeps drawing and answering input.
#include "harness.hpp"
#include "interaction_helpers.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

namespace bubbles::test {
namespace {

struct Witness {
    std::string file;
    json bubble;
};

// A terminal that writes what is typed into it to a file, once it shows.
std::optional<Witness> start_witness(Session& s) {
    Witness w{s.runtime_dir + "/witness-typed", {}};
    // The prompt starts halfway down, so that what is typed shows in S, undistorted.
    s.spawn("foot --app-id witness sh -c 'printf \"\\n%.0s\" $(seq 14); cat > " + w.file + "'");
    const auto b = s.wait_bubble("witness", 30);
    if (!b) return std::nullopt;
    w.bubble = *b;
    return w;
}

// The witness is given the keyboard and typed into: the text reaches it, and its bubble
// shows it (the terminal echoes what is typed).
void expect_witness_answers(Session& s, const Witness& w, const std::string& text) {
    const auto before = s.settled_screenshot("witness-before-" + text);
    ASSERT_TRUE(before);
    ASSERT_EQ(
        s.run(bubblectl() + " focus " + std::to_string(w.bubble["id"].get<uint32_t>())).status, 0);
    const CommandResult typed = s.run("wtype '" + text + "' && wtype -k Return");
    ASSERT_EQ(typed.status, 0) << typed.err;
    EXPECT_TRUE(
        wait_until([&] { return read_text(w.file).find(text + "\n") != std::string::npos; }, 15))
        << "the witness got '" << read_text(w.file) << "'";
    std::optional<Image> after;
    double share = 0;
    EXPECT_TRUE(wait_until(
        [&] {
            after = s.screenshot("witness-after-" + text);
            share = after ? changed_share(*before, *after, w.bubble) : 0;
            // The shortest line typed here changes 0.13 % of the box.
            return share > 0.001;
        },
        10))
        << "the witness did not draw what was typed (" << 100 * share << " % of its box changed)";
    EXPECT_TRUE(s.compositor().alive());
}

// Waits for a line of the process's output that begins with `word`; the rest of it.
std::optional<std::string> wait_said(Process& p, const std::string& word, double seconds) {
    std::optional<std::string> said;
    wait_until(
        [&] {
            const std::string out = p.out();
            const size_t at = out.find(word);
            if (at == std::string::npos) return false;
            const size_t end = out.find('\n', at);
            if (end == std::string::npos) return false;
            said = out.substr(at + word.size(), end - at - word.size());
            return true;
        },
        seconds);
    return said;
}

// Every fault test: a session with the witness on the table.
class Faults : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(s.started()) << s.compositor().err();
        witness = start_witness(s);
        ASSERT_TRUE(witness);
    }
    Session s;
    std::optional<Witness> witness;
};

TEST_F(Faults, AClientCommittingTenThousandTimesASecondHarmsNoOther) {
    // Commits handled before the client starts (it floods as soon as it has mapped).
    const auto handled = [&] { return s.stats()["commits"].get<uint64_t>(); };
    const uint64_t before = handled();
    Process& flood = s.spawn(tool("BAD_CLIENT", "bad-client") + " flood");
    ASSERT_TRUE(wait_said(flood, "mapped", 15)) << flood.err();
    // While it floods, the compositor answers.
    const CommandResult during = s.run(bubblectl() + " list", 10);
    EXPECT_EQ(during.status, 0) << "no answer during the flood: " << during.err;
    const auto flooded = wait_said(flood, "flooded ", 20);
    ASSERT_TRUE(flooded) << flood.out() << flood.err();
    const long sent = std::stol(*flooded);
    EXPECT_GE(sent, 20000) << "the client did not get to flood";
    // The compositor took every commit the client sent, not only the client its own count.
    EXPECT_TRUE(wait_until([&] { return handled() - before >= uint64_t(sent); }, 15))
        << "of " << sent << " commits the compositor handled " << handled() - before;
    EXPECT_TRUE(flood.alive()) << "a client that only commits often was cut off";
    expect_witness_answers(s, *witness, "after the flood");
}

TEST_F(Faults, AClientThatHoardsBuffersHarmsNoOther) {
    Process& hoard = s.spawn(tool("BAD_CLIENT", "bad-client") + " hoard");
    const auto hoarded = wait_said(hoard, "hoarded ", 60);
    ASSERT_TRUE(hoarded) << hoard.out() << hoard.err();
    EXPECT_EQ(*hoarded, "2000");
    expect_witness_answers(s, *witness, "beside the hoard");
    // Killed with its 2,000 buffers, it takes its bubble with it.
    hoard.signal(SIGKILL);
    EXPECT_TRUE(s.wait_list([](const json& l) { return l.size() == 1; })) << s.list().dump();
    expect_witness_answers(s, *witness, "after the hoard");
}

TEST_F(Faults, A16kBufferIsShownWithoutHarm) {
    Process& huge = s.spawn(tool("BAD_CLIENT", "bad-client") + " huge");
    ASSERT_TRUE(wait_said(huge, "huge", 30)) << huge.out() << huge.err();
    const auto b = s.wait_bubble_where(
        [](const json& x) { return x["app_id"] == "bad-client" && x["content"]["width"] == 16384; },
        30);
    EXPECT_TRUE(b) << "the 16k window has no bubble of its size: " << s.list().dump();
    expect_witness_answers(s, *witness, "beside the huge one");
}

TEST_F(Faults, AFloodOfControlRequestsIsAnsweredAndHarmsNothing) {
    const std::string ctl = bubblectl();
    const std::string id = std::to_string(witness->bubble["id"].get<uint32_t>());
    // Four at once, 200 requests each: lists, maps and operations that change nothing
    // in the end (a turn there and back).
    std::vector<Process*> flooders;
    for (int k = 0; k < 4; ++k)
        flooders.push_back(&s.spawn(
            "failed=0; for i in $(seq 50); do " + ctl + " list >/dev/null && " + ctl + " map " +
            id + " 100 100 >/dev/null && " + ctl + " rotate " + id + " 1 >/dev/null && " + ctl +
            " rotate " + id + " -1 >/dev/null || failed=$((failed+1)); done; echo failed $failed"));
    for (Process* f : flooders) {
        const auto failed = wait_said(*f, "failed ", 120);
        ASSERT_TRUE(failed) << "a flooder did not finish";
        EXPECT_EQ(*failed, "0") << "requests went unanswered";
    }
    const json after = s.list();
    ASSERT_EQ(after.size(), 1u);
    EXPECT_NEAR(after[0]["pose"]["rotation"].get<double>(),
                witness->bubble["pose"]["rotation"].get<double>(), 1e-9);
    expect_witness_answers(s, *witness, "after the requests");
}

// The camera a FIFO that nobody writes: opening it blocks the sensing thread for good. The
// main loop must not wait for it anywhere.
TEST(StalledCamera, ACameraThatNeverDeliversBlocksNothingElse) {
    char dir[] = "/tmp/bubbles-fifo-XXXXXX";
    ASSERT_TRUE(mkdtemp(dir));
    const std::string fifo = std::string(dir) + "/camera.mjpeg";
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    Session s("sensing-camera " + fifo + "\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const auto witness = start_witness(s);
    ASSERT_TRUE(witness);
    const CommandResult status = s.run(bubblectl() + " sensing status", 10);
    EXPECT_EQ(status.status, 0) << "the sensing status waited for the camera: " << status.err;
    EXPECT_NE(status.out.find("0 frames"), std::string::npos) << status.out;
    expect_witness_answers(s, *witness, "while the camera stalls");
    // A writer that comes and goes at once gives the reader an end of file and no frame:
    // whatever the source makes of it, the session goes on.
    { std::ofstream unblock(fifo); }
    expect_witness_answers(s, *witness, "after the camera went");
    std::filesystem::remove_all(dir);
}

} // namespace
} // namespace bubbles::test
