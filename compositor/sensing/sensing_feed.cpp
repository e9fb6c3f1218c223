#include "sensing_feed.hpp"

#include "compositor/input/laser_pointers.hpp"
#include "compositor/layout/table_layout.hpp"
#include "compositor/server.hpp"
#include "compositor/util/state_dir.hpp"
#include "compositor/wlr.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <drm_fourcc.h>
#include <filesystem>
#include <vector>

namespace bubbles {

namespace {

// Sensor noise changes a few pixels of every mask; fewer changed pixels than this are no
// news, so that a still table lets the layout engine sleep.
constexpr double negligible_change = 0.0005; // of the mask's pixels

} // namespace

SensingFeed::SensingFeed(Server& server)
    : server_(server)
    ,
    // Made once and only disarmed: a calibration's last step restarts the thread from
    // within this timer's handler, which must not destroy the timer running it.
    calibration_timer_(std::make_unique<Timer>(server.loop, [this] { step_calibration(); }))
    , laser_colours_path_(state_dir() + "/laser-colours") {}

SensingFeed::~SensingFeed() {
    calibration_timer_.reset();
    calibration_.reset();
    if (calibration_texture_) wlr_texture_destroy(calibration_texture_);
    pattern_timer_.reset();
    watch_.reset();
    thread_.reset();
    if (pattern_texture_) wlr_texture_destroy(pattern_texture_);
}

void SensingFeed::configure(const SensingSettings& settings) {
    if (settings == settings_ && (thread_ || settings.camera.empty())) return;
    const bool had_camera = !settings_.camera.empty();
    settings_ = settings;
    restart(had_camera);
}

void SensingFeed::restart(bool had_camera) {
    const SensingSettings& settings = settings_;
    problem_.clear();
    // Whatever the output showed for the camera (scan mode keeps its stripes) gives way to
    // the table.
    server_.damage_whole();
    calibration_timer_->disarm();
    calibration_.reset();
    frame_asked_ = false;
    pattern_timer_.reset();
    pattern_due_ = false;
    watch_.reset();
    thread_.reset();
    if (pattern_texture_) wlr_texture_destroy(pattern_texture_);
    pattern_texture_ = nullptr;
    {
        std::lock_guard lock(projected_mutex_);
        projected_.release();
    }
    if (settings.camera.empty()) {
        // The obstacles the camera saw go with it.
        if (had_camera && server_.table_layout) server_.table_layout->set_obstacles({});
        shown_.release();
        return;
    }
    sensing::SensingConfig config;
    config.source = settings.camera;
    if (!settings.calibration.empty()) {
        std::string error;
        config.calibration = sensing::load_calibration(settings.calibration, error);
        if (!config.calibration) {
            // Without its calibration the camera's obstacles would land in the wrong places.
            std::fprintf(stderr, "bubbles: sensing: %s; sensing stays off\n", error.c_str());
            problem_ = error;
            return;
        }
    }
    config.scan.period = settings.stripe_period;
    config.scan.orientation = settings.stripe_orientation;
    config.scan.phase_threshold = settings.phase;
    config.scan.threshold = settings.threshold;
    config.rate = settings.camera_rate;
    config.scan_surface = settings.scan;
    using Trigger = SensingSettings::Trigger;
    config.tracking.trigger =
        settings.laser_trigger == Trigger::blink    ? sensing::LaserTrigger::blink
        : settings.laser_trigger == Trigger::colour ? sensing::LaserTrigger::colour
                                                    : sensing::LaserTrigger::both;
    config.tracking.blink_off = settings.laser_blink_off;
    config.tracking.blink_on = settings.laser_blink_on;
    config.tracking.max_missed = std::max(settings.laser_lost_frames, settings.laser_blink_off + 1);
    config.tracking.rate = settings.camera_rate;
    config.tracking.smoothing = settings.laser_smoothing;
    // Laser colours measured before; a bad file is said once and the defaults are used.
    std::error_code missing;
    laser_colours_ = {};
    laser_colours_state_.clear();
    if (std::filesystem::exists(laser_colours_path_, missing)) {
        std::string error;
        if (auto colours = sensing::load_laser_colours(laser_colours_path_, error)) {
            laser_colours_ = *colours;
        } else {
            std::fprintf(stderr, "bubbles: sensing: %s; the default laser colours are used\n",
                         error.c_str());
            laser_colours_state_ = error;
        }
    }
    config.lasers.colours = laser_colours_;
    config.tracking.one_euro.min_cutoff = settings.laser_min_cutoff;
    config.tracking.one_euro.beta = settings.laser_beta;
    // The projector's picture goes to the frame source whenever the compositor draws one:
    // pattern frames, and the patterns of a calibration.
    sensing::ProjectedImage projected = [this] { return projected_picture(); };
    if (settings.pattern != SensingSettings::Pattern::external) {
        pattern_timer_ = std::make_unique<Timer>(server_.loop, [this] {
            pattern_due_ = true;
            server_.damage_whole();
            pattern_timer_->arm(int(std::lround(1000 / settings_.pattern_rate)));
        });
        pattern_timer_->arm(1);
    }
    // Reports come from the sensing thread: stderr takes whole lines from any thread.
    thread_ = std::make_unique<sensing::SensingThread>(
        config,
        [](const std::string& line) { std::fprintf(stderr, "bubbles: %s\n", line.c_str()); },
        projected);
    watch_ = std::make_unique<FdWatch>(server_.loop, thread_->notify_fd(), [this] { take(); });
}

void SensingFeed::take() {
    std::optional<sensing::MaskUpdate> update = thread_ ? thread_->take_mask() : std::nullopt;
    if (thread_) {
        // Laser dots and tracks, on the table: the sensing picture (the camera's, or the
        // calibrated table's) stretched over it, as the masks are.
        if (auto measured = thread_->take_laser_colour()) laser_colour_measured(*measured);
        const auto samples = thread_->take_laser_samples();
        laser_samples_ += samples.size();
        if (update && !update->mask.empty()) sensed_size_ = update->mask.size();
        const warp::Rect t = server_.table_box();
        for (const auto& sample : samples) {
            if (sample.picture.empty()) continue;
            const double sx = t.width() / sample.picture.width,
                         sy = t.height() / sample.picture.height;
            last_lasers_.clear();
            for (const auto& d : sample.dots)
                last_lasers_.push_back({t.x0 + d.x() * sx, t.y0 + d.y() * sy});
            std::vector<LaserPoint> points;
            for (const auto& k : sample.tracks)
                points.push_back({k.id, {t.x0 + k.at.x() * sx, t.y0 + k.at.y() * sy}, k.button});
            if (server_.lasers)
                server_.lasers->apply(LaserPointers::Source::camera, points, sample.arrived);
            last_tracking_ms_ = sample.tracking_ms;
        }
    }
    if (!update || !server_.table_layout) return;
    ++masks_taken_;
    // While the calibration patterns are shown the camera sees no stripes.
    if (calibration_) return;
    if (!shown_.empty() && shown_.size() == update->mask.size()) {
        cv::Mat1b changed;
        cv::compare(shown_, update->mask, changed, cv::CMP_NE);
        if (cv::countNonZero(changed) < negligible_change * double(changed.total())) return;
    }
    // Without a calibration the camera's picture is the table's: stretched over all of it.
    sensing::ObstacleMask mask{update->mask, server_.table_box()};
    server_.table_layout->set_obstacles(mask);
    shown_ = update->mask;
    ++masks_applied_;
    last_latency_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() -
                                                                 update->arrived)
                           .count();
}

