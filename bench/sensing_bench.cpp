// sensing-bench SCENE.json [--lasers SCENE.json] [--json]: the surface scanner on 640x480
// frames of a simulated table on one core (frames a second, with and without the phase), the
// sensing thread's latency from a frame's arrival to its mask being collision geometry in the
// layout engine (the consumer waits on the thread's eventfd as the compositor's event loop
// does), and with --lasers, laser tracking per frame (finding the dots, and the tracker) on
// that scene's frames. The latency to an injected pointer event is the compositor's:
// scripts/bench-lasers measures it.
#include "compositor/layout/layout_engine.hpp"
#include "sensing/laser_detector.hpp"
#include "sensing/laser_tracker.hpp"
#include "sensing/sensing_thread.hpp"
#include "sensing/surface_scanner.hpp"
#include "sensing/tabletop_sim.hpp"

#include <opencv2/core/utility.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <optional>
#include <poll.h>
#include <string>
#include <vector>

using namespace bubbles;
using Clock = std::chrono::steady_clock;

namespace {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[v.size() / 2];
}
double p95(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[std::min(v.size() - 1, v.size() * 95 / 100)];
}

std::vector<double> scan_times(const sensing::SurfaceScanner& scanner, const cv::Mat& frame,
                               int runs) {
    std::vector<double> ms;
    for (int i = 0; i < runs; ++i) {
        const auto t0 = Clock::now();
        const cv::Mat1b mask = scanner.scan(frame);
        ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        if (mask.empty()) std::exit(1);
    }
    return ms;
}

struct TrackingTimes {
    std::vector<double> find_ms, track_ms, total_ms;
    size_t frames = 0, rows = 0;
};

// Every frame of the scene's first 4.5 s, rendered first: only finding and tracking is timed.
TrackingTimes tracking_times(const sensing::SimScene& scene) {
    const sensing::TabletopSimulator sim(scene);
    std::vector<cv::Mat> frames;
    for (int f = 0; f < int(4.5 * scene.fps); ++f)
        frames.push_back(sim.render(f / scene.fps).camera);
    TrackingTimes out;
    for (int pass = 0; pass < 3; ++pass) {
        sensing::LaserTracker tracker;
        sensing::LaserDetector detector;
        for (size_t f = 0; f < frames.size(); ++f) {
            const auto t0 = Clock::now();
            const auto dots = detector.find(frames[f]);
            const auto t1 = Clock::now();
            const auto tracks = tracker.update(dots, double(f) / scene.fps);
            const auto t2 = Clock::now();
            out.find_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
            out.track_ms.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
            out.total_ms.push_back(std::chrono::duration<double, std::milli>(t2 - t0).count());
            ++out.frames;
            out.rows += tracks.size();
        }
    }
    return out;
}

} // namespace

