// An obstacle mask made into what the layout engine needs: closed contours around every
// obstacle (grown by a margin, simplified) to collide against, and, for any table point on
// an obstacle, how far it is to free surface and which way. The distance is measured to the
// contours when asked rather than kept as a distance transform: a fresh float image of the
// mask's size costs more to allocate and fill than all the queries of a typical step.
#pragma once

#include "sensing/obstacle_mask.hpp"
#include "warp/geometry.hpp"

#include <opencv2/core.hpp>
#include <vector>

namespace bubbles::layout {

class ObstacleField {
public:
    // An empty field: nothing is blocked.
    ObstacleField() = default;
    // Grows the mask's obstacles by `margin` table units and traces them. The contours are
    // oriented so that free surface lies to the right of every edge (in a y-up frame): outer
    // boundaries have positive signed area, the boundaries of free holes negative.
    ObstacleField(const sensing::ObstacleMask& mask, double margin);

    const std::vector<warp::Polygon>& contours() const { return contours_; }
    bool empty() const { return grown_.empty(); }
    // Whether the point lies on a (grown) obstacle.
    bool blocked(const warp::Vec2& table_point) const;
    // Distance (table units) from a point to the nearest free surface (0 off obstacles),
    // and the direction to it (unit, or zero exactly on a contour).
    struct WayOut {
        double depth = 0;
        warp::Vec2 direction = warp::Vec2::Zero();
    };
    WayOut way_out(const warp::Vec2& table_point) const;
    double depth(const warp::Vec2& table_point) const { return way_out(table_point).depth; }
    warp::Vec2 escape(const warp::Vec2& table_point) const {
        return way_out(table_point).direction;
    }

private:
    // The nearest point of any contour.
    warp::Vec2 nearest_boundary(const warp::Vec2& p) const;

    std::vector<warp::Polygon> contours_;
    std::vector<warp::Rect> boxes_; // the contours' bounding boxes
    cv::Mat1b grown_;               // the mask with its obstacles grown by the margin
    warp::Rect table_;
    double sx_ = 1, sy_ = 1;
};

} // namespace bubbles::layout
