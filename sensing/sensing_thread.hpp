// The sensing thread (paper 5.1, at camera rate rather than the paper's 5 frames a second):
// frames from a source are scanned off the main thread; the newest mask is published behind
// an eventfd that the compositor's event loop watches, so the compositor never waits for the
// camera. A source that ends or fails is reported once, and opened again with back-off; its
// return is reported once too.
#pragma once

#include "sensing/calibration.hpp"
#include "sensing/frame_source.hpp"
#include "sensing/laser_detector.hpp"
#include "sensing/laser_tracker.hpp"
#include "sensing/surface_scanner.hpp"

#include <atomic>
#include <chrono>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace bubbles::sensing {

struct SensingConfig {
    std::string source; // as open_frame_source takes it
    ScanParams scan;    // in table pixels when calibrated, camera pixels otherwise
    // Frames are warped to the table before the scan; without one the camera's picture is
    // taken as the table.
    std::optional<Calibration> calibration;
    bool realtime = true; // files and the simulator paced at their frame rate
    double rate = 0; // frames a second of video files and image sequences (0: the file's, or 30)
    double first_retry = 0.5, last_retry = 5; // seconds
    bool find_lasers = true;
    LaserParams lasers;
    TrackerParams tracking;
    bool scan_surface = true; // off: the camera serves the lasers alone, and no mask comes
};

struct MaskUpdate {
    cv::Mat1b mask; // table coordinates (the camera's, without a calibration); 255: obstacle
    uint64_t frame = 0;
    double frame_time = 0;
    std::chrono::steady_clock::time_point arrived; // when the frame came from the source
    double scan_ms = 0;
};

// The laser dots of one frame and the tracks after it, in table coordinates (the camera's,
// without a calibration). A frame gives a sample when it has a dot or a live track, and so
// does the first frame after the last track went.
struct LaserSample {
    uint64_t frame = 0;
    double frame_time = 0;
    std::chrono::steady_clock::time_point arrived;
    std::vector<warp::Vec2> dots;
    std::vector<LaserTrack> tracks;
    cv::Size picture;       // the size of the picture the coordinates are in
    double tracking_ms = 0; // finding the dots and tracking them
};

struct SensingStatus {
    std::string source;
    bool running = false;      // frames are coming
    std::string problem;       // why not, when not
    bool ended = false;        // a file that has played: it is not opened again
    uint64_t failed_opens = 0; // the source could not be opened, so many times so far
    uint64_t frames = 0;
    double fps = 0; // over the last second or so
    double last_scan_ms = 0;
    double last_mask_age = -1;   // seconds since the newest mask was published, -1 for none
    double last_frame_time = -1; // the newest frame's time in its source (seconds since open)
    uint64_t laser_samples = 0, laser_samples_dropped = 0;
    std::string laser_colour; // a colour being measured, how far along (empty: none)
};

// A laser colour measured (calibrate_laser_colour), or why not.
struct LaserColourMeasurement {
    LaserColour colour = LaserColour::red;
    std::optional<cv::Vec3f> direction; // RGB, now in use
    std::string state;
};

class SensingThread {
public:
    using Report = std::function<void(const std::string&)>;
    // report is called (on the sensing thread) with each new problem and each recovery.
    SensingThread(SensingConfig config, Report report, ProjectedImage projected = {});
    ~SensingThread();
    SensingThread(const SensingThread&) = delete;
    SensingThread& operator=(const SensingThread&) = delete;

    // Readable when a new mask is there.
    int notify_fd() const { return notify_fd_; }
    // The newest mask not yet taken (older ones are dropped: only the newest matters).
    std::optional<MaskUpdate> take_mask();
    // Every laser sample since the last call, oldest first (a frame with no dot gives none).
    // Unlike masks they all matter (a gesture is their sequence); if nobody takes them, the
    // oldest beyond max_queued_lasers are dropped and counted.
    std::vector<LaserSample> take_laser_samples();
    static constexpr size_t max_queued_lasers = 1024;
    SensingStatus status() const;
    // Keeps the next frame's picture as it came from the camera (for a calibration).
    void request_frame() { frame_requested_ = true; }
    std::optional<Frame> take_requested_frame();
    // Measures a laser colour from the dots of the next second of frames (one laser held on
    // the table), and uses it from then on; take_laser_colour() has the result once done (the
    // eventfd says so).
    void calibrate_laser_colour(LaserColour colour);
    std::optional<LaserColourMeasurement> take_laser_colour();

private:
    void run();
    // A frame's dots for the laser colour being measured, if one is.
    void measure_colour(const std::vector<LaserDot>& dots);
    bool wait_unless_stopped(double seconds);

    SensingConfig config_;
    Report report_;
    ProjectedImage projected_;
    SurfaceScanner scanner_;
    LaserDetector detector_;
    LaserTracker tracker_;
    int notify_fd_ = -1;
    std::atomic<bool> stopping_{false};
    std::atomic<bool> frame_requested_{false};

    mutable std::mutex mutex_; // guards what follows
    std::optional<MaskUpdate> newest_;
    std::deque<LaserSample> lasers_;
    std::optional<Frame> requested_;
    std::optional<ColourSampler> colour_sampler_;
    std::optional<LaserColourMeasurement> colour_measured_;
    SensingStatus status_;
    std::chrono::steady_clock::time_point published_{};
    std::chrono::steady_clock::time_point fps_window_start_{};
    uint64_t fps_window_frames_ = 0;

    std::thread thread_;
};

} // namespace bubbles::sensing
