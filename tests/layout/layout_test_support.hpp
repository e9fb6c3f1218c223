// Bubbles and obstacle masks for the layout tests: real warp outlines, masks written to and
// read back from PNG files, and the overlap checks the acceptance asks for.
#pragma once

#include "compositor/layout/layout_engine.hpp"
#include "sensing/obstacle_mask.hpp"
#include "warp/warp.hpp"

#include <filesystem>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace bubbles::layout::testing {

using warp::Polygon;
using warp::Vec2;

// ∂C₂ of a real warp of a demo shape over a w×h content, centred on the origin.
inline Polygon bubble_outline(const std::string& shape, double w, double h) {
    const warp::Rect R = warp::Rect::from_size(w, h);
    warp::Warper warper;
    auto r = warper.compute(warp::demo_shape(shape, R), R,
                            warp::pipeline_defaults(warp::SolverKind::fast));
    if (!r) {
        ADD_FAILURE() << r.error().message;
        return {};
    }
    Polygon outline = r->mesh.outline();
    Vec2 c = Vec2::Zero();
    for (const Vec2& p : outline) c += p;
    c /= double(outline.size());
    for (Vec2& p : outline) p -= c;
    return outline;
}

// A mask with the given rectangles blocked (table units), written as a PNG of the given
// resolution and loaded back as a user's file would be.
inline sensing::ObstacleMask mask_file(const warp::Rect& table, int cols, int rows,
                                       const std::vector<warp::Rect>& blocked,
                                       const std::string& name) {
    cv::Mat1b image(rows, cols, uchar(0));
    const double sx = cols / table.width(), sy = rows / table.height();
    for (const warp::Rect& r : blocked)
        cv::rectangle(image,
                      cv::Point(int(std::lround((r.x0 - table.x0) * sx)),
                                int(std::lround((r.y0 - table.y0) * sy))),
                      cv::Point(int(std::lround((r.x1 - table.x0) * sx)) - 1,
                                int(std::lround((r.y1 - table.y0) * sy)) - 1),
                      cv::Scalar(255), cv::FILLED);
    const std::string path =
        (std::filesystem::temp_directory_path() / ("bubbles-layout-" + name + ".png")).string();
    cv::imwrite(path, image);
    std::string error;
    auto mask = sensing::load_obstacle_mask(path, table, error);
    std::filesystem::remove(path);
    if (!mask) {
        ADD_FAILURE() << error;
        return {};
    }
    return *mask;
}

// Points along the outline (one a unit apart) and a grid inside it.
inline std::vector<Vec2> covered_points(const Polygon& outline, double spacing = 6) {
    std::vector<Vec2> out;
    for (size_t i = 0; i < outline.size(); ++i) {
        const Vec2 &a = outline[i], &b = outline[(i + 1) % outline.size()];
        const int n = std::max(1, int(std::ceil((b - a).norm())));
        for (int k = 0; k < n; ++k) out.push_back(a + (b - a) * (double(k) / n));
    }
    const warp::Rect box = warp::bounding_box(outline);
    for (double y = box.y0; y <= box.y1; y += spacing)
        for (double x = box.x0; x <= box.x1; x += spacing)
            if (warp::polygon_contains(outline, {x, y})) out.emplace_back(x, y);
    return out;
}

// How deep the outline reaches into the obstacles: the largest distance from a covered
// point on an obstacle to the nearest free point, to a tenth of a unit, and at most `limit`.
inline double obstacle_overlap(const Polygon& outline, const sensing::ObstacleMask& mask,
                               double limit = 2) {
    double worst = 0;
    for (const Vec2& p : covered_points(outline)) {
        if (!mask.blocked(p)) continue;
        const auto free_within = [&](double r) {
            for (int k = 0; k < 16; ++k) {
                const double a = k * M_PI / 8;
                if (!mask.blocked(p + r * Vec2(std::cos(a), std::sin(a)))) return true;
            }
            return false;
        };
        double d = 0.1;
        while (d < limit && !free_within(d)) d += 0.1;
        worst = std::max(worst, std::min(d, limit));
        if (worst >= limit) break;
    }
    return worst;
}

// A picture of the mask (grey) and the outlines (white), for a person to look at.
inline void draw_layout(const std::string& name, const sensing::ObstacleMask& mask,
                        const LayoutEngine& engine, const std::vector<uint32_t>& ids) {
    const char* dir = std::getenv("BUBBLES_ARTEFACTS");
    const std::filesystem::path folder =
        dir ? dir : std::filesystem::temp_directory_path().string();
    std::filesystem::create_directories(folder);
    const warp::Rect t = engine.table();
    cv::Mat3b image(int(t.height()), int(t.width()), cv::Vec3b(40, 32, 32));
    if (!mask.empty()) {
        cv::Mat1b big;
        cv::resize(mask.pixels, big, image.size(), 0, 0, cv::INTER_NEAREST);
        image.setTo(cv::Vec3b(90, 90, 160), big);
    }
    for (uint32_t id : ids) {
        std::vector<cv::Point> poly;
        for (const Vec2& p : engine.outline(id))
            poly.emplace_back(int(std::lround(p.x() - t.x0)), int(std::lround(p.y() - t.y0)));
        cv::polylines(image, poly, true, cv::Scalar(255, 255, 255), 2);
    }
    cv::imwrite((folder / (name + ".png")).string(), image);
}

// How deep one outline reaches into the other.
inline double bubble_overlap(const Polygon& a, const Polygon& b) {
    double worst = 0;
    for (const Vec2& p : covered_points(a, 4))
        if (warp::polygon_contains(b, p)) worst = std::max(worst, warp::distance_to_boundary(b, p));
    for (const Vec2& p : covered_points(b, 4))
        if (warp::polygon_contains(a, p)) worst = std::max(worst, warp::distance_to_boundary(a, p));
    return worst;
}

// Steps until nothing moves, at most `seconds` of simulated time; returns the time taken.
inline double settle(LayoutEngine& engine, double seconds) {
    double t = 0;
    while (t < seconds && !engine.at_rest()) {
        engine.step();
        t += engine.params().step;
    }
    return t;
}

} // namespace bubbles::layout::testing