std::string SensingFeed::calibrate_laser(sensing::LaserColour colour) {
    if (!thread_) return "sensing is off: there is no camera to see the laser";
    thread_->calibrate_laser_colour(colour);
    laser_colours_state_.clear();
    return {};
}

void SensingFeed::laser_colour_measured(const sensing::LaserColourMeasurement& m) {
    if (!m.direction) {
        laser_colours_state_ = m.state;
    } else {
        laser_colours_.of(m.colour) = *m.direction;
        std::error_code ec;
        std::filesystem::create_directories(state_dir(), ec);
        std::string error;
        const cv::Vec3f& d = *m.direction;
        char measured[96];
        std::snprintf(measured, sizeof measured, "%s: measured (%.2f, %.2f, %.2f)",
                      sensing::colour_name(m.colour), double(d[0]), double(d[1]), double(d[2]));
        laser_colours_state_ =
            sensing::save_laser_colours(laser_colours_, laser_colours_path_, error)
                ? std::string(measured) + ", written to " + laser_colours_path_
                : std::string(measured) + ", not kept: " + error;
    }
    std::fprintf(stderr, "bubbles: sensing: laser colour %s\n", laser_colours_state_.c_str());
}

std::string SensingFeed::calibrate(const std::string& path) {
    if (!thread_) return "sensing is off: there is no camera to calibrate";
    if (calibration_) return "a calibration is running already";
    if (path.empty()) return "calibrate wants the file to write";
    const warp::Rect t = server_.table_box();
    // Projector pixels of 3x3 output pixels: a camera of a third of the output's resolution
    // still resolves the finest pattern.
    const cv::Size grid(std::max(16, int(t.width() / 3)), std::max(16, int(t.height() / 3)));
    calibration_ = std::make_unique<CalibrationRun>(path, grid);
    calibration_state_ = calibration_->state();
    frame_asked_ = false;
    calibration_timer_->arm(1);
    return {};
}

