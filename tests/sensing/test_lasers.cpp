// Laser dots found in the simulated camera's pictures, their colours read from the halo and
// measured, and queued by the sensing thread.
#include "sensing/laser_colours.hpp"
#include "sensing/laser_detector.hpp"
#include "sensing/sensing_thread.hpp"
#include "sensing/tabletop_sim.hpp"

#include "scene_support.hpp"
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <poll.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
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

// Static dots as a camera sees them (cores saturating every channel, a bloom, leakage) of the
// given colour at the middle of red, white and grey content; they come on at 0.1 s.
SimScene dots_on_content(const std::string& colour) {
    std::string json = R"({"table": [640, 480], "camera": {"blur": 0.8, "noise": 2.0},
        "content": [{"box": [40, 40, 160, 160], "colour": [1, 0, 0]},
                    {"box": [240, 40, 160, 160], "colour": [1, 1, 1]},
                    {"box": [440, 40, 160, 160], "colour": [0.5, 0.5, 0.5]}],
        "lasers": [)";
    for (int i = 0; i < 3; ++i)
        json += std::string(i ? "," : "") + R"({"at": [)" + std::to_string(120 + 200 * i) +
                R"(, 120], "appears": 0.1, "colour": )" + colour +
                R"(, "level": 3000, "spot": 1.5, "bloom": [4, 0.05]})";
    json += "]}";
    std::string error;
    auto scene = parse_scene(json, error);
    EXPECT_TRUE(scene) << error;
    return scene ? *scene : SimScene{};
}

constexpr const char* red_laser = "[1, 0.28, 0.2]";
constexpr const char* green_laser = "[0.2, 1, 0.35]";

// The colours found for the three dots, seen at once, and with the table seen before them.
using Names = std::vector<std::string>;
std::pair<Names, Names> colours_found(const TabletopSimulator& sim,
                                      const LaserParams& params = {}) {
    const auto colours = [](const std::vector<LaserDot>& dots) {
        Names out;
        for (const LaserDot& d : dots) out.push_back(colour_name(d.colour));
        return out;
    };
    const cv::Mat3b with_dots = sim.render(0.2).camera;
    LaserDetector detector(params);
    EXPECT_TRUE(detector.find(sim.render(0).camera).empty());
    return {colours(find_laser_dots(with_dots, params)), colours(detector.find(with_dots))};
}

TEST(LaserDots, ARedLaserReadsRedOverSaturatedRedWhiteAndGreyContentAndAGreenOneGreen) {
    // Their cores saturate every channel: only the halo tells the colour.
    const TabletopSimulator red(dots_on_content(red_laser)), green(dots_on_content(green_laser));
    const cv::Vec3b core = red.render(0.2).camera(120, 320);
    EXPECT_EQ(core, cv::Vec3b(255, 255, 255)) << "the red dot's core is white";
    const auto [red_at_once, red_after] = colours_found(red);
    const auto [green_at_once, green_after] = colours_found(green);
    EXPECT_EQ(red_at_once, Names(3, "red"));
    EXPECT_EQ(red_after, Names(3, "red"));
    EXPECT_EQ(green_at_once, Names(3, "green"));
    EXPECT_EQ(green_after, Names(3, "green"));
}

TEST(LaserDots, ASaturatedCoreWithItsBloomIsCentredWithinATenthOfAPixel) {
    // A fast stroke over stripes and red, white and grey content: the level each pixel had
    // before the dot came is taken from the frames before, so the stripes under the dot pull
    // its centre no way.
    const TabletopSimulator sim(scene("laser-fast.json"));
    LaserDetector detector;
    double sum2 = 0, worst = 0;
    int n = 0;
    for (int f = 0; f < 90; ++f) {
        const SimFrame frame = sim.render(f / sim.scene().fps);
        const auto found = detector.find(frame.camera);
        ASSERT_EQ(found.size(), frame.lasers.size()) << "frame " << f;
        if (f == 0 || found.empty()) continue; // nothing seen before the first frame
        const double e = (found[0].at - frame.lasers[0]).norm();
        sum2 += e * e;
        worst = std::max(worst, e);
        ++n;
    }
    ASSERT_GT(n, 80);
    std::printf("dot centres: RMS %.3f px, worst %.3f px\n", std::sqrt(sum2 / n), worst);
    EXPECT_LE(std::sqrt(sum2 / n), 0.1);
    EXPECT_LE(worst, 0.3);
}

