// Laser tracking on simulated camera sequences at 640×480: saturated red and white content on
// the table, one and two pointers, pointers that cross, dropouts, blink and colour triggers.
// Scored against the simulator's truth (track_scoring.hpp), directly and through
// `bubbles-sense track`.
#include "sensing/assignment.hpp"
#include "sensing/laser_detector.hpp"
#include "sensing/laser_tracker.hpp"
#include "sensing/tabletop_sim.hpp"
#include "track_scoring.hpp"

#include "scene_support.hpp"
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace bubbles::sensing {
namespace {

using test::scene;

std::vector<test::TrackRow> track_directly(const TabletopSimulator& sim, long frames,
                                           TrackerParams params = {}) {
    LaserTracker tracker(params);
    std::vector<test::TrackRow> rows;
    for (long f = 0; f < frames; ++f) {
        const double t = double(f) / sim.scene().fps;
        for (const LaserTrack& k : tracker.update(find_laser_dots(sim.render(t).camera), t))
            rows.push_back({f, k.id, k.at.x(), k.at.y(), k.button});
    }
    return rows;
}

void expect_meets_the_marks(const test::TrackScore& s, size_t pointers) {
    std::string problems;
    for (const auto& p : s.problems) problems += "\n  " + p;
    std::printf("tracking: %ld of %ld dot frames tracked (%.2f %%), RMS %.3f px, %ld of %ld rows "
                "far (%.2f %%), %ld of %ld presses and %ld releases decoded, %ld stray\n",
                s.dot_frames_tracked, s.dot_frames, 100 * s.tracked_share(), s.rms, s.far_rows,
                s.rows, 100 * s.far_share(), s.presses_ok, s.presses_expected, s.releases_ok,
                s.stray_presses);
    EXPECT_GT(s.dot_frames, 100);
    EXPECT_GE(s.tracked_share(), 0.99);
    EXPECT_LE(s.rms, 1.0);
    EXPECT_LE(s.far_share(), 0.005);
    ASSERT_EQ(s.id_switches.size(), pointers);
    for (size_t i = 0; i < pointers; ++i) EXPECT_LE(s.id_switches[i], 1) << "pointer " << i;
    EXPECT_GT(s.presses_expected, 0);
    EXPECT_EQ(s.presses_ok, s.presses_expected) << problems;
    EXPECT_EQ(s.releases_ok, s.presses_expected) << problems;
    EXPECT_EQ(s.stray_presses, 0) << problems;
}

TEST(LaserTracking, OnePointerOverRedAndWhiteContentWithBlinksAndDropouts) {
    const TabletopSimulator sim(scene("laser-one.json"));
    const long frames = long(6.6 * sim.scene().fps);
    expect_meets_the_marks(test::score_tracks(sim, frames, track_directly(sim, frames)), 1);
}

TEST(LaserTracking, TwoPointersThatCrossKeepTheirIdsAndTriggers) {
    const TabletopSimulator sim(scene("laser-two.json"));
    const long frames = long(4.6 * sim.scene().fps);
    expect_meets_the_marks(test::score_tracks(sim, frames, track_directly(sim, frames)), 2);
}

TEST(LaserTracking, RedContentIsNoDot) {
    // Without pointers, the saturated red widgets and boxes of both scenes give no track.
    for (const char* name : {"laser-one.json", "laser-two.json"}) {
        SimScene s = scene(name);
        s.lasers.clear();
        const TabletopSimulator sim(s);
        LaserTracker tracker;
        size_t dots = 0, tracks = 0;
        for (int f = 0; f < 30; ++f) {
            const auto found = find_laser_dots(sim.render(f / 30.0).camera);
            dots += found.size();
            tracks += tracker.update(found, f / 30.0).size();
        }
        EXPECT_EQ(dots, 0u) << name;
        EXPECT_EQ(tracks, 0u) << name;
    }
}

TEST(LaserTracking, ASingleLostFrameIsNeverAPress) {
    // A pointer that loses its dot for one frame in every four, its trigger never held.
    SimScene s = scene("laser-one.json");
    s.lasers[0].presses.clear();
    s.lasers[0].dropouts.clear();
    for (int f = 3; f < 180; f += 4) s.lasers[0].dropouts.push_back({f / 30.0, (f + 0.5) / 30.0});
    const TabletopSimulator sim(s);
    const auto rows = track_directly(sim, 180);
    ASSERT_GT(rows.size(), 150u);
    for (const auto& r : rows) EXPECT_FALSE(r.button) << "a press at frame " << r.frame;
}

TEST(LaserTracking, TheColourTriggerAloneIgnoresBlinks) {
    // With the colour trigger chosen, a blinking dot is a pointer without a button.
    const TabletopSimulator sim(scene("laser-one.json"));
    TrackerParams params;
    params.trigger = LaserTrigger::colour;
    for (const auto& r : track_directly(sim, 120, params)) EXPECT_FALSE(r.button);
}

TEST(LaserTracking, SmoothingIsOffByDefaultAndStillsATremblingCursor) {
    // A still pointer with its dot jittered by a pixel: the One Euro filter holds it steadier.
    TrackerParams smooth;
    smooth.smoothing = true;
    LaserTracker plain, filtered(smooth);
    EXPECT_FALSE(TrackerParams{}.smoothing);
    cv::RNG rng(7);
    double spread_plain = 0, spread_filtered = 0;
    for (int f = 0; f < 120; ++f) {
        const LaserDot dot{
            {300 + rng.gaussian(1.0), 200 + rng.gaussian(1.0)}, 10, LaserColour::red};
        const auto a = plain.update({dot}, f / 30.0), b = filtered.update({dot}, f / 30.0);
        if (f < 30 || a.empty() || b.empty()) continue;
        spread_plain += (a[0].at - warp::Vec2(300, 200)).squaredNorm();
        spread_filtered += (b[0].at - warp::Vec2(300, 200)).squaredNorm();
    }
    EXPECT_GT(spread_plain, 0);
    EXPECT_LT(spread_filtered, spread_plain * 0.5);
}

TEST(Assignment, IsOptimalAndRespectsForbiddenPairs) {
    const double no = 1e18;
    // Greedy would give row 0 column 0 (cost 1) and row 1 column 1 (cost 10); optimal is 2+2.
    EXPECT_EQ(assign_min_cost({{1, 2}, {2, 10}}, no), (std::vector<int>{1, 0}));
    EXPECT_EQ(assign_min_cost({{1, no}, {no, no}}, no), (std::vector<int>{0, -1}));
    EXPECT_EQ(assign_min_cost({{5, 1, 9}}, no), (std::vector<int>{1}));
    EXPECT_EQ(assign_min_cost({{3}, {1}, {2}}, no), (std::vector<int>{-1, 0, -1}));
    EXPECT_TRUE(assign_min_cost({}, no).empty());
}

std::vector<test::TrackRow> read_csv(const std::string& path, std::string& header) {
    std::ifstream in(path);
    std::getline(in, header);
    std::vector<test::TrackRow> rows;
    std::string line;
    while (std::getline(in, line)) {
        test::TrackRow r;
        int button = 0;
        if (std::sscanf(line.c_str(), "%ld,%d,%lf,%lf,%d", &r.frame, &r.track, &r.x, &r.y,
                        &button) == 5) {
            r.button = button != 0;
            rows.push_back(r);
        }
    }
    return rows;
}

int run(const std::string& command) {
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(BubblesSenseTrack, MeetsTheMarksOnASimulatedSceneAndOnItsFramesAsFiles) {
    const char* tool = std::getenv("BUBBLES_SENSE");
    ASSERT_TRUE(tool);
    const std::string dir = std::string(BUBBLES_ARTEFACTS) + "/track-two";
    const std::string scene_path = std::string(BUBBLES_SCENES) + "/laser-two.json";
    const TabletopSimulator sim(scene("laser-two.json"));
    const long frames = 138;
    // Straight from the simulator.
    ASSERT_EQ(run(std::string(tool) + " track --input sim:" + scene_path + " --frames " +
                  std::to_string(frames) + " --out " + dir + "-sim.csv > /dev/null"),
              0);
    std::string header;
    expect_meets_the_marks(test::score_tracks(sim, frames, read_csv(dir + "-sim.csv", header)), 2);
    EXPECT_EQ(header, "frame,track,x,y,button");
    // The same frames as an image sequence, played at the scene's rate.
    ASSERT_EQ(run(std::string(tool) + " simulate --scene " + scene_path + " --frames " +
                  std::to_string(frames) + " --out " + dir + " > /dev/null"),
              0);
    ASSERT_EQ(run(std::string(tool) + " track --input " + dir +
                  "/camera_%04d.png --rate 30 --out " + dir + "-files.csv > /dev/null"),
              0);
    expect_meets_the_marks(test::score_tracks(sim, frames, read_csv(dir + "-files.csv", header)),
                           2);
}

TEST(BubblesSenseTrack, BadInputIsOneLineAndExitTwo) {
    const char* tool = std::getenv("BUBBLES_SENSE");
    ASSERT_TRUE(tool);
    const std::string err = std::string(BUBBLES_ARTEFACTS) + "/track-bad.txt";
    const std::vector<std::string> bad = {"track --input /no/such/file.png --out /dev/null",
                                          "track --input sim:" + std::string(BUBBLES_SCENES) +
                                              "/laser-one.json --rate zero --out /dev/null",
                                          "track --out /dev/null",
                                          "track --input x --out /dev/null --colour mauve"};
    for (const std::string& args : bad) {
        EXPECT_EQ(run(std::string(tool) + " " + args + " 2> " + err), 2) << args;
        std::ifstream in(err);
        std::stringstream text;
        text << in.rdbuf();
        const std::string said = text.str();
        EXPECT_EQ(std::count(said.begin(), said.end(), '\n'), 1) << said;
    }
}

} // namespace
} // namespace bubbles::sensing