void SensingFeed::step_calibration() {
    if (!calibration_ || !thread_) return;
    CalibrationRun& run = *calibration_;
    if (run.pattern()) {
        const uint64_t frames = thread_->status().frames;
        if (frame_asked_) {
            if (auto frame = thread_->take_requested_frame()) {
                run.picture(std::move(frame->image));
                frame_asked_ = false;
                server_.damage_whole(); // the next pattern
            }
        } else if (run.wants_picture(frames)) {
            thread_->request_frame();
            frame_asked_ = true;
        } else {
            server_.damage_whole(); // until the pattern has been drawn
        }
        calibration_state_ = run.state();
        calibration_timer_->arm(10);
        return;
    }
    if (!run.poll()) {
        calibration_state_ = run.state();
        calibration_timer_->arm(20);
        return;
    }
    calibration_state_ = run.state();
    std::fprintf(stderr, "bubbles: sensing: calibration %s\n",
                 run.result() ? ("written to " + run.path()).c_str() : calibration_state_.c_str());
    const bool ok = run.result().has_value();
    const std::string path = run.path();
    const std::string state = calibration_state_;
    {
        std::lock_guard lock(projected_mutex_);
        projected_.release();
    }
    server_.damage_whole();
    if (ok) {
        // From now on frames are warped onto the table by it (restart() ends this run).
        settings_.calibration = path;
        restart(true);
    } else {
        calibration_.reset();
    }
    calibration_state_ = state;
}

