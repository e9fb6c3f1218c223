// Layouts survive a restart and a crash: the state file is written atomically, read back
// when the app returns, and a corrupt one is moved aside.
#include "harness.hpp"

#include <gtest/gtest.h>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <sys/mount.h>
#include <unistd.h>

namespace bubbles::test {
namespace {

namespace fs = std::filesystem;

std::string temp_dir() {
    char tmpl[] = "/tmp/bubbles-state-XXXXXX";
    return mkdtemp(tmpl);
}

json read_json(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return json::parse(s.str(), nullptr, false);
}

const char* kept_app = "foot --app-id=kept --window-size-pixels=600x400 sh -c 'exec sleep 600'";

// Starts the kept app in the session; its bubble once it is warped (none if the session or
// the app did not start).
std::optional<json> start_kept(Session& s) {
    if (!s.started()) return std::nullopt;
    s.spawn(kept_app);
    return s.wait_bubble("kept");
}

// Waits until the state file holds one bubble, in the cut buffer.
bool cut_saved(const std::string& file) {
    return wait_until(
        [&] {
            const json doc = read_json(file);
            return doc.is_object() && doc["bubbles"].size() == 1 &&
                   doc["bubbles"][0]["cut"] == true;
        },
        10);
}

std::string id_of(const json& bubble) {
    return std::to_string(bubble["id"].get<uint32_t>());
}

TEST(Persistence, ALayoutComesBackAfterTheCompositorIsKilled) {
    const std::string state = temp_dir();
    const std::string file = state + "/bubbles/layout.json";
    json before;
    {
        Session s("", {}, state);
        const auto b = start_kept(s);
        ASSERT_TRUE(b) << s.compositor().err();
        const std::string id = id_of(*b);
        ASSERT_EQ(s.ctl("vdelta " + id + " 0.4").status, 0);
        ASSERT_EQ(s.ctl("move " + id + " 700 420").status, 0);
        ASSERT_EQ(s.ctl("rotate " + id + " 12").status, 0);
        const std::string stroke = s.runtime_dir + "/stroke.json";
        std::ofstream(stroke) << "[[640, 420], [700, 420], [760, 430]]";
        ASSERT_EQ(s.ctl("annotate " + id + " " + stroke).status, 0);
        ASSERT_TRUE(wait_until(
            [&] {
                const json doc = read_json(file);
                return doc.is_object() && !doc["bubbles"].empty() &&
                       doc["bubbles"][0]["vdelta"] == 0.4 &&
                       doc["bubbles"][0]["pose"]["angle"].get<double>() != 0 &&
                       !doc["bubbles"][0]["strokes"].empty();
            },
            10))
            << "the changes were not saved: " << read_json(file).dump();
        before = *s.wait_bubble("kept");
        s.compositor_may_end();
        s.compositor().signal(SIGKILL);
        s.compositor().wait(5);
    }
    Session s("", {}, state);
    const auto after = start_kept(s);
    ASSERT_TRUE(after) << s.compositor().err();
    EXPECT_DOUBLE_EQ((*after)["vdelta"].get<double>(), 0.4);
    EXPECT_EQ((*after)["pose"], before["pose"]);
    EXPECT_EQ((*after)["shape"], before["shape"]);
    EXPECT_EQ((*after)["outline"].size(), before["outline"].size());
    EXPECT_EQ((*after)["annotations"], 1) << "the annotation did not come back";
    fs::remove_all(state);
}

TEST(Persistence, LightsAreLitAgainAfterARestart) {
    // A light has no client that comes back: the compositor lights it again, with its
    // colour, intensity and pose; one put out stays out.
    const std::string state = temp_dir();
    const std::string file = state + "/bubbles/layout.json";
    const auto saved_lights = [&] {
        const json doc = read_json(file);
        int n = 0;
        if (doc.is_object())
            for (const auto& b : doc["bubbles"]) n += b.contains("light");
        return n;
    };
    const auto lights = [](Session& s) {
        std::vector<json> out;
        for (const auto& b : s.list())
            if (b["kind"] == "light") out.push_back(b);
        return out;
    };
    json warm_pose;
    {
        Session s("", {}, state);
        ASSERT_TRUE(s.started()) << s.compositor().err();
        const CommandResult warm =
            s.ctl("--json light new 600 400 --colour 16764006 --intensity 0.8");
        ASSERT_EQ(warm.status, 0) << warm.err;
        const std::string id = id_of(json::parse(warm.out));
        ASSERT_EQ(s.ctl("light new 1300 700 --colour 255").status, 0);
        ASSERT_EQ(s.ctl("rotate " + id + " 20").status, 0);
        ASSERT_TRUE(wait_until([&] { return saved_lights() == 2; }, 10)) << saved_lights();
        for (const auto& b : lights(s))
            if (id_of(b) == id) warm_pose = b["pose"];
        ASSERT_FALSE(warm_pose.is_null());
        // The rotation's save is on disk (a light turned by 20°).
        ASSERT_TRUE(wait_until(
            [&] {
                const json doc = read_json(file);
                if (!doc.is_object()) return false;
                for (const auto& b : doc["bubbles"])
                    if (b.contains("light") &&
                        std::abs(b["pose"]["angle"].get<double>() - 20 * M_PI / 180) < 1e-6)
                        return true;
                return false;
            },
            10));
    }
    {
        Session s("", {}, state);
        ASSERT_TRUE(s.started()) << s.compositor().err();
        const std::vector<json> back = lights(s);
        ASSERT_EQ(back.size(), 2u) << s.compositor().err();
        const json* warm = nullptr;
        for (const auto& b : back)
            if (b["pose"] == warm_pose) warm = &b;
        ASSERT_TRUE(warm) << "the turned light did not keep its pose";
        const Point centre = centroid_table(*warm);
        const auto shot = s.settled_screenshot("persist-light");
        ASSERT_TRUE(shot);
        const uint32_t got = shot->at(int(centre.first), int(centre.second));
        EXPECT_NEAR(int((got >> 16) & 0xff), 0xcc, 2) << std::hex << got;
        EXPECT_NEAR(int((got >> 8) & 0xff), 0xa3, 2) << std::hex << got;
        EXPECT_NEAR(int(got & 0xff), 0x52, 2) << std::hex << got;
        ASSERT_EQ(s.ctl("delete " + id_of(*warm)).status, 0);
        EXPECT_TRUE(wait_until([&] { return saved_lights() == 1; }, 10)) << saved_lights();
    }
    Session s("", {}, state);
    ASSERT_TRUE(s.started()) << s.compositor().err();
    EXPECT_EQ(lights(s).size(), 1u) << "the light put out came back";
    fs::remove_all(state);
}

TEST(Persistence, GroupsAndPinsComeBackWithTheirBubbles) {
    const std::string state = temp_dir();
    const std::string file = state + "/bubbles/layout.json";
    // Both apps in a session on the state directory, and their list entries.
    const auto start_both = [&](std::unique_ptr<Session>& s) {
        s = std::make_unique<Session>("", std::vector<std::string>{}, state);
        for (const char* name : {"kept-a", "kept-b"})
            s->spawn(std::string("foot --app-id=") + name +
                     " --window-size-pixels=500x350 sh -c 'exec sleep 600'");
        return std::pair(s->wait_bubble("kept-a"), s->wait_bubble("kept-b"));
    };
    {
        std::unique_ptr<Session> session;
        const auto [a, b] = start_both(session);
        Session& s = *session;
        ASSERT_TRUE(a && b) << s.compositor().err();
        const std::string ia = std::to_string((*a)["id"].get<uint32_t>());
        const std::string ib = std::to_string((*b)["id"].get<uint32_t>());
        ASSERT_EQ(s.ctl("group " + ia + " " + ib).status, 0);
        ASSERT_EQ(s.ctl("pin " + ib + " on").status, 0);
        ASSERT_TRUE(wait_until(
            [&] {
                const json doc = read_json(file);
                int grouped = 0, pinned = 0;
                if (doc.is_object())
                    for (const auto& e : doc["bubbles"]) {
                        grouped += e.contains("group") && e["group"] != "";
                        pinned += e.contains("pinned") && e["pinned"] == true;
                    }
                return grouped == 2 && pinned == 1;
            },
            10))
            << "the group and the pin were not saved: " << read_json(file).dump();
        s.compositor_may_end();
        s.compositor().signal(SIGKILL);
        s.compositor().wait(5);
    }
    std::unique_ptr<Session> session;
    const auto [a, b] = start_both(session);
    Session& s = *session;
    ASSERT_TRUE(a && b) << s.compositor().err();
    const auto again = s.wait_list([&](const json& list) {
        for (const auto& e : list)
            if (e["app_id"] == "kept-a") return e["group"].size() == 1;
        return false;
    });
    ASSERT_TRUE(again) << "the group did not come back";
    for (const auto& e : *again) {
        if (e["app_id"] == "kept-a") {
            EXPECT_EQ(e["group"], json::array({(*b)["id"]}));
            EXPECT_FALSE(e["pinned"].get<bool>());
        }
        if (e["app_id"] == "kept-b") {
            EXPECT_TRUE(e["pinned"].get<bool>());
        }
    }
    fs::remove_all(state);
}

TEST(Persistence, TheMatchingRuleDecidesWhetherARenamedAppGetsItsLayout) {
    for (const bool by_app_id : {false, true}) {
        SCOPED_TRACE(by_app_id ? "restore-match app-id" : "the default");
        const std::string config = by_app_id ? "restore-match app-id\n" : "";
        const std::string state = temp_dir();
        const std::string file = state + "/bubbles/layout.json";
        const auto app = [](const char* title) {
            return std::string("foot --app-id=renamed --title=") + title +
                   " --window-size-pixels=500x350 sh -c 'exec sleep 600'";
        };
        json moved;
        {
            Session s(config, {}, state);
            s.spawn(app("first"));
            const auto b = s.wait_bubble("renamed");
            ASSERT_TRUE(b) << s.compositor().err();
            ASSERT_EQ(
                s.ctl("move " + std::to_string((*b)["id"].get<uint32_t>()) + " 500 300").status, 0);
            moved = (*s.wait_bubble("renamed"))["pose"];
            ASSERT_TRUE(wait_until(
                [&] {
                    const json doc = read_json(file);
                    return doc.is_object() && !doc["bubbles"].empty() &&
                           doc["bubbles"][0]["pose"]["x"] == moved["x"];
                },
                10))
                << "the move was not saved: " << read_json(file).dump();
        }
        Session s(config, {}, state);
        s.spawn(app("second"));
        const auto b = s.wait_bubble("renamed");
        ASSERT_TRUE(b) << s.compositor().err();
        EXPECT_EQ((*b)["title"], "second");
        if (by_app_id)
            EXPECT_EQ((*b)["pose"], moved);
        else
            EXPECT_NE((*b)["pose"], moved);
        fs::remove_all(state);
    }
}

TEST(Persistence, ACutBubbleGoesBackIntoTheCutBufferAfterARestart) {
    const std::string state = temp_dir();
    const std::string file = state + "/bubbles/layout.json";
    json shape;
    {
        Session s("", {}, state);
        const auto b = start_kept(s);
        ASSERT_TRUE(b) << s.compositor().err();
        const std::string id = id_of(*b);
        ASSERT_EQ(s.ctl("edit " + id + " 700 300 700 260").status, 0);
        shape = (*s.wait_bubble("kept"))["shape"];
        ASSERT_EQ(s.ctl("cut " + id).status, 0);
        ASSERT_TRUE(cut_saved(file)) << "the cut was not saved: " << read_json(file).dump();
        s.compositor_may_end();
        s.compositor().signal(SIGKILL);
        s.compositor().wait(5);
    }
    Session s("", {}, state);
    ASSERT_TRUE(s.started()) << s.compositor().err();
    s.spawn(kept_app);
    // The app came back (its bubble was made, the log says), into the cut buffer: nothing of
    // it on the table until a paste.
    ASSERT_TRUE(wait_until(
        [&] { return s.compositor().err().find("xdg 'kept'") != std::string::npos; }, 20))
        << s.compositor().err();
    EXPECT_TRUE(s.list().empty());
    const CommandResult pasted = s.ctl("--json paste 900 500");
    ASSERT_EQ(pasted.status, 0) << pasted.err;
    const auto b = s.wait_bubble("kept");
    ASSERT_TRUE(b);
    EXPECT_EQ((*b)["shape"], shape);
    fs::remove_all(state);
}

TEST(Persistence, ACutLightGoesBackIntoTheCutBufferAfterARestart) {
    const std::string state = temp_dir();
    const std::string file = state + "/bubbles/layout.json";
    {
        Session s("", {}, state);
        ASSERT_TRUE(s.started()) << s.compositor().err();
        const CommandResult made = s.ctl("--json light new 600 400 --colour 65280");
        ASSERT_EQ(made.status, 0) << made.err;
        ASSERT_EQ(s.ctl("cut " + id_of(json::parse(made.out))).status, 0);
        ASSERT_TRUE(cut_saved(file)) << "the cut was not saved: " << read_json(file).dump();
    }
    Session s("", {}, state);
    ASSERT_TRUE(s.started()) << s.compositor().err();
    EXPECT_TRUE(s.list().empty()) << "the cut light is not on the table";
    const CommandResult pasted = s.ctl("--json paste 900 500");
    ASSERT_EQ(pasted.status, 0) << pasted.err;
    const json list = s.list();
    ASSERT_EQ(list.size(), 1u);
    EXPECT_EQ(list[0]["kind"], "light");
    fs::remove_all(state);
}

TEST(Persistence, AKillDuringAHundredEditsLeavesTheOldOrTheNewLayout) {
    const std::string state = temp_dir();
    const std::string file = state + "/bubbles/layout.json";
    {
        Session s("", {}, state);
        const auto b = start_kept(s);
        ASSERT_TRUE(b) << s.compositor().err();
        const std::string id = id_of(*b);
        // 0.301 to 0.400: none of them the default (0.12), so a file that kept none of the
        // edits fails below.
        s.spawn("i=300; while [ $i -lt 400 ]; do i=$((i+1)); " + bubblectl() + " vdelta " + id +
                " 0.$i; done");
        // Somewhere in the middle of the edits (they keep saving), once the first of them is
        // on disk, the compositor dies.
        ASSERT_TRUE(wait_until(
            [&] {
                json saved = read_json(file);
                return saved.is_object() && !saved["bubbles"].empty() &&
                       saved["bubbles"][0]["vdelta"].get<double>() > 0.3;
            },
            30))
            << "no edit was saved";
        sleep_for(0.3);
        s.compositor_may_end();
        s.compositor().signal(SIGKILL);
        s.compositor().wait(5);
    }
    const json doc = read_json(file);
    ASSERT_TRUE(doc.is_object()) << "the state file is broken";
    ASSERT_EQ(doc["bubbles"].size(), 1u);
    const double saved = doc["bubbles"][0]["vdelta"].get<double>();
    EXPECT_GE(saved, 0.301);
    EXPECT_LE(saved, 0.4);
    Session s("", {}, state);
    const auto after = start_kept(s);
    ASSERT_TRUE(after) << s.compositor().err();
    EXPECT_DOUBLE_EQ((*after)["vdelta"].get<double>(), saved) << "the bubble came back as saved";
    fs::remove_all(state);
}

// A small tmpfs of the test's own, unmounted (and removed) when the test ends however it ends.
class SmallFilesystem {
public:
    explicit SmallFilesystem(const std::string& size)
        : dir_(temp_dir()) {
        if (mount("tmpfs", dir_.c_str(), "tmpfs", 0, ("size=" + size).c_str()) != 0)
            error_ = std::strerror(errno);
    }
    ~SmallFilesystem() {
        if (error_.empty()) umount2(dir_.c_str(), MNT_DETACH);
        fs::remove_all(dir_);
    }
    SmallFilesystem(const SmallFilesystem&) = delete;
    SmallFilesystem& operator=(const SmallFilesystem&) = delete;
    const std::string& dir() const { return dir_; }
    const std::string& error() const { return error_; }
    // Writes path until the filesystem has no room left; the bytes written.
    static size_t fill(const std::string& path) {
        const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
        if (fd < 0) return 0;
        const std::string block(4096, 'x');
        size_t written = 0;
        for (size_t chunk : {size_t(4096), size_t(1)})
            for (;;) {
                const ssize_t n = write(fd, block.data(), chunk);
                if (n <= 0) break;
                written += size_t(n);
            }
        close(fd);
        return written;
    }

private:
    std::string dir_, error_;
};

json state_file_stats(Session& s) {
    const json stats = json::parse(s.ctl("--json stats").out, nullptr, false);
    return stats.is_object() ? stats["state_file"] : json();
}

// The state directory on a filesystem that fills up while operations run: the layout saved
// before stays whole, the compositor says once that it cannot save (not once per change or
// attempt), and saves the newest layout as soon as there is room again.
TEST(Persistence, AFullDiskLosesNothingSavedSaysSoOnceAndSavesWhenThereIsRoom) {
    if (geteuid() != 0) GTEST_SKIP() << "mounting a tmpfs needs root (CI runs as root)";
    SmallFilesystem disk("512k");
    ASSERT_TRUE(disk.error().empty()) << "cannot mount a tmpfs: " << disk.error();
    const std::string file = disk.dir() + "/bubbles/layout.json";
    Session s("", {}, disk.dir());
    const auto b = start_kept(s);
    ASSERT_TRUE(b) << s.compositor().err();
    const std::string id = id_of(*b);
    const auto saved_vdelta = [&]() -> std::optional<double> {
        const json doc = read_json(file);
        if (!doc.is_object() || doc["bubbles"].size() != 1) return std::nullopt;
        return doc["bubbles"][0]["vdelta"].get<double>();
    };
    ASSERT_EQ(s.ctl("vdelta " + id + " 0.31").status, 0);
    ASSERT_TRUE(wait_until([&] { return saved_vdelta() == 0.31; }, 10)) << "saved before";

    const std::string filler = disk.dir() + "/filler";
    ASSERT_GT(SmallFilesystem::fill(filler), 100000u);
    for (const char* v : {"0.32", "0.33", "0.34", "0.35", "0.36"})
        ASSERT_EQ(s.ctl(std::string("vdelta ") + id + " " + v).status, 0) << "still answers";
    // The attempts themselves are the event the "once" below waits for: a first failure and
    // two retries after it.
    ASSERT_TRUE(wait_until([&] { return state_file_stats(s).value("failures", 0) >= 3; }, 20))
        << state_file_stats(s).dump();
    const json failing = state_file_stats(s);
    ASSERT_TRUE(failing["error"].is_string());
    EXPECT_NE(failing["error"].get<std::string>().find("No space left"), std::string::npos)
        << failing.dump();
    const std::string log = s.compositor().err();
    size_t reports = 0;
    for (size_t at = log.find("cannot write"); at != std::string::npos;
         at = log.find("cannot write", at + 1))
        ++reports;
    EXPECT_EQ(reports, 1u) << "said once, not once per attempt:\n" << log;
    EXPECT_EQ(saved_vdelta(), 0.31) << "what was saved before the disk filled stays whole";
    EXPECT_FALSE(fs::exists(file + ".tmp")) << "no half-written file holds the space";
    EXPECT_EQ(s.ctl("--json list").status, 0) << "the compositor keeps running";

    fs::remove(filler);
    EXPECT_TRUE(wait_until([&] { return saved_vdelta() == 0.36; }, 10))
        << "saved again once there is room: " << state_file_stats(s).dump();
    EXPECT_TRUE(state_file_stats(s)["error"].is_null());
    EXPECT_NE(s.compositor().err().find("saved again"), std::string::npos);
}

TEST(Persistence, ACorruptStateFileIsReportedMovedAsideAndDefaultsApply) {
    const std::string state = temp_dir();
    fs::create_directories(state + "/bubbles");
    std::ofstream(state + "/bubbles/layout.json") << "{\"bubbles\": [ {\"app_id\": 3";
    Session s("", {}, state);
    ASSERT_TRUE(s.started()) << "the compositor must start with a corrupt state file:\n"
                             << s.compositor().err();
    EXPECT_NE(s.compositor().err().find("corrupt"), std::string::npos) << s.compositor().err();
    EXPECT_TRUE(fs::exists(state + "/bubbles/layout.json.corrupt"));
    s.spawn(kept_app);
    const auto b = s.wait_bubble("kept");
    ASSERT_TRUE(b);
    EXPECT_DOUBLE_EQ((*b)["vdelta"].get<double>(), 0.12);
    fs::remove_all(state);
}

} // namespace
} // namespace bubbles::test
