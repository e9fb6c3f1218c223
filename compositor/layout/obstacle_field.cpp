#include "obstacle_field.hpp"

#include <opencv2/imgproc.hpp>

namespace bubbles::layout {

using warp::Polygon;
using warp::Vec2;

ObstacleField::ObstacleField(const sensing::ObstacleMask& mask, double margin)
    : table_(mask.table) {
    if (mask.empty() || !mask.table.valid()) return;
    sx_ = mask.scale_x();
    sy_ = mask.scale_y();

    // At least one mask pixel of growth, so that a one-pixel line still has two sides.
    const int grow = std::max(1, static_cast<int>(std::lround(margin / std::min(sx_, sy_))));
    cv::dilate(mask.pixels, grown_,
               cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * grow + 1, 2 * grow + 1}));

    std::vector<std::vector<cv::Point>> traced;
    std::vector<cv::Vec4i> hierarchy;
    cv::findContours(grown_, traced, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_SIMPLE);
    const double weld = 1.0;
    for (size_t i = 0; i < traced.size(); ++i) {
        std::vector<cv::Point> simple;
        cv::approxPolyDP(traced[i], simple, 0.75, true);
        Polygon contour;
        for (const auto& p : simple) {
            // Contours run through the centres of boundary pixels; a pixel's centre is half a
            // pixel in from its edges.
            const Vec2 t(table_.x0 + (p.x + 0.5) * sx_, table_.y0 + (p.y + 0.5) * sy_);
            if (contour.empty() || (t - contour.back()).norm() >= weld) contour.push_back(t);
        }
        while (contour.size() > 1 && (contour.front() - contour.back()).norm() < weld)
            contour.pop_back();
        if (contour.size() < 3 || std::abs(warp::signed_area(contour)) < 1) {
            // A speck: a small box around it still keeps bubbles off.
            const warp::Rect box = warp::bounding_box(contour).grown(std::max(sx_, sy_) / 2);
            contour = {{box.x0, box.y0}, {box.x1, box.y0}, {box.x1, box.y1}, {box.x0, box.y1}};
        }
        const bool hole = hierarchy[i][3] >= 0;
        if ((warp::signed_area(contour) > 0) == hole) std::reverse(contour.begin(), contour.end());
        boxes_.push_back(warp::bounding_box(contour));
        contours_.push_back(std::move(contour));
    }
}

bool ObstacleField::blocked(const Vec2& p) const {
    if (empty() || !warp::is_finite(p)) return false;
    const double fx = (p.x() - table_.x0) / sx_, fy = (p.y() - table_.y0) / sy_;
    if (fx < 0 || fy < 0 || fx >= grown_.cols || fy >= grown_.rows) return false;
    return grown_(static_cast<int>(fy), static_cast<int>(fx)) != 0;
}

Vec2 ObstacleField::nearest_boundary(const Vec2& p) const {
    double best = 1e300;
    Vec2 at = p;
    for (size_t c = 0; c < contours_.size(); ++c) {
        // A contour whose box is farther than the best so far cannot be nearer.
        const Vec2 in_box = boxes_[c].clamp(p);
        if ((in_box - p).squaredNorm() >= best) continue;
        const Vec2 q = warp::nearest_boundary_point(contours_[c], p);
        const double d = (q - p).squaredNorm();
        if (d < best) best = d, at = q;
    }
    return at;
}

ObstacleField::WayOut ObstacleField::way_out(const Vec2& p) const {
    if (!blocked(p)) return {};
    const Vec2 d = nearest_boundary(p) - p;
    const double n = d.norm();
    // On an obstacle's pixel, if only just: never less than a hair deep.
    return {std::max(0.25, n), n > 1e-9 ? Vec2(d / n) : Vec2(Vec2::Zero())};
}

} // namespace bubbles::layout
