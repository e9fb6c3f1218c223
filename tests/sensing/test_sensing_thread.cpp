// The sensing thread: masks behind an eventfd, sources that end or are missing.
#include "sensing/sensing_thread.hpp"

#include <gtest/gtest.h>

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
    std::this_thread::sleep_for(std::chrono::milliseconds(1300));
    const SensingStatus s = thread.status();
    EXPECT_TRUE(s.running) << s.problem;
    // The scene's 30 a second; a loaded machine may render fewer.
    EXPECT_GT(s.frames, 10u);
    EXPECT_GT(s.fps, 8);
    EXPECT_GE(s.last_mask_age, 0);
    EXPECT_LT(s.last_mask_age, 0.5);
    EXPECT_TRUE(reports.copy().empty());
}

TEST(SensingThread, AFileThatEndsIsReportedOnceAndPlayedAgain) {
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
    {
        SensingThread thread(config, reports.sink());
        const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(1500);
        while (std::chrono::steady_clock::now() < end)
            if (readable(thread.notify_fd(), 50) && thread.take_mask()) ++masks;
    }
    const auto lines = reports.copy();
    EXPECT_GT(masks, 3u) << "the sequence was not played again";
    ASSERT_EQ(lines.size(), 2u);
    EXPECT_NE(lines[0].find("has ended"), std::string::npos) << lines[0];
    EXPECT_NE(lines[1].find("gives frames again"), std::string::npos) << lines[1];
}

TEST(SensingThread, AMissingCameraIsReportedOnceAndNothingBlocks) {
    Reports reports;
    SensingConfig config;
    config.source = "/dev/video-that-is-not-there";
    config.first_retry = config.last_retry = 0.05;
    const auto start = std::chrono::steady_clock::now();
    {
        SensingThread thread(config, reports.sink());
        std::this_thread::sleep_for(std::chrono::milliseconds(400));
        const SensingStatus s = thread.status();
        EXPECT_FALSE(s.running);
        EXPECT_NE(s.problem.find("video-that-is-not-there"), std::string::npos) << s.problem;
        EXPECT_FALSE(thread.take_mask());
    }
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.5);
    ASSERT_EQ(reports.copy().size(), 1u);
}

} // namespace
} // namespace bubbles::sensing