wlr_texture* SensingFeed::pattern_texture(wlr_renderer* renderer, int width, int height) {
    if (calibration_ && calibration_->pattern()) {
        if (calibration_texture_ && calibration_texture_index_ == calibration_->index() &&
            calibration_texture_size_ == cv::Size(width, height))
            return calibration_texture_;
        if (calibration_texture_) wlr_texture_destroy(calibration_texture_);
        cv::Mat1b big;
        cv::resize(*calibration_->pattern(), big, {width, height}, 0, 0, cv::INTER_NEAREST);
        cv::Mat bgrx;
        cv::cvtColor(big, bgrx, cv::COLOR_GRAY2BGRA);
        calibration_texture_ =
            wlr_texture_from_pixels(renderer, DRM_FORMAT_XRGB8888, uint32_t(bgrx.step),
                                    uint32_t(width), uint32_t(height), bgrx.data);
        calibration_texture_index_ = calibration_->index();
        calibration_texture_size_ = {width, height};
        return calibration_texture_;
    }
    if (pattern_texture_ && pattern_width_ == width && pattern_height_ == height)
        return pattern_texture_;
    if (pattern_texture_) wlr_texture_destroy(pattern_texture_);
    // The stripes' cosine profile, as the scanner's carrier expects it.
    std::vector<uint32_t> pixels(size_t(width) * size_t(height));
    const double k = 2 * M_PI / settings_.pattern_period;
    const double theta = settings_.stripe_orientation * M_PI / 180;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const double v = 0.5 + 0.45 * std::cos(k * (x * std::cos(theta) + y * std::sin(theta)));
            const uint32_t level = uint32_t(std::lround(255 * v));
            pixels[size_t(y) * size_t(width) + size_t(x)] =
                0xff000000u | (level << 16) | (level << 8) | level;
        }
    pattern_texture_ = wlr_texture_from_pixels(renderer, DRM_FORMAT_XRGB8888, uint32_t(width) * 4,
                                               uint32_t(width), uint32_t(height), pixels.data());
    pattern_width_ = width;
    pattern_height_ = height;
    return pattern_texture_;
}

void SensingFeed::pattern_shown(cv::Mat frame) {
    pattern_due_ = false;
    ++pattern_frames_;
    if (calibration_ && calibration_->pattern() && thread_)
        calibration_->drawn(thread_->status().frames);
    std::lock_guard lock(projected_mutex_);
    projected_ = std::move(frame);
}

cv::Mat SensingFeed::projected_picture() {
    std::lock_guard lock(projected_mutex_);
    return projected_; // shares the pixels: a new frame gets a new matrix
}

nlohmann::json SensingFeed::status() const {
    nlohmann::json out = {{"enabled", thread_ != nullptr}, {"source", settings_.camera}};
    if (!problem_.empty()) out["problem"] = problem_;
    if (!thread_) return out;
    out["calibrated"] = !settings_.calibration.empty();
    out["pattern"] = settings_.pattern == SensingSettings::Pattern::scan          ? "scan"
                     : settings_.pattern == SensingSettings::Pattern::interleaved ? "interleaved"
                                                                                  : "external";
    out["pattern_frames"] = pattern_frames_;
    out["laser_samples"] = laser_samples_;
    out["last_tracking_ms"] = last_tracking_ms_;
    out["scan"] = settings_.scan;
    if (!calibration_state_.empty()) out["calibration"] = calibration_state_;
    nlohmann::json dots = nlohmann::json::array();
    for (const auto& d : last_lasers_) dots.push_back({d.x(), d.y()});
    out["last_lasers"] = dots;
    const sensing::SensingStatus s = thread_->status();
    const auto rgb = [](const cv::Vec3f& c) {
        return nlohmann::json::array({double(c[0]), double(c[1]), double(c[2])});
    };
    out["laser_colours"] = {
        {"file", laser_colours_path_},
        {"red", rgb(laser_colours_.red)},
        {"green", rgb(laser_colours_.green)},
        {"calibration", s.laser_colour.empty() ? laser_colours_state_ : s.laser_colour}};
    out["source"] = s.source;
    out["running"] = s.running;
    out["problem"] = s.problem;
    out["ended"] = s.ended;
    out["frames"] = s.frames;
    out["fps"] = s.fps;
    out["last_scan_ms"] = s.last_scan_ms;
    out["last_mask_age"] = s.last_mask_age;
    out["last_frame_time"] = s.last_frame_time;
    out["masks_taken"] = masks_taken_;
    out["masks_applied"] = masks_applied_;
    out["last_latency_ms"] = last_latency_ms_;
    return out;
}

} // namespace bubbles
