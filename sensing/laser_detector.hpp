// Laser dots in a camera picture (the pointers people steer bubbles with): small spots far
// redder than anything the projector shows. This needs a camera exposure that keeps the
// projector's white below saturation, so that a dot's core saturates red while green and
// blue stay well below. Their centres, in camera pixels, for the sensing thread to map onto
// the table and queue.
#pragma once

#include "warp/geometry.hpp"

#include <opencv2/core.hpp>

#include <vector>

namespace bubbles::sensing {

struct LaserParams {
    int min_red = 200;     // the red channel at a dot's core, 8-bit
    int min_excess = 50;   // red above the larger of green and blue there
    double min_area = 3;   // pixels of core, so that sensor noise is no dot
    double max_area = 400; // a red object is no dot
};

struct LaserDot {
    warp::Vec2 at{0, 0}; // centre, weighted by how red each pixel is
    double area = 0;     // pixels of core
};

// The dots of a BGR picture (a grey one has none).
std::vector<LaserDot> find_laser_dots(const cv::Mat& picture, const LaserParams& params = {});

} // namespace bubbles::sensing
