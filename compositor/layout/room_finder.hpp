// Where on the table a bubble fits without touching an obstacle or another bubble: for a
// new bubble (the largest free area) and for one that the simulation cannot free where it
// is (the nearest place with room). A coarse occupancy grid eroded by the bubble's shape
// (a Minkowski difference), so that the answer is a place the whole outline fits, not
// merely a free point.
#pragma once

#include "obstacle_field.hpp"
#include "warp/geometry.hpp"

#include <opencv2/core.hpp>
#include <optional>
#include <vector>

namespace bubbles::layout {

class RoomFinder {
public:
    // `occupied`: the outlines of the bubbles already there, in table coordinates.
    RoomFinder(const warp::Rect& table, const ObstacleField* obstacles,
               const std::vector<warp::Polygon>& occupied, double cell = 16);
    // The free place nearest to `near` for a body whose outline is given relative to its
    // position (the body's position there is returned), or none when it fits nowhere.
    std::optional<warp::Vec2> nearest(const warp::Polygon& outline, const warp::Vec2& near) const;
    // The place where the body is farthest from everything else.
    std::optional<warp::Vec2> roomiest(const warp::Polygon& outline) const;

private:
    // Cells where the body's position may go.
    cv::Mat1b fits(const warp::Polygon& outline) const;
    warp::Vec2 centre_of(int x, int y) const;

    warp::Rect table_;
    double cell_;
    cv::Mat1b free_; // 255 where nothing is
};

} // namespace bubbles::layout
