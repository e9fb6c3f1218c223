// Laser dots in a camera picture (the pointers people steer bubbles with). The camera's
// exposure is set so that the projector's brightest white stays below saturation: then a
// laser's core, far brighter than anything projected, is the only thing that saturates, and a
// saturated red widget on the table is no dot. What colour a dot is (a red or a green
// laser, or a dual pointer's second colour) is read from the halo around the core, where the
// sensor is not saturated. Their centres, in camera pixels, for the tracker.
#pragma once

#include "warp/geometry.hpp"

#include <opencv2/core.hpp>

#include <vector>

namespace bubbles::sensing {

struct LaserParams {
    int saturation = 250;  // 8-bit level at which a channel counts as saturated
    double min_area = 3;   // saturated pixels of core, so that a hot pixel is no dot
    double max_area = 400; // a saturated patch this large is a reflection, not a dot
};

enum class LaserColour { red, green };

struct LaserDot {
    warp::Vec2 at{0, 0}; // centre, weighted by brightness above the surrounding level
    double area = 0;     // saturated pixels of core
    LaserColour colour = LaserColour::red;
};

// The dots of a BGR picture (a grey one has none).
std::vector<LaserDot> find_laser_dots(const cv::Mat& picture, const LaserParams& params = {});

} // namespace bubbles::sensing
