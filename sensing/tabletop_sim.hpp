// A simulated tabletop: what a camera above a projector-lit table would see, for a world of
// objects described in a small JSON scene, with the truth that goes with every frame (which
// table pixels are not admissible for display, where the laser dots are). No camera exists
// on the machines bubbles is built on, and a real one gives no ground truth: the surface
// scanner, the sensing thread and the compositor's hook-up are tested against this.
//
// The model: the projector lights the table with a stripe pattern (or any picture, for
// instance the compositor's own output with the stripes in it). A surface at height h takes
// the light meant for a point displaced by h along the parallax direction, so the stripes on a
// raised object shift and those on an uneven one bend; a raised object throws a shadow,
// its footprint displaced along the projector's direction by its height, where only ambient
// light falls. The camera sees albedo × light through its homography, blurred by its lens,
// with sensor noise, and the laser dots on top.
#pragma once

#include "warp/geometry.hpp"

#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

namespace bubbles::sensing {

struct SimObject {
    enum class Shape { box, disc, polygon } shape = Shape::box;
    std::vector<warp::Vec2> points;       // box: corner and size; disc: centre and (radius, 0)
    double albedo = 0.2;                  // the table's is the scene's table_albedo
    double height = 0;                    // table pixels above the table
    double unevenness = 0;                // amplitude of the surface's height noise, table pixels
    double appears = 0, vanishes = 1e300; // seconds
    warp::Vec2 velocity{0, 0};            // table pixels a second, from `appears` on
    bool obstacle = true;                 // part of the truth (a sheet of paper may not be)
    std::string name;
};

// A scripted laser pointer: where it points (a straight run; a path of timed way points
// followed piecewise linearly, or as a smooth curve through them; or a Lissajous figure),
// the hand's tremor on top, when its trigger is held and how that shows (its dot blinking,
// or turning green), and dropouts, when the camera loses its dot.
//
// How its dot looks to the camera: a Gaussian spot of the laser's colour whose centre
// reaches `level` (8-bit levels, in the colour's strongest channel) and a wider, fainter
// bloom. A real laser is far brighter than the sensor's range: its core saturates every
// channel (a red laser looks white at its centre to a colour camera), and the colour shows
// only in the unsaturated halo, with some leakage into the other channels. The defaults are
// a dot that saturates red alone.
struct SimLaser {
    warp::Vec2 at{0, 0}, velocity{0, 0};
    std::vector<std::pair<double, warp::Vec2>> path; // (seconds, table point), in time order
    bool smooth = false; // the path as a curve through its points, its velocity continuous
    struct Lissajous {
        warp::Vec2 centre{0, 0}, radius{0, 0}, frequency{0, 0}, phase{0, 0}; // px, Hz, radians
    };
    std::optional<Lissajous> lissajous;
    // Tremor: on each axis two sines of frequencies within [low, high] Hz, each of half the
    // amplitude (table pixels), their frequencies and phases drawn from the scene's seed.
    double tremor = 0, tremor_low = 8, tremor_high = 12;
    double appears = 0, vanishes = 1e300;
    enum class Trigger { blink, colour } trigger = Trigger::blink;
    int blink_off = 3, blink_on = 3;                 // frames at the scene's rate
    std::vector<std::pair<double, double>> presses;  // [from, to) seconds: trigger held
    std::vector<std::pair<double, double>> dropouts; // [from, to) seconds: no dot seen
    cv::Vec3f colour{1, 0.15f, 0.15f};               // RGB, what each channel takes of the light
    cv::Vec3f held_colour{0.15f, 1, 0.15f};          // a colour trigger held
    double level = 400, spot = 2;                    // the spot's peak and σ (camera pixels)
    double bloom = 0, bloom_share = 0;               // the bloom's σ, its peak as a share of level
};

// Projected content: the projector shows this colour (0 to 1 a channel, RGB) on a box of
// the table, in place of the stripes (a saturated red widget, a white window).
struct SimContent {
    warp::Vec2 corner{0, 0}, size{0, 0};
    cv::Vec3f colour{1, 1, 1};
};

struct SimScene {
    int table_width = 640, table_height = 480;
    double table_albedo = 0.85, ambient = 0.12;
    double stripe_period = 8, stripe_orientation = 0, stripe_contrast = 0.9; // pixels, degrees
    // The projector's picture comes from outside (the compositor's pattern frames): without
    // one, the table is lit by ambient light only, rather than by the scene's own stripes.
    bool projected_only = false;
    warp::Vec2 parallax{0.5, 0}; // stripe displacement per unit height, table pixels
    warp::Vec2 shadow{0.4, 0.3}; // shadow displacement per unit height, table pixels
    int camera_width = 640, camera_height = 480;
    cv::Matx33d table_to_camera = cv::Matx33d::eye();
    double blur = 0.8;  // Gaussian σ of the lens, camera pixels
    double noise = 2.0; // σ of the sensor noise, 8-bit levels
    double gain = 1.0;
    double fps = 30;
    unsigned seed = 1;
    std::vector<SimObject> objects;
    std::vector<SimLaser> lasers;
    std::vector<SimContent> content;
};

// Reads a scene; nullopt with a one-line error (naming the JSON path of the bad value).
std::optional<SimScene> load_scene(const std::string& path, std::string& error);
std::optional<SimScene> parse_scene(const std::string& json_text, std::string& error);

// Where a laser pointer is in one frame, whether its dot shows there, and its trigger.
struct SimPointer {
    int laser = 0;       // index in the scene's lasers
    warp::Vec2 at{0, 0}; // table coordinates
    bool visible = true; // its dot is in the picture (not blinked off, not dropped out)
    bool button = false; // its trigger is held
};

struct SimFrame {
    cv::Mat3b camera;                 // what the camera sees (BGR)
    cv::Mat1b truth;                  // table coordinates: 255 where not admissible
    std::vector<warp::Vec2> lasers;   // the dots in the picture, table coordinates
    std::vector<SimPointer> pointers; // every pointer present, seen or not
    double time = 0;
};

// One simulator renders on one thread at a time (its frames share scratch images).
class TabletopSimulator {
public:
    explicit TabletopSimulator(SimScene scene);
    const SimScene& scene() const { return scene_; }
    // The frame at time t (seconds). projected, when given, is the projector's picture (table
    // size, grey or BGR, 8-bit) in place of the stripe pattern alone.
    SimFrame render(double t, const cv::Mat& projected = {}) const;
    // The stripe pattern the projector shows, table size, 8-bit grey.
    cv::Mat1b stripes() const;
    // The pointers present at time t (what render puts in SimFrame::pointers).
    std::vector<SimPointer> pointers_at(double t) const;

private:
    SimScene scene_;
    struct Tremor {
        double frequency[4], phase[4]; // x twice, then y twice
    };
    std::vector<Tremor> tremors_;      // per laser
    std::vector<cv::Mat1f> roughness_; // per object: its height noise over the table
    cv::Mat1f stripe_light_;           // the stripe pattern as light, 0 to 1
    struct Scratch {
        cv::Mat1f height, albedo, raised, map_x, map_y, light;
        cv::Mat3f tint, seen, through, blurred, colour, noise;
    };
    mutable Scratch scratch_;
};

} // namespace bubbles::sensing
