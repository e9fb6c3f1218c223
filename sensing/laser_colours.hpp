// The colours a laser dot can have (a red or a green laser, a dual pointer's second colour),
// each as the light it adds to the camera's red, green and blue channels: a direction, since
// how much light a dot adds depends on how far from its core a pixel lies. A dot's colour is
// the one whose direction is nearest to what its unsaturated halo rose by. The defaults are
// what a red and a green laser typically give (each leaks into the other channels); a laser
// of another hue is measured (`bubblectl laser calibrate`) and kept in a laser-colours file:
//
//     # comment
//     red 1 0.28 0.2
//     green 0.2 1 0.35
#pragma once

#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

namespace bubbles::sensing {

enum class LaserColour { red, green };

const char* colour_name(LaserColour colour);
std::optional<LaserColour> colour_named(const std::string& name);

struct LaserColours {
    cv::Vec3f red{1, 0.28f, 0.2f}, green{0.2f, 1, 0.35f}; // RGB, each a direction

    const cv::Vec3f& of(LaserColour colour) const {
        return colour == LaserColour::green ? green : red;
    }
    cv::Vec3f& of(LaserColour colour) { return colour == LaserColour::green ? green : red; }
    // The colour whose direction is nearest (by angle) to what a halo rose by (RGB).
    LaserColour nearest(const cv::Vec3f& rise) const;
    bool operator==(const LaserColours&) const = default;
};

struct LaserDot;

// Measures one colour from a laser held on the table: the directions of its dots' halos
// over a number of frames with exactly one dot, averaged.
class ColourSampler {
public:
    // `wanted` frames with one dot; given up after `patience` frames.
    ColourSampler(LaserColour colour, int wanted, int patience);
    // One frame's dots; true once done (measured or given up).
    bool add(const std::vector<LaserDot>& dots);
    LaserColour colour() const { return colour_; }
    // The direction measured (its largest channel 1), once done and measured.
    std::optional<cv::Vec3f> result() const;
    // How far along (for a status), or why it was given up.
    std::string state() const;

private:
    LaserColour colour_;
    int wanted_, patience_;
    int frames_ = 0, taken_ = 0;
    cv::Vec3d sum_{0, 0, 0};
};

// Reads a laser-colours file (colours it does not name keep their defaults); nullopt with a
// one-line error naming the file and line.
std::optional<LaserColours> load_laser_colours(const std::string& path, std::string& error);
// Writes one atomically (a temporary file renamed over it); false with a one-line error.
bool save_laser_colours(const LaserColours& colours, const std::string& path, std::string& error);

} // namespace bubbles::sensing
