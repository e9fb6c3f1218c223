// Laser dots found in the simulated camera's pictures, and queued by the sensing thread.
#include "sensing/laser_detector.hpp"
#include "sensing/sensing_thread.hpp"
#include "sensing/tabletop_sim.hpp"

#include "scene_support.hpp"
#include <gtest/gtest.h>

#include <poll.h>

#include <chrono>
#include <thread>

namespace bubbles::sensing {
namespace {

using test::scene;

// Each true dot has a found one within a pixel, and nothing else was found.
void expect_found(const std::vector<LaserDot>& found, const std::vector<warp::Vec2>& truth) {
    ASSERT_EQ(found.size(), truth.size());
    for (const auto& t : truth) {
        double best = 1e9;
        for (const auto& f : found) best = std::min(best, (f.at - t).norm());
        EXPECT_LT(best, 1.0) << "no dot found near (" << t.x() << ", " << t.y() << ")";
    }
}

TEST(LaserDots, AreFoundWithinAPixelAsTheyMoveAppearAndVanish) {
    const TabletopSimulator sim(scene("lasers.json"));
    for (double t : {0.2, 0.7, 1.3}) {
        const SimFrame f = sim.render(t);
        SCOPED_TRACE("t = " + std::to_string(t));
        expect_found(find_laser_dots(f.camera), f.lasers);
    }
    EXPECT_EQ(sim.render(0.2).lasers.size(), 2u); // one not yet there
    EXPECT_EQ(sim.render(1.3).lasers.size(), 2u); // one gone
}

TEST(LaserDots, NoneOnAClutteredTableWithoutLasers) {
    const TabletopSimulator sim(scene("clutter.json"));
    EXPECT_TRUE(find_laser_dots(sim.render(0).camera).empty());
    EXPECT_TRUE(find_laser_dots(cv::Mat1b(100, 100, uchar(255))).empty()); // grey: none
    EXPECT_TRUE(find_laser_dots(cv::Mat()).empty());
}

TEST(SensingThread, QueuesEveryLaserSampleInOrder) {
    SensingConfig config;
    config.source = std::string("sim:") + BUBBLES_SCENES + "/lasers.json";
    SensingThread thread(config, [](const std::string&) {});
    std::vector<LaserSample> samples;
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(1200);
    while (std::chrono::steady_clock::now() < end) {
        pollfd p{thread.notify_fd(), POLLIN, 0};
        if (poll(&p, 1, 50) == 1) {
            thread.take_mask();
            for (auto& s : thread.take_laser_samples()) samples.push_back(std::move(s));
        }
    }
    ASSERT_GT(samples.size(), 8u);
    for (size_t i = 1; i < samples.size(); ++i) {
        EXPECT_GT(samples[i].frame, samples[i - 1].frame);
        EXPECT_GE(samples[i].frame_time, samples[i - 1].frame_time);
    }
    // The moving dot goes right at 60 px a second: the first dot near (320 + 60 t, 240 - 30 t).
    for (const auto& s : samples) {
        double best = 1e9;
        const warp::Vec2 expected(320 + 60 * s.frame_time, 240 - 30 * s.frame_time);
        for (const auto& d : s.dots) best = std::min(best, (d - expected).norm());
        EXPECT_LT(best, 1.5) << "at " << s.frame_time << " s";
    }
    EXPECT_EQ(thread.status().laser_samples_dropped, 0u);
}

} // namespace
} // namespace bubbles::sensing
