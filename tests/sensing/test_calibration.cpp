// Gray-code calibration against the simulated camera's known homography, and the scanner
// working through it.
#include "sensing/calibration.hpp"
#include "sensing/surface_scanner.hpp"
#include "sensing/tabletop_sim.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <fstream>

namespace bubbles::sensing {
namespace {

SimScene perspective_scene() {
    std::string error;
    auto s = load_scene(std::string(BUBBLES_SCENES) + "/perspective.json", error);
    EXPECT_TRUE(s) << error;
    return s ? *s : SimScene{};
}

// The camera's pictures of every calibration pattern, on the table with nothing on it.
std::vector<cv::Mat> pictures_of_patterns(SimScene scene) {
    scene.objects.clear();
    const TabletopSimulator sim(scene);
    std::vector<cv::Mat> out;
    for (const cv::Mat1b& p : calibration_patterns({scene.table_width, scene.table_height}))
        out.push_back(sim.render(0, p).camera);
    return out;
}

TEST(Calibration, GrayCodeFindsTheCameraToTableHomographyWithinHalfAPixel) {
    const SimScene scene = perspective_scene();
    std::string error;
    const auto c = calibrate(pictures_of_patterns(scene), {640, 480}, error);
    ASSERT_TRUE(c) << error;
    EXPECT_GT(c->pairs, 640 * 480 / 3);
    // A flat table needs no per-pixel map.
    EXPECT_TRUE(c->table_to_camera.empty()) << c->off_plane << " pairs off the plane";
    // Against the truth: the simulator's table→camera homography, inverted.
    const cv::Matx33d truth = scene.table_to_camera.inv();
    double worst = 0, total = 0;
    int n = 0;
    for (int y = 60; y < 440; y += 20)
        for (int x = 60; x < 600; x += 20) {
            const cv::Vec3d t = truth * cv::Vec3d(x, y, 1),
                            f = c->camera_to_table * cv::Vec3d(x, y, 1);
            const double d = std::hypot(t[0] / t[2] - f[0] / f[2], t[1] / t[2] - f[1] / f[2]);
            worst = std::max(worst, d);
            total += d;
            ++n;
        }
    std::printf("calibration: %d pairs, residual %.3f px, error against the truth mean %.3f px, "
                "worst %.3f px\n",
                c->pairs, c->residual, total / n, worst);
    EXPECT_LE(total / n, 0.5);
    EXPECT_LE(worst, 1.0);
}

TEST(Calibration, TheScannerThroughTheCalibrationFindsTheObstaclesOnTheTable) {
    const SimScene scene = perspective_scene();
    std::string error;
    const auto c = calibrate(pictures_of_patterns(scene), {640, 480}, error);
    ASSERT_TRUE(c) << error;
    const SimFrame f = TabletopSimulator(scene).render(0);
    ScanParams p;
    p.period = scene.stripe_period;
    const cv::Mat1b mask = SurfaceScanner(p).scan(to_table(*c, f.camera));
    // Only the part of the table the camera sees counts.
    cv::Mat1b seen;
    cv::warpPerspective(cv::Mat1b(f.camera.size(), uchar(255)), seen, cv::Mat(c->camera_to_table),
                        {640, 480}, cv::INTER_NEAREST);
    cv::erode(seen, seen, cv::Mat(), {-1, -1}, 12);
    const cv::Mat1b both = (mask > 0) & (f.truth > 0) & seen,
                    either = ((mask > 0) | (f.truth > 0)) & seen;
    const double iou = double(cv::countNonZero(both)) / cv::countNonZero(either);
    std::printf("perspective scene through the calibration: IoU %.3f\n", iou);
    cv::imwrite(std::string(BUBBLES_ARTEFACTS) + "/sim-perspective-mask.png", mask);
    EXPECT_GE(iou, 0.85);
}

TEST(Calibration, IsSavedAndLoadedAndBadInputIsRefused) {
    Calibration c;
    c.camera = {640, 480};
    c.table = {1280, 720};
    c.camera_to_table = cv::Matx33d(2, 0.1, 3, 0, 1.5, 4, 0.0001, 0, 1);
    c.residual = 0.2;
    c.pairs = 1000;
    const std::string path = std::string(BUBBLES_ARTEFACTS) + "/calibration.json";
    std::string error;
    ASSERT_TRUE(save_calibration(c, path, error)) << error;
    const auto back = load_calibration(path, error);
    ASSERT_TRUE(back) << error;
    EXPECT_EQ(back->table, c.table);
    EXPECT_LT(cv::norm(cv::Mat(back->camera_to_table), cv::Mat(c.camera_to_table)), 1e-9);
    std::ofstream(path) << "{\"camera\": [640, 480]}";
    EXPECT_FALSE(load_calibration(path, error));
    EXPECT_NE(error.find("not a calibration"), std::string::npos) << error;
    EXPECT_FALSE(load_calibration("/nonexistent/calibration.json", error));
    EXPECT_FALSE(calibrate({cv::Mat1b(10, 10)}, {640, 480}, error));
    EXPECT_NE(error.find("pictures"), std::string::npos) << error;
    // Pictures of nothing (a camera that looks elsewhere) decode into nothing.
    const std::vector<cv::Mat> dark(calibration_patterns({640, 480}).size(),
                                    cv::Mat1b(480, 640, uchar(20)));
    EXPECT_FALSE(calibrate(dark, {640, 480}, error));
    EXPECT_NE(error.find("decoded"), std::string::npos) << error;
}

// A raised shelf: the projector's light lands 8 px further along there (its parallax), which
// no homography explains; the per-pixel map follows it.
TEST(Calibration, WhereTheTableIsNotPlanarThePerPixelMapFollowsIt) {
    std::string error;
    auto scene = load_scene(std::string(BUBBLES_SCENES) + "/shelf.json", error);
    ASSERT_TRUE(scene) << error;
    // The shelf is part of the table: it stays for the calibration.
    const TabletopSimulator sim(*scene);
    std::vector<cv::Mat> pictures;
    for (const cv::Mat1b& p : calibration_patterns({640, 480}))
        pictures.push_back(sim.render(0, p).camera);
    const auto c = calibrate(pictures, {640, 480}, error);
    ASSERT_TRUE(c) << error;
    ASSERT_FALSE(c->table_to_camera.empty())
        << "no map though " << c->off_plane << " pairs are off the plane";
    const auto camera_of = [&](double x, double y) {
        const cv::Vec3d h = scene->table_to_camera * cv::Vec3d(x, y, 1);
        return cv::Point2d(h[0] / h[2], h[1] / h[2]);
    };
    double on_shelf = 0, off_shelf = 0, homography_on_shelf = 0;
    int n_on = 0, n_off = 0;
    const cv::Matx33d to_camera = c->camera_to_table.inv();
    for (int y = 20; y < 460; y += 6)
        for (int x = 20; x < 620; x += 6) {
            const bool inside = x > 92 && x < 80 + 240 - 20 && y > 92 && y < 80 + 200 - 12;
            const bool near_edge =
                !inside && x > 60 && x < 80 + 240 + 30 && y > 60 && y < 80 + 200 + 20;
            if (near_edge) continue;
            // The table pixel (x, y) lights the surface at (x + 8, y) on the shelf.
            const cv::Point2d truth = camera_of(inside ? x + 8 : x, y);
            const cv::Vec2f m = c->table_to_camera(y, x);
            const double d = std::hypot(double(m[0]) - truth.x, double(m[1]) - truth.y);
            if (inside) {
                const cv::Vec3d h = to_camera * cv::Vec3d(x, y, 1);
                homography_on_shelf += std::hypot(h[0] / h[2] - truth.x, h[1] / h[2] - truth.y);
                on_shelf += d;
                ++n_on;
            } else {
                off_shelf += d;
                ++n_off;
            }
        }
    std::printf("shelf: %d pairs off the plane; map error on the shelf %.3f px (homography "
                "%.2f px), off it %.3f px\n",
                c->off_plane, on_shelf / n_on, homography_on_shelf / n_on, off_shelf / n_off);
    EXPECT_LE(on_shelf / n_on, 0.5);
    EXPECT_LE(off_shelf / n_off, 0.5);
    EXPECT_GT(homography_on_shelf / n_on, 5.0);
    // Saved and loaded with its map.
    const std::string path = std::string(BUBBLES_ARTEFACTS) + "/shelf-calibration.json";
    ASSERT_TRUE(save_calibration(*c, path, error)) << error;
    const auto back = load_calibration(path, error);
    ASSERT_TRUE(back) << error;
    ASSERT_EQ(back->table_to_camera.size(), c->table_to_camera.size());
    EXPECT_LT(cv::norm(back->table_to_camera, c->table_to_camera, cv::NORM_INF), 1e-3);
}

} // namespace
} // namespace bubbles::sensing
