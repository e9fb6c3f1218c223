// Laser tracking on simulated camera sequences at 640×480: saturated red and white content on
// the table, one and two pointers, pointers that cross, dropouts, blink and colour triggers;
// and scenes of dots as cameras see them (cores that saturate every channel, bloom, leakage
// into the other channels) on fast curving strokes, with a hand's tremor, blinks during fast
// motion and two dots crossing while one blinks. Scored against the simulator's truth
// (track_scoring.hpp), directly and through `bubbles-sense track`.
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
#include <map>
#include <sstream>

namespace bubbles::sensing {
namespace {

using test::scene;

// The frames of a scene through the detector and tracker, as the sensing thread has them.
std::vector<test::TrackRow> track_directly(const TabletopSimulator& sim, long frames,
                                           TrackerParams params = {}) {
    LaserDetector detector;
    LaserTracker tracker(params);
    std::vector<test::TrackRow> rows;
    for (long f = 0; f < frames; ++f) {
        const double t = double(f) / sim.scene().fps;
        for (const LaserTrack& k : tracker.update(detector.find(sim.render(t).camera), t))
            rows.push_back({f, k.id, k.at.x(), k.at.y(), k.button});
    }
    return rows;
}

// What a scene's tracks must reach: the project's first scenes (dots that saturate red alone,
// slow straight strokes) keep their first marks; the camera-like ones have stricter marks.
struct Marks {
    double tracked = 0.99, rms = 1.0, far = 0.005;
};
constexpr Marks first_marks{};
constexpr Marks camera_marks{0.995, 0.5, 0.005};

void expect_meets_the_marks(const test::TrackScore& s, size_t pointers, Marks marks = first_marks) {
    std::string problems;
    for (const auto& p : s.problems) problems += "\n  " + p;
    std::printf("tracking: %ld of %ld dot frames tracked (%.2f %%), RMS %.3f px, %ld of %ld rows "
                "far (%.2f %%), %ld of %ld presses and %ld releases decoded, %ld stray\n",
                s.dot_frames_tracked, s.dot_frames, 100 * s.tracked_share(), s.rms, s.far_rows,
                s.rows, 100 * s.far_share(), s.presses_ok, s.presses_expected, s.releases_ok,
                s.stray_presses);
    EXPECT_GT(s.dot_frames, 100);
    EXPECT_GE(s.tracked_share(), marks.tracked);
    EXPECT_LE(s.rms, marks.rms);
    EXPECT_LE(s.far_share(), marks.far);
    ASSERT_EQ(s.id_switches.size(), pointers);
    for (size_t i = 0; i < pointers; ++i) EXPECT_EQ(s.id_switches[i], 0) << "pointer " << i;
    EXPECT_EQ(s.presses_ok, s.presses_expected) << problems;
    EXPECT_EQ(s.releases_ok, s.presses_expected) << problems;
    EXPECT_EQ(s.stray_presses, 0) << problems;
}

// A scene's frames, how many the scene runs.
long frames_of(const TabletopSimulator& sim, double seconds) {
    return long(seconds * sim.scene().fps);
}

TEST(LaserTracking, OnePointerOverRedAndWhiteContentWithBlinksAndDropouts) {
    const TabletopSimulator sim(scene("laser-one.json"));
    const long frames = frames_of(sim, 6.6);
    expect_meets_the_marks(test::score_tracks(sim, frames, track_directly(sim, frames)), 1);
}

TEST(LaserTracking, TwoPointersThatCrossKeepTheirIdsAndTriggers) {
    const TabletopSimulator sim(scene("laser-two.json"));
    const long frames = frames_of(sim, 4.6);
    expect_meets_the_marks(test::score_tracks(sim, frames, track_directly(sim, frames)), 2);
}

// The camera-like scenes, each with how long it runs.
struct CameraScene {
    const char* name;
    double seconds;
    size_t pointers;
};
constexpr CameraScene fast_strokes{"laser-fast.json", 10, 1};
constexpr CameraScene stroke_blinks{"laser-stroke-blinks.json", 10, 1};
constexpr CameraScene crossing_blinks{"laser-cross-blinks.json", 12, 2};
constexpr CameraScene trembling_blinks{"laser-tremor.json", 10, 1};

void expect_scene_meets_the_marks(const CameraScene& c, TrackerParams params = {}) {
    const TabletopSimulator sim(scene(c.name));
    const long frames = frames_of(sim, c.seconds);
    expect_meets_the_marks(test::score_tracks(sim, frames, track_directly(sim, frames, params)),
                           c.pointers, camera_marks);
}

TEST(LaserTracking, FastCurvingStrokesUpTo1500PixelsASecondAreFollowed) {
    expect_scene_meets_the_marks(fast_strokes);
}

TEST(LaserTracking, BlinksDuringFastCurvingStrokesAreEachOnePressAndOneRelease) {
    expect_scene_meets_the_marks(stroke_blinks);
}

TEST(LaserTracking, TwoDotsThatCrossWhileOneBlinksKeepTheirIdsAndTriggers) {
    expect_scene_meets_the_marks(crossing_blinks);
}

// The frame where the scene's two pointers come closest: where they cross.
long crossing_frame(const TabletopSimulator& sim, long frames) {
    long best = 0;
    double nearest = 1e300;
    for (long f = 0; f < frames; ++f) {
        const auto truth = sim.pointers_at(double(f) / sim.scene().fps);
        if (truth.size() != 2) continue;
        const double d = (truth[0].at - truth[1].at).norm();
        if (d < nearest) nearest = d, best = f;
    }
    return best;
}

// The rows as a tracker would give them that swapped the ids of its two tracks (the two
// with the most rows) from frame `from` on.
std::vector<test::TrackRow> ids_swapped_from(std::vector<test::TrackRow> rows, long from) {
    std::map<int, long> count;
    for (const auto& r : rows) ++count[r.track];
    std::vector<std::pair<long, int>> most;
    for (const auto& [id, n] : count) most.push_back({n, id});
    if (most.size() < 2) return {};
    std::sort(most.rbegin(), most.rend());
    const int a = most[0].second, b = most[1].second;
    for (auto& r : rows)
        if (r.frame >= from) r.track = r.track == a ? b : r.track == b ? a : r.track;
    return rows;
}

// The score sees a swap where the dots meet, and one a few frames later as they part: the
// frames near the crossing are scored like any other, so a tracker that swaps there fails.
TEST(LaserTracking, TheScoreCountsIdsSwappedAtTheCrossingAndAsTheDotsPart) {
    for (const CameraScene& c : {CameraScene{"laser-two.json", 4.6, 2}, crossing_blinks}) {
        const TabletopSimulator sim(scene(c.name));
        const long frames = frames_of(sim, c.seconds);
        const auto rows = track_directly(sim, frames);
        const long crossing = crossing_frame(sim, frames);
        ASSERT_GT(crossing, 0) << c.name;
        const auto honest = test::score_tracks(sim, frames, rows);
        EXPECT_EQ(honest.id_switches, (std::vector<int>{0, 0})) << c.name;
        for (const long from : {crossing, crossing + 3}) {
            const auto swapped = ids_swapped_from(rows, from);
            ASSERT_FALSE(swapped.empty()) << c.name << ": two tracks";
            const auto s = test::score_tracks(sim, frames, swapped);
            ASSERT_EQ(s.id_switches.size(), 2u);
            EXPECT_GE(s.id_switches[0], 1) << c.name << ", swapped from frame " << from;
            EXPECT_GE(s.id_switches[1], 1) << c.name << ", swapped from frame " << from;
        }
    }
}

TEST(LaserTracking, ATremblingHandBlinksWithoutItsCoastRunningOff) {
    expect_scene_meets_the_marks(trembling_blinks);
}

// Why the tracker mixes two models: alone, a hand sweeping a curve (a constant acceleration
// free to change fast) follows the tremor of a hand held still and coasts off with it through
// a blink, and a gliding hand (constant velocity) coasts off the curve of a fast stroke.
TEST(LaserTracking, EachModelAloneCoastsOffWhereTheMixOfTwoHolds) {
    const auto far_share = [](const CameraScene& c, MotionModel model) {
        const TabletopSimulator sim(scene(c.name));
        const long frames = frames_of(sim, c.seconds);
        TrackerParams params;
        params.motion.model = model;
        const auto s = test::score_tracks(sim, frames, track_directly(sim, frames, params));
        std::printf("%s, model %d: %.2f %% of the rows far\n", c.name, int(model),
                    100 * s.far_share());
        return s.far_share();
    };
    EXPECT_GT(far_share(trembling_blinks, MotionModel::constant_acceleration), 0.03);
    EXPECT_GT(far_share(stroke_blinks, MotionModel::constant_velocity), 0.03);
    EXPECT_LE(far_share(trembling_blinks, MotionModel::interacting), 0.005);
    EXPECT_LE(far_share(stroke_blinks, MotionModel::interacting), 0.005);
}

// A dot on a fast curve blinks off for three frames: a straight coast runs tens of pixels
// off the curve (the 48 px), yet the dot that comes back is the same pointer, and its
// blink presses.
TEST(LaserTracking, ADotBackFromABlinkFarFromItsCoastRejoinsItsTrackAndPresses) {
    LaserTracker tracker;
    const double rate = 30, radius = 60, speed = 900; // px, px/s
    int id = 0;
    bool pressed = false;
    long frame_pressed = -1;
    for (long f = 0; f < 40; ++f) {
        const double a = speed / radius * double(f) / rate;
        const bool off = f >= 20 && f < 23;
        std::vector<LaserDot> dots;
        if (!off)
            dots.push_back({{320 + radius * std::cos(a), 240 + radius * std::sin(a)},
                            40,
                            LaserColour::red,
                            {}});
        const auto tracks = tracker.update(dots, double(f) / rate);
        ASSERT_LE(tracks.size(), 1u) << "frame " << f;
        if (tracks.empty()) continue;
        if (!id) id = tracks[0].id;
        EXPECT_EQ(tracks[0].id, id) << "frame " << f;
        if (tracks[0].button && !pressed) frame_pressed = f;
        pressed = pressed || tracks[0].button;
    }
    EXPECT_EQ(frame_pressed, 23) << "the blink's press";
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
    const auto rows = track_directly(sim, 120, params);
    // Tracked all along (a row a frame, the blinks included), never pressed.
    ASSERT_GT(rows.size(), 100u);
    for (const auto& r : rows) EXPECT_FALSE(r.button) << "a press at frame " << r.frame;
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

// Every frame of an image sequence is tracked in order, its frames 1/rate apart, however long
// the tracking takes: the camera-like scenes as files meet their marks at 15, 30 and 60 frames
// a second, with the very same tracks.
TEST(BubblesSenseTrack, EveryFrameOfAnImageSequenceIsTrackedTheSameAtAnyRate) {
    const char* tool = std::getenv("BUBBLES_SENSE");
    ASSERT_TRUE(tool);
    for (const CameraScene& c : {fast_strokes, stroke_blinks, crossing_blinks, trembling_blinks}) {
        SCOPED_TRACE(c.name);
        const TabletopSimulator sim(scene(c.name));
        const long frames = frames_of(sim, c.seconds);
        const std::string dir = std::string(BUBBLES_ARTEFACTS) + "/track-" + c.name;
        ASSERT_EQ(run(std::string(tool) + " simulate --scene " + test::scene_path(c.name) +
                      " --frames " + std::to_string(frames) + " --out " + dir + " > /dev/null"),
                  0);
        std::vector<test::TrackRow> first;
        for (int rate : {15, 30, 60}) {
            const std::string csv = dir + "-" + std::to_string(rate) + ".csv";
            ASSERT_EQ(run(std::string(tool) + " track --input " + dir + "/camera_%04d.png --rate " +
                          std::to_string(rate) + " --out " + csv + " > " + csv + ".out"),
                      0);
            std::ifstream said(csv + ".out");
            std::string line;
            std::getline(said, line);
            EXPECT_NE(line.find(": " + std::to_string(frames) + " frames,"), std::string::npos)
                << line;
            std::string header;
            const auto rows = read_csv(csv, header);
            std::printf("--rate %d: ", rate);
            expect_meets_the_marks(test::score_tracks(sim, frames, rows), c.pointers, camera_marks);
            if (first.empty()) first = rows;
            ASSERT_EQ(rows.size(), first.size()) << "--rate " << rate;
            for (size_t i = 0; i < rows.size(); ++i) {
                EXPECT_EQ(rows[i].frame, first[i].frame);
                EXPECT_NEAR(rows[i].x, first[i].x, 1e-3);
                EXPECT_NEAR(rows[i].y, first[i].y, 1e-3);
                EXPECT_EQ(rows[i].button, first[i].button);
            }
        }
    }
}

TEST(BubblesSenseTrack, BadInputIsOneLineAndExitTwo) {
    const char* tool = std::getenv("BUBBLES_SENSE");
    ASSERT_TRUE(tool);
    const std::string err = std::string(BUBBLES_ARTEFACTS) + "/track-bad.txt";
    const std::string colours = std::string(BUBBLES_ARTEFACTS) + "/bad-laser-colours";
    std::ofstream(colours) << "# a comment\nred 1 0.2 0.1\ngreen 0.2 one 0.3\n";
    const std::vector<std::string> bad = {
        "track --input /no/such/file.png --out /dev/null",
        "track --input sim:" + test::scene_path("laser-one.json") + " --rate zero --out /dev/null",
        "track --out /dev/null", "track --input x --out /dev/null --colour mauve",
        "track --input sim:" + test::scene_path("laser-one.json") + " --colours " + colours +
            " --out /dev/null"};
    for (const std::string& args : bad) {
        EXPECT_EQ(run(std::string(tool) + " " + args + " 2> " + err), 2) << args;
        std::ifstream in(err);
        std::stringstream text;
        text << in.rdbuf();
        const std::string said = text.str();
        EXPECT_EQ(std::count(said.begin(), said.end(), '\n'), 1) << said;
        if (args.find("--colours") != std::string::npos) {
            EXPECT_NE(said.find(colours + ":3:"), std::string::npos) << said;
        }
    }
}

} // namespace
} // namespace bubbles::sensing
