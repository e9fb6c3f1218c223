// layout-bench [--json]: the layout engine alone. One physics step with 16 bubbles (real
// warp outlines) moving among 30 obstacles, and a 640×480 obstacle mask made into collision
// geometry (growth by the margin, distance field, contours).
#include "compositor/layout/layout_engine.hpp"
#include "warp/warp.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <random>

using namespace bubbles;
using Clock = std::chrono::steady_clock;

namespace {

double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

struct Figures {
    double median = 0, p95 = 0, best = 0;
};

Figures figures(std::vector<double> ms) {
    std::sort(ms.begin(), ms.end());
    return {ms[ms.size() / 2], ms[ms.size() * 95 / 100], ms.front()};
}

warp::Polygon outline_of(const char* shape, double w, double h) {
    const warp::Rect R = warp::Rect::from_size(w, h);
    warp::Warper warper;
    auto r = warper.compute(warp::demo_shape(shape, R), R,
                            warp::pipeline_defaults(warp::SolverKind::fast));
    warp::Polygon o = r ? r->mesh.outline() : warp::Polygon{};
    for (auto& p : o) p -= R.center();
    return o;
}

} // namespace

int main(int argc, char** argv) {
    const bool json = argc > 1 && std::strcmp(argv[1], "--json") == 0;
    const warp::Rect table{0, 0, 1920, 1080};
    constexpr int obstacles = 30, bubbles = 16;

    // 30 obstacles of a cluttered desk on a camera-sized mask, away from the bubbles' rows.
    std::mt19937 rng(7);
    sensing::ObstacleMask mask;
    mask.table = table;
    mask.pixels = cv::Mat1b(480, 640, uchar(0));
    for (int i = 0; i < obstacles; ++i) {
        const int x = std::uniform_int_distribution<int>(10, 620)(rng);
        const int y = i % 2 ? std::uniform_int_distribution<int>(10, 60)(rng)
                            : std::uniform_int_distribution<int>(400, 470)(rng);
        const int r = std::uniform_int_distribution<int>(6, 18)(rng);
        if (i % 3)
            cv::circle(mask.pixels, {x, y}, r, cv::Scalar(255), cv::FILLED);
        else
            cv::rectangle(mask.pixels, cv::Rect(x - r, y - r / 2, 2 * r, r), cv::Scalar(255),
                          cv::FILLED);
    }

    std::vector<double> build_ms;
    std::shared_ptr<layout::ObstacleField> field;
    for (int i = 0; i < 60; ++i) {
        const auto t0 = Clock::now();
        field = std::make_shared<layout::ObstacleField>(mask, 8);
        build_ms.push_back(ms_since(t0));
    }

    layout::LayoutEngine engine;
    engine.set_table(table);
    engine.set_obstacles(field);
    const char* shapes[] = {"blob", "kidney", "star"};
    for (int i = 0; i < bubbles; ++i)
        engine.set_body(i + 1, outline_of(shapes[i % 3], 240, 180),
                        {{180.0 + 220 * (i % 8), 380.0 + 260 * (i / 8)}, 0});

    std::vector<double> step_ms;
    std::uniform_real_distribution<double> speed(-1500, 1500);
    size_t fixtures = engine.fixture_count();
    for (int s = 0; s < 2400; ++s) {
        // Every second, every bubble gets a push: the step measured is one where all move.
        if (s % 120 == 0)
            for (int i = 0; i < bubbles; ++i) engine.push(i + 1, {speed(rng), speed(rng)});
        const auto t0 = Clock::now();
        engine.step();
        step_ms.push_back(ms_since(t0));
    }
    const Figures step = figures(step_ms), build = figures(build_ms);
    if (json) {
        std::printf("{\"bubbles\":%d,\"obstacles\":%d,\"contours\":%zu,\"fixtures\":%zu,"
                    "\"step_median_ms\":%.4f,\"step_p95_ms\":%.4f,\"step_best_ms\":%.4f,"
                    "\"mask\":[640,480],\"mask_median_ms\":%.3f,\"mask_best_ms\":%.3f}\n",
                    bubbles, obstacles, field->contours().size(), fixtures, step.median, step.p95,
                    step.best, build.median, build.best);
    } else {
        std::printf("physics step, %d bubbles (%zu convex pieces), %d obstacles (%zu contours): "
                    "median %.3f ms, 95th percentile %.3f ms, best %.3f ms\n",
                    bubbles, fixtures, obstacles, field->contours().size(), step.median, step.p95,
                    step.best);
        std::printf("640x480 mask to collision geometry: median %.2f ms, best %.2f ms\n",
                    build.median, build.best);
    }
    return 0;
}