TEST(LaserColours, AreSavedAndReadBackAndABadLineIsNamed) {
    const std::string path = std::string(BUBBLES_ARTEFACTS) + "/laser-colours";
    LaserColours c;
    c.red = {1, 0.1f, 0.6f};
    c.green = {0.9f, 1, 0.05f};
    std::string error;
    ASSERT_TRUE(save_laser_colours(c, path, error)) << error;
    const auto back = load_laser_colours(path, error);
    ASSERT_TRUE(back) << error;
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(back->red[i], c.red[i], 1e-4);
        EXPECT_NEAR(back->green[i], c.green[i], 1e-4);
    }
    for (const char* bad : {"red 1 0.2\n", "blue 0 0 1\n", "green 0 0 0\n", "red 1 -1 0\n",
                            "red 1 0.2 0.1 extra\n"}) {
        std::ofstream(path) << "# fine\n\ngreen 0.2 1 0.3\n" << bad;
        error.clear();
        EXPECT_FALSE(load_laser_colours(path, error)) << bad;
        EXPECT_NE(error.find(path + ":4:"), std::string::npos) << error;
        EXPECT_EQ(error.find('\n'), std::string::npos) << error;
    }
    EXPECT_FALSE(load_laser_colours(path + "-none", error));
    EXPECT_NE(error.find(path + "-none"), std::string::npos) << error;
}

