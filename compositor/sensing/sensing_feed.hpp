// The sensing thread at work in the compositor: started from the configuration, its masks
// taken on the main loop (its eventfd is watched there, so nothing waits for the camera) and
// handed to the layout engine as obstacles, shadows included, so that bubbles keep off
// clutter and the shadows of hands (paper 5.3).
#pragma once

#include "compositor/config/config.hpp"
#include "compositor/sensing/calibration_run.hpp"
#include "compositor/util/fd_watch.hpp"
#include "compositor/util/timer.hpp"
#include "sensing/sensing_thread.hpp"

#include <nlohmann/json.hpp>

#include <memory>
#include <mutex>

struct wlr_renderer;
struct wlr_texture;

namespace bubbles {

class Server;

class SensingFeed {
public:
    explicit SensingFeed(Server& server);
    ~SensingFeed();
    // Follows the configuration: starts, stops or restarts the thread when its settings
    // changed.
    void configure(const SensingSettings& settings);
    // For `bubblectl sensing status`.
    nlohmann::json status() const;

    // Pattern frames (sensing-pattern interleaved or scan): at the pattern rate an output
    // shows the stripes alone, for the camera to take its picture by; interleaved, the frames
    // around them show the table as usual.
    bool pattern_due() const { return pattern_due_ || (calibration_ && calibration_->pattern()); }
    // Interleaved pattern frames are followed by the table's picture; while scanning, the
    // stripes stay until the next pattern frame.
    bool restores_after_pattern() const {
        return settings_.pattern != SensingSettings::Pattern::scan &&
               !(calibration_ && calibration_->pattern());
    }
    // While the table is scanned (sensing-pattern scan) nothing but the stripes is shown:
    // the frames between pattern frames keep them, whatever has changed on the table.
    bool holds_pattern() const {
        return settings_.pattern == SensingSettings::Pattern::scan && pattern_timer_ != nullptr;
    }

    // Calibrates the camera (bubblectl sensing calibrate): the compositor shows the Gray-code
    // patterns, the camera's pictures are decoded, the result is written to path and used
    // from then on. Empty, or why it cannot start.
    std::string calibrate(const std::string& path);
    // Measures a laser colour (bubblectl laser calibrate red|green): the halo of the dot the
    // camera sees for the next second, used from then on and kept in the laser-colours file
    // of the state directory. Empty, or why it cannot start.
    std::string calibrate_laser(sensing::LaserColour colour);
    // The stripes at the output's size (made once per size and period).
    wlr_texture* pattern_texture(wlr_renderer* renderer, int width, int height);
    // The output's pixels of the pattern frame just drawn (XRGB8888), on the main loop.
    void pattern_shown(cv::Mat frame);

private:
    void take();
    void restart(bool had_camera);
    void step_calibration();
    // A laser colour measured: kept, and written to the laser-colours file.
    void laser_colour_measured(const sensing::LaserColourMeasurement& m);
    // What the projector shows for the camera, from the sensing thread.
    cv::Mat projected_picture();
    Server& server_;
    std::unique_ptr<Timer> calibration_timer_;
    SensingSettings settings_;
    std::unique_ptr<sensing::SensingThread> thread_;
    std::unique_ptr<FdWatch> watch_;
    cv::Mat1b shown_;     // the mask the layout engine has
    std::string problem_; // why sensing is off though a camera is configured
    uint64_t masks_taken_ = 0, masks_applied_ = 0;
    double last_latency_ms_ = 0; // from the frame's arrival to the layout engine having it
    std::unique_ptr<Timer> pattern_timer_;
    bool pattern_due_ = false;
    wlr_texture* pattern_texture_ = nullptr;
    int pattern_width_ = 0, pattern_height_ = 0;
    uint64_t pattern_frames_ = 0;
    uint64_t laser_samples_ = 0;
    double last_tracking_ms_ = 0;
    std::vector<warp::Vec2> last_lasers_; // table coordinates
    cv::Size sensed_size_;                // the masks' size: the picture laser dots are found in
    std::unique_ptr<CalibrationRun> calibration_;
    std::string calibration_state_;
    bool frame_asked_ = false;
    wlr_texture* calibration_texture_ = nullptr;
    size_t calibration_texture_index_ = 0;
    cv::Size calibration_texture_size_;
    std::string laser_colours_path_; // the laser-colours file
    sensing::LaserColours laser_colours_;
    std::string laser_colours_state_; // the last measurement's outcome, or the file's problem
    std::mutex projected_mutex_;      // guards projected_, which the sensing thread reads
    cv::Mat projected_;
};

} // namespace bubbles
