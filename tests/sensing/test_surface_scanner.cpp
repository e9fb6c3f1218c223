// The surface scanner on camera images made for the purpose: the projected stripes on free
// surface, distorted on clutter, faint in a shadow, with sensor noise and lens blur.
#include "sensing/calibration.hpp"
#include "sensing/surface_scanner.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sys/wait.h>

using namespace bubbles::sensing;

namespace {

// Stripes of the given period along x, with clutter (the stripes bent into another angle
// and period, as on an uneven object) and a shadow (the pattern almost gone).
struct Scene {
    cv::Mat1f image;
    cv::Rect clutter{60, 60, 80, 80}, shadow{200, 120, 90, 80};
};

Scene make_scene(double period) {
    Scene s;
    s.image.create(240, 320);
    for (int y = 0; y < s.image.rows; ++y)
        for (int x = 0; x < s.image.cols; ++x) {
            double v = 0.5 + 0.35 * std::cos(2 * CV_PI * x / period);
            if (s.clutter.contains({x, y}))
                v = 0.5 + 0.35 * std::cos(2 * CV_PI * (x + y) / (0.6 * period * std::sqrt(2.0)));
            if (s.shadow.contains({x, y})) v = 0.08 + 0.02 * std::cos(2 * CV_PI * x / period);
            s.image(y, x) = static_cast<float>(v);
        }
    cv::GaussianBlur(s.image, s.image, {5, 5}, 0.8);
    cv::Mat1f noise(s.image.size());
    cv::RNG rng(5);
    rng.fill(noise, cv::RNG::NORMAL, 0, 0.02);
    s.image += noise;
    return s;
}

double blocked_fraction(const cv::Mat1b& mask, const cv::Rect& r) {
    return cv::countNonZero(mask(r)) / double(r.area());
}

} // namespace

TEST(SurfaceScanner, StripesAreAdmissibleClutterAndShadowAreNot) {
    const Scene s = make_scene(8);
    const SurfaceScanner scanner({8, 0});
    cv::Mat1b mask = scanner.scan(s.image);
    ASSERT_EQ(mask.size(), s.image.size());
    const auto inner = [](cv::Rect r) {
        return cv::Rect(r.x + 10, r.y + 10, r.width - 20, r.height - 20);
    };
    EXPECT_GT(blocked_fraction(mask, inner(s.clutter)), 0.95);
    EXPECT_GT(blocked_fraction(mask, inner(s.shadow)), 0.95);
    // Free surface, away from both by more than the filter's reach.
    cv::Mat1b free_area(mask.size(), uchar(255));
    for (cv::Rect r : {s.clutter, s.shadow})
        free_area(cv::Rect(r.x - 16, r.y - 16, r.width + 32, r.height + 32) &
                  cv::Rect(0, 0, mask.cols, mask.rows))
            .setTo(0);
    cv::Mat1b wrongly;
    cv::bitwise_and(mask, free_area, wrongly);
    EXPECT_LT(cv::countNonZero(wrongly) / double(cv::countNonZero(free_area)), 0.02);
}

TEST(SurfaceScanner, TheFilterIsTunedToThePeriodAndOrientation) {
    const Scene s = make_scene(8);
    // Tuned to stripes that are not there, it sees no free surface in the stripes' region.
    const cv::Rect free_patch(20, 170, 60, 50);
    const double tuned = cv::mean(SurfaceScanner({8, 0}).response(s.image)(free_patch))[0];
    EXPECT_GT(tuned, 0.8);
    cv::Mat rotated;
    cv::rotate(s.image, rotated, cv::ROTATE_90_CLOCKWISE);
    // Turned by 90°, the same stripes answer the filter turned with them.
    const cv::Mat1f turned = SurfaceScanner({8, 90}).response(rotated);
    const cv::Rect turned_patch(240 - 170 - 50, 20, 50, 60);
    EXPECT_GT(cv::mean(turned(turned_patch))[0], 0.8);
    // Eroding the admissible area grows the obstacles.
    const double plain = cv::countNonZero(SurfaceScanner({8, 0, 0.6, 0.4, 0}).scan(s.image));
    const double eroded = cv::countNonZero(SurfaceScanner({8, 0, 0.6, 0.4, 4}).scan(s.image));
    EXPECT_GT(eroded, plain * 1.05);
}

