#include "room_finder.hpp"

#include <opencv2/imgproc.hpp>

namespace bubbles::layout {

using warp::Polygon;
using warp::Vec2;

namespace {

std::vector<cv::Point> cell_polygon(const Polygon& outline, const Vec2& origin, double cell) {
    std::vector<cv::Point> out;
    for (const Vec2& p : outline)
        out.emplace_back(static_cast<int>(std::floor((p.x() - origin.x()) / cell)),
                         static_cast<int>(std::floor((p.y() - origin.y()) / cell)));
    return out;
}

// One cell of growth: a shape rasterised on a coarse grid covers the cells its boundary
// passes through only in part.
cv::Mat1b grown_by_a_cell(const cv::Mat1b& m) {
    cv::Mat1b out;
    cv::dilate(m, out, cv::Mat1b(3, 3, uchar(1)));
    return out;
}

} // namespace

RoomFinder::RoomFinder(const warp::Rect& table, const ObstacleField* obstacles,
                       const std::vector<Polygon>& occupied, double cell)
    : table_(table)
    , cell_(cell) {
    if (!table.valid()) return;
    const int cols = std::max(1, static_cast<int>(std::ceil(table.width() / cell)));
    const int rows = std::max(1, static_cast<int>(std::ceil(table.height() / cell)));
    cv::Mat1b taken(rows, cols, uchar(0));
    if (obstacles && !obstacles->empty()) {
        for (int y = 0; y < rows; ++y)
            for (int x = 0; x < cols; ++x) {
                // A cell is taken when any of its corners or its centre is.
                const double x0 = table.x0 + x * cell, y0 = table.y0 + y * cell;
                for (const Vec2& p :
                     {Vec2(x0, y0), Vec2(x0 + cell, y0), Vec2(x0, y0 + cell),
                      Vec2(x0 + cell, y0 + cell), Vec2(x0 + cell / 2, y0 + cell / 2)})
                    if (obstacles->blocked(p)) {
                        taken(y, x) = 255;
                        break;
                    }
            }
    }
    const Vec2 origin(table.x0, table.y0);
    for (const Polygon& o : occupied) {
        if (o.size() < 3) continue;
        const std::vector<std::vector<cv::Point>> polys{cell_polygon(o, origin, cell)};
        cv::fillPoly(taken, polys, cv::Scalar(255));
    }
    cv::bitwise_not(grown_by_a_cell(taken), free_);
}

Vec2 RoomFinder::centre_of(int x, int y) const {
    return {table_.x0 + (x + 0.5) * cell_, table_.y0 + (y + 0.5) * cell_};
}

cv::Mat1b RoomFinder::fits(const Polygon& outline) const {
    cv::Mat1b out;
    if (free_.empty() || outline.size() < 3) return out;
    // The shape as a structuring element anchored at the body's position, which need not
    // lie inside the outline.
    const warp::Rect box = warp::bounding_box(outline).united({0, 0, 0, 0});
    const Vec2 corner(std::floor(box.x0 / cell_) * cell_, std::floor(box.y0 / cell_) * cell_);
    const int w = static_cast<int>(std::ceil((box.x1 - corner.x()) / cell_)) + 1;
    const int h = static_cast<int>(std::ceil((box.y1 - corner.y()) / cell_)) + 1;
    if (w > free_.cols || h > free_.rows) return cv::Mat1b(free_.size(), uchar(0));
    cv::Mat1b shape(h, w, uchar(0));
    const std::vector<std::vector<cv::Point>> polys{cell_polygon(outline, corner, cell_)};
    cv::fillPoly(shape, polys, cv::Scalar(1));
    const cv::Point anchor(static_cast<int>(std::lround(-corner.x() / cell_)),
                           static_cast<int>(std::lround(-corner.y() / cell_)));
    const cv::Mat1b kernel = grown_by_a_cell(shape);
    // Off the table counts as taken.
    cv::erode(free_, out, kernel, anchor, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
    return out;
}

std::optional<Vec2> RoomFinder::nearest(const Polygon& outline, const Vec2& near) const {
    const cv::Mat1b ok = fits(outline);
    if (ok.empty()) return std::nullopt;
    std::optional<Vec2> best;
    double best_d = 1e300;
    for (int y = 0; y < ok.rows; ++y)
        for (int x = 0; x < ok.cols; ++x) {
            if (!ok(y, x)) continue;
            const Vec2 c = centre_of(x, y);
            const double d = (c - near).squaredNorm();
            if (d < best_d) best_d = d, best = c;
        }
    return best;
}

std::optional<Vec2> RoomFinder::roomiest(const Polygon& outline) const {
    const cv::Mat1b ok = fits(outline);
    if (ok.empty() || cv::countNonZero(ok) == 0) return std::nullopt;
    // A border of taken cells, so that the table's edges count as far as clearance goes.
    cv::Mat1b framed;
    cv::copyMakeBorder(ok, framed, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
    cv::Mat1f clearance;
    cv::distanceTransform(framed, clearance, cv::DIST_L2, cv::DIST_MASK_3, CV_32F);
    double most = 0;
    cv::minMaxLoc(clearance, nullptr, &most);
    // The clearance is as large all along a free rectangle's middle: of such places, the
    // one that puts the body's middle nearest the table's centre.
    const Vec2 middle = warp::bounding_box(outline).center();
    std::optional<Vec2> best;
    double best_d = 1e300;
    for (int y = 0; y < ok.rows; ++y)
        for (int x = 0; x < ok.cols; ++x) {
            if (double(clearance(y + 1, x + 1)) < most - 0.5) continue;
            const Vec2 c = centre_of(x, y);
            const double d = (c + middle - table_.center()).squaredNorm();
            if (d < best_d) best_d = d, best = c;
        }
    return best;
}

} // namespace bubbles::layout
