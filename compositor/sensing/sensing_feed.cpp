#include "sensing_feed.hpp"

#include "compositor/layout/table_layout.hpp"
#include "compositor/server.hpp"

#include <opencv2/core.hpp>

#include <cstdio>

namespace bubbles {

namespace {

// Sensor noise changes a few pixels of every mask; fewer changed pixels than this are no
// news, so that a still table lets the layout engine sleep.
constexpr double negligible_change = 0.0005; // of the mask's pixels

} // namespace

SensingFeed::SensingFeed(Server& server)
    : server_(server) {}

SensingFeed::~SensingFeed() {
    watch_.reset();
    thread_.reset();
}

void SensingFeed::configure(const SensingSettings& settings) {
    if (settings == settings_ && (thread_ || settings.camera.empty())) return;
    const bool had_camera = !settings_.camera.empty();
    settings_ = settings;
    problem_.clear();
    watch_.reset();
    thread_.reset();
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
    // Reports come from the sensing thread: stderr takes whole lines from any thread.
    thread_ = std::make_unique<sensing::SensingThread>(config, [](const std::string& line) {
        std::fprintf(stderr, "bubbles: %s\n", line.c_str());
    });
    watch_ = std::make_unique<FdWatch>(server_.loop, thread_->notify_fd(), [this] { take(); });
}

void SensingFeed::take() {
    std::optional<sensing::MaskUpdate> update = thread_ ? thread_->take_mask() : std::nullopt;
    if (!update || !server_.table_layout) return;
    ++masks_taken_;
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

nlohmann::json SensingFeed::status() const {
    nlohmann::json out = {{"enabled", thread_ != nullptr}, {"source", settings_.camera}};
    if (!problem_.empty()) out["problem"] = problem_;
    if (!thread_) return out;
    out["calibrated"] = !settings_.calibration.empty();
    const sensing::SensingStatus s = thread_->status();
    out["source"] = s.source;
    out["running"] = s.running;
    out["problem"] = s.problem;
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
