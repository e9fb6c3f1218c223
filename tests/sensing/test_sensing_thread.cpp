// The sensing thread: masks behind an eventfd, sources that end or are missing.
#include "sensing/sensing_thread.hpp"

#include <gtest/gtest.h>

#include <optional>

#include <opencv2/imgcodecs.hpp>

#include <chrono>
#include <filesystem>
#include <mutex>
#include <poll.h>
#include <thread>
#include <vector>

namespace bubbles::sensing {
namespace {

struct Reports {
    std::mutex mutex;
    std::vector<std::string> lines;
    SensingThread::Report sink() {
        return [this](const std::string& line) {
            std::lock_guard lock(mutex);
            lines.push_back(line);
        };
    }
    std::vector<std::string> copy() {
        std::lock_guard lock(mutex);
        return lines;
    }
};

bool readable(int fd, int ms) {
    pollfd p{fd, POLLIN, 0};
    return poll(&p, 1, ms) == 1;
}

TEST(SensingThread, PublishesMasksOfTheSimulatedTableBehindAnEventfd) {
    Reports reports;
    SensingConfig config;
    config.source = std::string("sim:") + BUBBLES_SCENES + "/clutter.json";
    SensingThread thread(config, reports.sink());
    ASSERT_TRUE(readable(thread.notify_fd(), 3000)) << "no mask in 3 s";
    const auto update = thread.take_mask();
    ASSERT_TRUE(update);
    EXPECT_EQ(update->mask.size(), cv::Size(640, 480));
    EXPECT_EQ(update->mask(130, 140), 255); // the dark mug
    EXPECT_EQ(update->mask(20, 20), 0);
    // Frames go on flowing (how fast is the benchmark's to say, not this test's).
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    // (fps counts over a second, so it is zero until one has passed)
    while ((thread.status().frames <= 10 || thread.status().fps <= 0) &&
           std::chrono::steady_clock::now() < until)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const SensingStatus s = thread.status();
    EXPECT_TRUE(s.running) << s.problem;
    EXPECT_GT(s.frames, 10u);
    EXPECT_GT(s.fps, 0);
    EXPECT_GE(s.last_mask_age, 0);
    EXPECT_LT(s.last_mask_age, 5.0) << "masks keep coming";
    EXPECT_TRUE(reports.copy().empty());
}

TEST(SensingThread, AFileThatEndsIsReportedOnceAndNotPlayedAgain) {
    const std::string dir = std::string(BUBBLES_ARTEFACTS) + "/sensing-sequence";
    std::filesystem::create_directories(dir);
    for (int i = 0; i < 3; ++i)
        cv::imwrite(dir + "/frame_0" + std::to_string(i) + ".png",
                    cv::Mat1b(120, 160, uchar(40 + 60 * i)));
    Reports reports;
    SensingConfig config;
    config.source = dir + "/frame_%02d.png";
    config.first_retry = config.last_retry = 0.05;
    uint64_t masks = 0;
    std::vector<double> times;
    {
        SensingThread thread(config, reports.sink());
        // Until the thread is done with the file (it never opens it again), then what it
        // published before that.
        const auto limit = std::chrono::steady_clock::now() + std::chrono::seconds(20);
        const auto take = [&] {
            if (auto m = thread.take_mask()) {
                ++masks;
                times.push_back(m->frame_time);
            }
        };
        while (std::chrono::steady_clock::now() < limit && !thread.status().ended)
            if (readable(thread.notify_fd(), 50)) take();
        ASSERT_TRUE(thread.status().ended) << "the end of the sequence was never reached";
        take();
        EXPECT_NE(thread.status().problem.find("has ended"), std::string::npos);
    }
    const auto lines = reports.copy();
    EXPECT_EQ(masks, 3u) << "the sequence was not played exactly once";
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_NE(lines[0].find("has ended"), std::string::npos) << lines[0];
    EXPECT_EQ(lines[0].find("trying again"), std::string::npos) << lines[0];
    // Timed by the sequence's rate (30 frames a second), not by when they were read.
    ASSERT_EQ(times.size(), 3u);
    EXPECT_NEAR(times[2] - times[0], 2.0 / 30, 1e-9);
}

TEST(SensingThread, AMissingCameraIsReportedOnceAndNothingBlocks) {
    Reports reports;
    SensingConfig config;
    config.source = "/dev/video-that-is-not-there";
    config.first_retry = config.last_retry = 0.05;
    const auto start = std::chrono::steady_clock::now();
    {
        SensingThread thread(config, reports.sink());
        const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
        while (thread.status().problem.empty() && std::chrono::steady_clock::now() < until)
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        // Ten more tries to open it, none of which may report again.
        const uint64_t first = thread.status().failed_opens;
        while (thread.status().failed_opens < first + 10 &&
               std::chrono::steady_clock::now() < until)
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        const SensingStatus s = thread.status();
        EXPECT_GE(s.failed_opens, first + 10) << "the camera was not tried again";
        EXPECT_FALSE(s.running);
        EXPECT_NE(s.problem.find("video-that-is-not-there"), std::string::npos) << s.problem;
        EXPECT_FALSE(thread.take_mask());
    }
    // Nothing blocks: a thread stuck on the camera would never let the destructor return;
    // the bound is generous, for loaded machines.
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10);
    ASSERT_EQ(reports.copy().size(), 1u);
}

} // namespace
} // namespace bubbles::sensing