TEST(SurfaceScanner, TheStripesPhaseFindsAFlatRaisedObject) {
    // A book: flat, so its stripes are as strong as the table's, but raised, so they fall a
    // quarter period further along (the projector sees it nearer than the table).
    Scene s = make_scene(8);
    const cv::Rect book(120, 150, 70, 60);
    for (int y = book.y; y < book.y + book.height; ++y)
        for (int x = book.x; x < book.x + book.width; ++x)
            s.image(y, x) = static_cast<float>(0.5 + 0.35 * std::cos(2 * CV_PI * (x + 2) / 8));
    const auto inner = [](cv::Rect r) {
        return cv::Rect(r.x + 10, r.y + 10, r.width - 20, r.height - 20);
    };
    // By magnitude alone (the paper's filter) the book is free surface.
    const cv::Mat1b plain = SurfaceScanner({8, 0}).scan(s.image);
    EXPECT_LT(blocked_fraction(plain, inner(book)), 0.05);
    // With the phase it is not.
    ScanParams with_phase{8, 0};
    with_phase.phase_threshold = 0.8;
    const cv::Mat1b mask = SurfaceScanner(with_phase).scan(s.image);
    EXPECT_GT(blocked_fraction(mask, inner(book)), 0.95);
    const cv::Mat1f shift = SurfaceScanner(with_phase).phase_shift(s.image);
    EXPECT_NEAR(cv::mean(shift(inner(book)))[0], CV_PI / 2, 0.2);
    // Free surface stays free.
    const cv::Rect free_patch(20, 170, 60, 50);
    EXPECT_LT(blocked_fraction(mask, free_patch), 0.02);
    EXPECT_LT(cv::mean(shift(free_patch))[0], 0.2);
}

TEST(SurfaceScanner, AnEmptyOrUniformImageGivesNoNonsense) {
    const SurfaceScanner scanner;
    EXPECT_TRUE(scanner.scan(cv::Mat1b()).empty());
    const cv::Mat1b dark(100, 100, uchar(0));
    const cv::Mat1b mask = scanner.scan(dark);
    ASSERT_EQ(mask.size(), dark.size());
    // No stripes anywhere: nothing is known to be admissible.
    const cv::Mat1f r = scanner.response(dark);
    double lo = 0, hi = 0;
    cv::minMaxLoc(r, &lo, &hi);
    EXPECT_TRUE(std::isfinite(lo) && std::isfinite(hi));
}

namespace {

struct SenseRun {
    int status = -1;
    std::string err;
};

// bubbles-sense with the arguments; its exit status and what it said on stderr.
SenseRun sense(const std::string& args) {
    const char* tool = std::getenv("BUBBLES_SENSE");
    const std::string err_file = std::filesystem::temp_directory_path() / "bubbles-sense.err";
    const std::string command =
        std::string(tool ? tool : "bubbles-sense") + " " + args + " 2>" + err_file + " >/dev/null";
    SenseRun r;
    const int raw = std::system(command.c_str());
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    std::ifstream in(err_file);
    std::getline(in, r.err, '\0');
    return r;
}

} // namespace

TEST(BubblesSense, ScanWritesTheMaskAndTheDebugPictures) {
    const auto dir = std::filesystem::temp_directory_path() / "bubbles-sense-test";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const Scene s = make_scene(8);
    cv::Mat1b camera;
    s.image.convertTo(camera, CV_8U, 255);
    const std::string input = (dir / "camera.png").string(), out = (dir / "mask.png").string();
    ASSERT_TRUE(cv::imwrite(input, camera));
    const SenseRun ok = sense("scan --input " + input + " --period 8 --orientation 0 --out " + out +
                              " --debug-dir " + (dir / "debug").string());
    ASSERT_EQ(ok.status, 0) << ok.err;
    const cv::Mat mask = cv::imread(out, cv::IMREAD_GRAYSCALE);
    ASSERT_EQ(mask.size(), camera.size());
    EXPECT_GT(cv::countNonZero(mask(s.shadow)) / double(s.shadow.area()), 0.9);
    EXPECT_TRUE(std::filesystem::exists(dir / "debug/response.png"));
    EXPECT_TRUE(std::filesystem::exists(dir / "debug/mask.png"));

    // Bad input: one line and exit status 2.
    for (const std::string& args :
         {std::string("scan --input /nonexistent.png --period 8 --orientation 0 --out ") + out,
          "scan --input " + input + " --period one --orientation 0 --out " + out,
          "scan --input " + input + " --period 8 --out " + out,
          "scan --input " + input + " --period 8 --orientation 0 --out " + out + " --pariod 3",
          "scan --input " + input + " --period 8 --orientation 0 --out " + out + " --phase 9",
          std::string("frobnicate"), std::string("")}) {
        const SenseRun bad = sense(args);
        EXPECT_EQ(bad.status, 2) << args;
        EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << args << ": " << bad.err;
    }
    const std::string not_an_image = (dir / "text.png").string();
    std::ofstream(not_an_image) << "not a picture";
    EXPECT_EQ(
        sense("scan --input " + not_an_image + " --period 8 --orientation 0 --out " + out).status,
        2);
    std::filesystem::remove_all(dir);
}

