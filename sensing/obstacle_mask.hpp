// What the surface scanner finds: where on the table a bubble may not be shown (clutter,
// dark or uneven surface, depth edges, shadows). It is an image in table coordinates of any
// resolution: the scanner's is the camera's, a user's file its own.
#pragma once

#include "warp/geometry.hpp"

#include <opencv2/core.hpp>
#include <optional>
#include <string>

namespace bubbles::sensing {

struct ObstacleMask {
    cv::Mat1b pixels; // non-zero: not admissible for display
    warp::Rect table; // the part of the table the image covers

    bool empty() const { return pixels.empty(); }
    // Table units per mask pixel, along x and y.
    double scale_x() const { return table.width() / pixels.cols; }
    double scale_y() const { return table.height() / pixels.rows; }
    // Whether the table point falls on an obstacle (false off the mask).
    bool blocked(const warp::Vec2& table_point) const;
};

// Reads an image file (PNG or any format OpenCV reads) stretched over the table rectangle:
// white (or any bright pixel, or an opaque one where the image has alpha and no colour)
// is an obstacle. None with a one-line error when the file is missing, not an image, or
// the rectangle is empty.
std::optional<ObstacleMask> load_obstacle_mask(const std::string& path, const warp::Rect& table,
                                               std::string& error);
// Writes the mask as an 8-bit PNG, white on obstacles.
bool save_obstacle_mask(const ObstacleMask& mask, const std::string& path, std::string& error);

} // namespace bubbles::sensing