int main(int argc, char** argv) {
    std::string scene_path, laser_scene_path;
    bool json = false;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--json") == 0)
            json = true;
        else if (std::strcmp(argv[i], "--lasers") == 0 && i + 1 < argc)
            laser_scene_path = argv[++i];
        else
            scene_path = argv[i];
    }
    std::string error;
    const auto scene = sensing::load_scene(scene_path, error);
    if (!scene) {
        std::fprintf(stderr, "sensing-bench: %s\n", error.c_str());
        return 2;
    }
    // One core, as the paper's budget and the compositor's other threads leave it.
    cv::setNumThreads(1);
    const sensing::TabletopSimulator sim(*scene);
    const cv::Mat frame = sim.render(0).camera;
    sensing::ScanParams params;
    params.period = scene->stripe_period;
    params.orientation = scene->stripe_orientation;
    const auto plain = scan_times(sensing::SurfaceScanner(params), frame, 200);
    params.phase_threshold = 1.0;
    const auto phased = scan_times(sensing::SurfaceScanner(params), frame, 100);

    // The thread, fed at the scene's frame rate as a camera would feed it; the latency ends
    // when the layout engine holds the mask's collision geometry.
    sensing::SensingConfig config;
    config.source = "sim:" + scene_path;
    config.realtime = true;
    config.scan.period = scene->stripe_period;
    config.scan.orientation = scene->stripe_orientation;
    layout::LayoutEngine engine;
    engine.set_table(warp::Rect::from_size(scene->table_width, scene->table_height));
    std::vector<double> latency, handoff, scan_in_thread, geometry;
    {
        sensing::SensingThread thread(config, [](const std::string&) {});
        pollfd p{thread.notify_fd(), POLLIN, 0};
        while (latency.size() < 60 && poll(&p, 1, 5000) == 1) {
            const auto update = thread.take_mask();
            if (!update) continue;
            const auto taken = Clock::now();
            sensing::ObstacleMask mask{
                update->mask, warp::Rect::from_size(scene->table_width, scene->table_height)};
            const auto g0 = Clock::now();
            engine.set_obstacles(std::make_shared<layout::ObstacleField>(mask, 8));
            geometry.push_back(
                std::chrono::duration<double, std::milli>(Clock::now() - g0).count());
            scan_in_thread.push_back(update->scan_ms);
            latency.push_back(
                std::chrono::duration<double, std::milli>(Clock::now() - update->arrived).count());
            handoff.push_back(
                std::chrono::duration<double, std::milli>(taken - update->arrived).count() -
                update->scan_ms);
        }
    }
    std::optional<TrackingTimes> tracking;
    if (!laser_scene_path.empty()) {
        const auto laser_scene = sensing::load_scene(laser_scene_path, error);
        if (!laser_scene) {
            std::fprintf(stderr, "sensing-bench: %s\n", error.c_str());
            return 2;
        }
        tracking = tracking_times(*laser_scene);
    }
    if (json) {
        if (tracking)
            std::printf("{\"tracking\":{\"frames\":%zu,\"rows\":%zu,\"find_median_ms\":%.3f,"
                        "\"track_median_ms\":%.4f,\"total_median_ms\":%.3f,"
                        "\"total_p95_ms\":%.3f}}\n",
                        tracking->frames, tracking->rows, median(tracking->find_ms),
                        median(tracking->track_ms), median(tracking->total_ms),
                        p95(tracking->total_ms));
        std::printf("{\"frame\":[%d,%d],\"scan_median_ms\":%.3f,\"scan_fps\":%.1f,"
                    "\"scan_phase_median_ms\":%.3f,\"scan_phase_fps\":%.1f,"
                    "\"frame_to_layout_median_ms\":%.3f,\"frame_to_layout_p95_ms\":%.3f,"
                    "\"handoff_median_ms\":%.3f,\"thread_scan_median_ms\":%.3f,"
                    "\"geometry_median_ms\":%.3f,\"samples\":%zu}\n",
                    frame.cols, frame.rows, median(plain), 1000 / median(plain), median(phased),
                    1000 / median(phased), median(latency), p95(latency), median(handoff),
                    median(scan_in_thread), median(geometry), latency.size());
    } else {
        std::printf("scanner on %dx%d, one core: %.2f ms a frame (%.0f a second); with the "
                    "phase %.2f ms (%.0f a second)\n",
                    frame.cols, frame.rows, median(plain), 1000 / median(plain), median(phased),
                    1000 / median(phased));
        std::printf("frame arrival to layout geometry: median %.2f ms, 95th percentile %.2f ms "
                    "(scan %.2f, hand-off %.3f, geometry %.2f ms)\n",
                    median(latency), p95(latency), median(scan_in_thread), median(handoff),
                    median(geometry));
        if (tracking)
            std::printf("laser tracking, one core: %.3f ms a frame (finding the dots %.3f ms, the "
                        "tracker %.4f ms), 95th percentile %.3f ms, over %zu frames\n",
                        median(tracking->total_ms), median(tracking->find_ms),
                        median(tracking->track_ms), p95(tracking->total_ms), tracking->frames);
    }
    return 0;
}