TEST(LaserColours, AMeasuredHueTellsTwoLasersThatTheDefaultsTakeForOne) {
    // A magenta laser and a yellow one: both nearer the default red than the default green.
    const TabletopSimulator magenta(dots_on_content("[1, 0.2, 0.9]"));
    const TabletopSimulator yellow(dots_on_content("[1, 0.85, 0.1]"));
    using C = LaserColour;
    EXPECT_EQ(colours_found(yellow).second, Names(3, "red"));
    // Measured as the dual pointer's first and second colours, they tell apart.
    LaserParams params;
    for (const auto& [sim, colour] : {std::pair{&magenta, C::red}, std::pair{&yellow, C::green}}) {
        ColourSampler sampler(colour, 20, 60);
        LaserDetector detector;
        bool done = false;
        for (int f = 0; f < 60 && !done; ++f) {
            auto dots = detector.find(sim->render(f / 30.0).camera);
            if (!dots.empty()) dots.resize(1); // one laser held on the table
            done = sampler.add(dots);
        }
        ASSERT_TRUE(done);
        ASSERT_TRUE(sampler.result()) << sampler.state();
        params.colours.of(colour) = *sampler.result();
    }
    std::printf("measured: magenta (%.2f, %.2f, %.2f), yellow (%.2f, %.2f, %.2f)\n",
                double(params.colours.red[0]), double(params.colours.red[1]),
                double(params.colours.red[2]), double(params.colours.green[0]),
                double(params.colours.green[1]), double(params.colours.green[2]));
    EXPECT_EQ(colours_found(magenta, params).second, Names(3, "red"));
    EXPECT_EQ(colours_found(yellow, params).second, Names(3, "green"));
    // Without a dot, a measurement gives up and says why.
    ColourSampler none(C::green, 5, 10);
    for (int f = 0; f < 10; ++f) none.add({});
    EXPECT_FALSE(none.result());
    EXPECT_NE(none.state().find("no single laser dot"), std::string::npos) << none.state();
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

// The laser samples of a sensing thread until its source has ended (or 30 s have passed).
std::vector<LaserSample> samples_until_ended(SensingThread& thread) {
    std::vector<LaserSample> samples;
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (!thread.status().ended && std::chrono::steady_clock::now() < end) {
        pollfd p{thread.notify_fd(), POLLIN, 0};
        if (poll(&p, 1, 50) != 1) continue;
        thread.take_mask();
        for (auto& s : thread.take_laser_samples()) samples.push_back(std::move(s));
    }
    for (auto& s : thread.take_laser_samples()) samples.push_back(std::move(s));
    return samples;
}

TEST(SensingThread, PlaysEveryFrameOfAFileInOrderAtItsRateHoweverSlowItIs) {
    // An image sequence said to run at 1000 frames a second, faster than frames are found,
    // tracked and scanned here: none is skipped, and each is timed by its place in the file.
    const std::string dir = std::string(BUBBLES_ARTEFACTS) + "/every-frame";
    const TabletopSimulator sim(scene("lasers.json"));
    std::filesystem::create_directories(dir);
    const int frames = 40;
    for (int f = 0; f < frames; ++f) {
        char name[32];
        std::snprintf(name, sizeof name, "/f%04d.png", f);
        ASSERT_TRUE(cv::imwrite(dir + name, sim.render(f / 30.0).camera));
    }
    SensingConfig config;
    config.source = dir + "/f%04d.png";
    config.rate = 1000;
    config.tracking.rate = 1000;
    SensingThread thread(config, [](const std::string&) {});
    const auto samples = samples_until_ended(thread);
    ASSERT_EQ(samples.size(), size_t(frames));
    for (size_t i = 0; i < samples.size(); ++i) {
        EXPECT_EQ(samples[i].frame, i + 1);
        EXPECT_NEAR(samples[i].frame_time, double(i) / 1000, 1e-9);
    }
    EXPECT_EQ(thread.status().laser_samples_dropped, 0u);
}

TEST(SensingThread, MeasuresALaserColourAndUsesItFromThenOn) {
    // A yellow dot, a dual pointer's second colour, held on the table: read as red at first,
    // measured as green, then read green, its colour trigger held.
    const std::string path = std::string(BUBBLES_ARTEFACTS) + "/yellow-laser.json";
    std::ofstream(path) << R"({"table": [640, 480], "lasers": [{"at": [320, 240],
        "colour": [1, 0.85, 0.1], "level": 3000, "spot": 1.5, "bloom": [4, 0.05]}]})";
    SensingConfig config;
    config.source = "sim:" + path;
    config.scan_surface = false;
    config.tracking.trigger = LaserTrigger::colour;
    SensingThread thread(config, [](const std::string&) {});
    const auto button_after = [&](double seconds) {
        std::optional<bool> button;
        const auto end =
            std::chrono::steady_clock::now() + std::chrono::milliseconds(int(seconds * 1000));
        while (std::chrono::steady_clock::now() < end) {
            pollfd p{thread.notify_fd(), POLLIN, 0};
            if (poll(&p, 1, 50) != 1) continue;
            for (const auto& s : thread.take_laser_samples())
                if (!s.tracks.empty()) button = s.tracks[0].button;
        }
        return button;
    };
    EXPECT_EQ(button_after(0.5), std::optional<bool>(false));
    thread.calibrate_laser_colour(LaserColour::green);
    EXPECT_NE(thread.status().laser_colour.find("green: "), std::string::npos);
    std::optional<LaserColourMeasurement> measured;
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (!measured && std::chrono::steady_clock::now() < end) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        thread.take_laser_samples();
        measured = thread.take_laser_colour();
    }
    ASSERT_TRUE(measured) << "no measurement in 10 s";
    ASSERT_TRUE(measured->direction) << measured->state;
    EXPECT_EQ(measured->colour, LaserColour::green);
    // Yellow: far more green than the default red's, little blue (the dot has been there all
    // along, so its halo is read against the level around it).
    EXPECT_GT((*measured->direction)[1], 0.6f);
    EXPECT_LT((*measured->direction)[2], 0.3f);
    EXPECT_TRUE(thread.status().laser_colour.empty());
    EXPECT_EQ(button_after(0.5), std::optional<bool>(true));
}

} // namespace
} // namespace bubbles::sensing
