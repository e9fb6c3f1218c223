// Laser dots in a camera picture (the pointers people steer bubbles with). The camera's
// exposure is set so that the projector's brightest white stays below saturation: then a
// laser's core, far brighter than anything projected, is the only thing that saturates, and a
// saturated red widget on the table is no dot. A real laser saturates every channel at its
// core (a red one looks white there to a colour camera), so what colour a dot is (a red or a
// green laser, or a dual pointer's second colour) is read from the halo around the core,
// where no channel is saturated: what each channel rose by there, against the level the same
// pixels had before the dot came (or, where that is not known, the level around it). Their
// centres, in camera pixels, for the tracker.
#pragma once

#include "sensing/laser_colours.hpp"
#include "warp/geometry.hpp"

#include <opencv2/core.hpp>

#include <vector>

namespace bubbles::sensing {

struct LaserParams {
    int saturation = 250;  // 8-bit level at which a channel counts as saturated
    double min_area = 3;   // saturated pixels of core, so that a hot pixel is no dot
    double max_area = 400; // a saturated patch this large is a reflection, not a dot
    LaserColours colours;
};

struct LaserDot {
    warp::Vec2 at{0, 0}; // centre, weighted by brightness above the level before the dot
    double area = 0;     // saturated pixels of core
    LaserColour colour = LaserColour::red;
    cv::Vec3f halo{0, 0, 0}; // RGB: what the unsaturated halo rose by, summed over its pixels
    double elongation = 1;   // how much longer than wide the core is (two dots merged: long)
};

// Finds the dots of a camera's frames one after the other, keeping what the table looked like
// where each dot is before it came.
class LaserDetector {
public:
    explicit LaserDetector(LaserParams params = {});
    // The dots of a BGR picture (a grey one has none). Pictures of one camera, in order.
    std::vector<LaserDot> find(const cv::Mat& picture);
    const LaserParams& params() const { return params_; }
    void set_colours(const LaserColours& colours) { params_.colours = colours; }

private:
    // The table as it was without the dots: the previous picture, and over each dot found in it
    // the pixels from before that dot came.
    struct Patch {
        cv::Rect box;
        cv::Mat3b pixels;
    };
    LaserParams params_;
    cv::Mat3b previous_;
    std::vector<Patch> patches_;
};

// The dots of one picture on its own (the level around each dot taken for what was there).
std::vector<LaserDot> find_laser_dots(const cv::Mat& picture, const LaserParams& params = {});

} // namespace bubbles::sensing
