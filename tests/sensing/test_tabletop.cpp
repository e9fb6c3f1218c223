// The simulated tabletop, and the surface scanner measured against its truth.
#include "sensing/surface_scanner.hpp"
#include "sensing/tabletop_sim.hpp"

#include "scene_support.hpp"
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <string>

namespace bubbles::sensing {
namespace {

using test::scene;
using test::scene_path;

double iou(const cv::Mat1b& a, const cv::Mat1b& b) {
    cv::Mat1b both = (a > 0) & (b > 0), either = (a > 0) | (b > 0);
    const double u = cv::countNonZero(either);
    return u > 0 ? cv::countNonZero(both) / u : 1.0;
}

// The scanner tuned to the scene's stripes, as its camera sees them (no perspective).
ScanParams tuned_to(const SimScene& s) {
    ScanParams p;
    p.period = s.stripe_period;
    p.orientation = s.stripe_orientation;
    return p;
}

void keep(const std::string& name, const cv::Mat& image) {
    cv::imwrite(std::string(BUBBLES_ARTEFACTS) + "/" + name + ".png", image);
}

TEST(TabletopSimulator, BadScenesAreRefusedSayingWhere) {
    std::string error;
    EXPECT_FALSE(parse_scene("[1, 2]", error));
    EXPECT_EQ(error, "a scene is a JSON object");
    EXPECT_FALSE(parse_scene(R"({"objects": [{"box": [1, 2, 3]}]})", error));
    EXPECT_NE(error.find("scene.objects[0].box"), std::string::npos) << error;
    EXPECT_FALSE(parse_scene(R"({"objects": [{"disc": [1, 2, 3], "albedo": 2}]})", error));
    EXPECT_NE(error.find("scene.objects[0].albedo"), std::string::npos) << error;
    EXPECT_FALSE(parse_scene(R"({"camera": {"homography": [[1, 0], [0, 1]]}})", error));
    EXPECT_NE(error.find("homography"), std::string::npos) << error;
    EXPECT_FALSE(load_scene("/nonexistent/scene.json", error));
    EXPECT_NE(error.find("/nonexistent/scene.json"), std::string::npos);
}

TEST(TabletopSimulator, TheTruthIsTheObjectsAndTheirShadows) {
    const TabletopSimulator sim(scene("clutter.json"));
    const SimFrame f = sim.render(0);
    ASSERT_EQ(f.camera.size(), cv::Size(640, 480));
    ASSERT_EQ(f.truth.size(), cv::Size(640, 480));
    EXPECT_EQ(f.truth(130, 140), 255); // the mug
    EXPECT_EQ(f.truth(20, 20), 0);     // free table
    // The hand's shadow, cast 16 px right and 12 px down of the hand, is in the truth and dark.
    EXPECT_EQ(f.truth(360, 560), 255);
    EXPECT_LT(f.camera(360, 560)[1], 40);
    EXPECT_GT(cv::mean(f.camera(cv::Rect(10, 10, 60, 40)))[1], 80); // lit table
    // The same time, the same frame.
    const SimFrame again = sim.render(0);
    EXPECT_EQ(cv::norm(f.camera, again.camera, cv::NORM_INF), 0);
    keep("sim-clutter-camera", f.camera);
    keep("sim-clutter-truth", f.truth);
}

TEST(TabletopSimulator, ObjectsMoveAppearAndVanishAndLaserDotsShow) {
    std::string error;
    auto s = parse_scene(R"({"objects": [{"box": [100, 100, 50, 50], "velocity": [100, 0],
                                          "appears": 1, "vanishes": 3}],
                             "lasers": [{"at": [300, 200], "velocity": [0, 50]}]})",
                         error);
    ASSERT_TRUE(s) << error;
    const TabletopSimulator sim(*s);
    EXPECT_EQ(cv::countNonZero(sim.render(0.5).truth), 0);
    const SimFrame moved = sim.render(2);
    EXPECT_EQ(moved.truth(120, 220), 255); // 100 px right after a second
    EXPECT_EQ(moved.truth(120, 120), 0);
    EXPECT_EQ(cv::countNonZero(sim.render(3.5).truth), 0);
    ASSERT_EQ(moved.lasers.size(), 1u);
    EXPECT_NEAR(moved.lasers[0].y(), 300, 1e-9);
    const cv::Vec3b dot = moved.camera(300, 300);
    EXPECT_GT(int(dot[2]), int(dot[1]) + 100) << "the laser dot is not red";
}

TEST(SurfaceScanner, FindsClutterDarkAndUnevenObjectsAndShadowsInASimulatedScene) {
    const TabletopSimulator sim(scene("clutter.json"));
    const SimFrame f = sim.render(0);
    ScanParams p = tuned_to(sim.scene());
    const cv::Mat1b mask = SurfaceScanner(p).scan(f.camera);
    keep("sim-clutter-mask", mask);
    const double score = iou(mask, f.truth);
    std::printf("clutter IoU %.3f\n", score);
    EXPECT_GE(score, 0.85);
}

TEST(SurfaceScanner, TheStripesPhaseFindsAFlatBookThatTheMagnitudeMisses) {
    const TabletopSimulator sim(scene("book.json"));
    const SimFrame f = sim.render(0);
    ScanParams p = tuned_to(sim.scene());
    const double without = iou(SurfaceScanner(p).scan(f.camera), f.truth);
    p.phase_threshold = 1.0;
    const cv::Mat1b mask = SurfaceScanner(p).scan(f.camera);
    keep("sim-book-mask", mask);
    const double with = iou(mask, f.truth);
    std::printf("book IoU %.3f without the phase, %.3f with it\n", without, with);
    EXPECT_GE(with, 0.8);
    EXPECT_LT(without, 0.6);
}

} // namespace
} // namespace bubbles::sensing