namespace bubbles::sensing {
namespace {

TEST(BubblesSense, SimulatesScansAndCalibratesFromAScene) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "bubbles-sense-sim";
    std::filesystem::remove_all(dir);
    const std::string scenes = BUBBLES_SCENES;
    const SenseRun sim =
        sense("simulate --scene " + scenes + "/clutter.json --out " + dir.string() + " --frames 2");
    ASSERT_EQ(sim.status, 0) << sim.err;
    EXPECT_EQ(cv::imread((dir / "camera_0001.png").string()).size(), cv::Size(640, 480));
    const cv::Mat truth = cv::imread((dir / "truth_0000.png").string(), cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(truth.empty());
    EXPECT_GT(cv::countNonZero(truth), 1000);
    EXPECT_TRUE(std::filesystem::exists(dir / "truth.json"));

    const std::string mask = (dir / "mask.png").string();
    ASSERT_EQ(sense("scan --input sim:" + scenes +
                    "/clutter.json --period 8 --orientation 0 "
                    "--out " +
                    mask)
                  .status,
              0);
    EXPECT_EQ(cv::imread(mask, cv::IMREAD_GRAYSCALE).size(), cv::Size(640, 480));

    const std::string calibration = (dir / "calibration.json").string();
    const SenseRun cal = sense("calibrate --input sim:" + scenes +
                               "/perspective.json --table "
                               "640x480 --out " +
                               calibration);
    ASSERT_EQ(cal.status, 0) << cal.err;
    std::string error;
    EXPECT_TRUE(load_calibration(calibration, error)) << error;
    // Scanned through it: the mask is in table coordinates, the dark mug where it lies.
    const SenseRun through =
        sense("scan --input sim:" + scenes + "/perspective.json --calibration " + calibration +
              " --out " + mask);
    ASSERT_EQ(through.status, 0) << through.err;
    const cv::Mat table_mask = cv::imread(mask, cv::IMREAD_GRAYSCALE);
    ASSERT_EQ(table_mask.size(), cv::Size(640, 480));
    EXPECT_EQ(table_mask.at<uchar>(140, 160), 255);
    EXPECT_EQ(sense("scan --input sim:" + scenes + "/perspective.json --out " + mask).status, 2);
    ASSERT_EQ(sense("patterns --table 64x48 --out " + (dir / "patterns").string()).status, 0);
    EXPECT_TRUE(std::filesystem::exists(dir / "patterns/pattern_25.png"));
    // The patterns' pictures are missing from an empty folder: one line, status 2.
    const SenseRun missing =
        sense("calibrate --input " + dir.string() + " --table 64x48 --out " + calibration);
    EXPECT_EQ(missing.status, 2);
    EXPECT_NE(missing.err.find("picture_00.png"), std::string::npos) << missing.err;
    for (const std::string& args :
         {"simulate --scene /nonexistent.json --out " + dir.string(),
          "simulate --scene " + scenes + "/clutter.json --out " + dir.string() + " --frames 0",
          "calibrate --input sim:" + scenes + "/perspective.json --table 640by480 --out x.json"}) {
        const SenseRun bad = sense(args);
        EXPECT_EQ(bad.status, 2) << args;
        EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << args << ": " << bad.err;
    }
    std::filesystem::remove_all(dir);
}

} // namespace
} // namespace bubbles::sensing
