#include "sensing_thread.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <stdexcept>

namespace bubbles::sensing {

namespace {
using steady = std::chrono::steady_clock;
}

SensingThread::SensingThread(SensingConfig config, Report report, ProjectedImage projected)
    : config_(std::move(config))
    , report_(std::move(report))
    , projected_(std::move(projected))
    , scanner_(config_.scan) {
    notify_fd_ = eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
    if (notify_fd_ < 0) throw std::runtime_error("cannot make an eventfd");
    status_.source = config_.source;
    status_.problem = "starting";
    thread_ = std::thread([this] { run(); });
}

SensingThread::~SensingThread() {
    stopping_ = true;
    thread_.join();
    close(notify_fd_);
}

std::optional<MaskUpdate> SensingThread::take_mask() {
    uint64_t count = 0;
    (void)!read(notify_fd_, &count, sizeof count);
    std::lock_guard lock(mutex_);
    return std::exchange(newest_, std::nullopt);
}

std::optional<Frame> SensingThread::take_requested_frame() {
    std::lock_guard lock(mutex_);
    return std::exchange(requested_, std::nullopt);
}

std::vector<LaserSample> SensingThread::take_laser_samples() {
    std::lock_guard lock(mutex_);
    std::vector<LaserSample> out(std::make_move_iterator(lasers_.begin()),
                                 std::make_move_iterator(lasers_.end()));
    lasers_.clear();
    return out;
}

SensingStatus SensingThread::status() const {
    std::lock_guard lock(mutex_);
    SensingStatus s = status_;
    if (published_ != steady::time_point{})
        s.last_mask_age = std::chrono::duration<double>(steady::now() - published_).count();
    return s;
}

bool SensingThread::wait_unless_stopped(double seconds) {
    const auto until = steady::now() + std::chrono::duration_cast<steady::duration>(
                                           std::chrono::duration<double>(seconds));
    while (!stopping_ && steady::now() < until)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    return !stopping_;
}

void SensingThread::run() {
    std::unique_ptr<FrameSource> source;
    // Each problem is reported when it differs from the last one reported, and the source's
    // return once after it: a file that keeps ending says so once.
    std::string reported;
    bool recovery_due = false;
    double retry = config_.first_retry;
    uint64_t frames = 0;
    const auto trouble = [&](const std::string& why) {
        {
            std::lock_guard lock(mutex_);
            status_.running = false;
            status_.problem = why;
            status_.fps = 0;
        }
        if (why != reported) {
            if (report_) report_("sensing: " + why + "; trying again");
            reported = why;
            recovery_due = true;
        }
    };
    while (!stopping_) {
        std::string error;
        if (!source) {
            source = open_frame_source(config_.source, config_.realtime, error, projected_);
            if (!source) {
                trouble(error);
                if (!wait_unless_stopped(retry)) break;
                retry = std::min(retry * 2, config_.last_retry);
                continue;
            }
        }
        std::optional<Frame> frame = source->next(error);
        if (!frame) {
            source.reset();
            trouble(error);
            if (!wait_unless_stopped(retry)) break;
            retry = std::min(retry * 2, config_.last_retry);
            continue;
        }
        const auto arrived = steady::now();
        if (frame_requested_.exchange(false)) {
            std::lock_guard lock(mutex_);
            requested_ = Frame{frame->image.clone(), frame->time, std::nullopt};
        }
        if (recovery_due) {
            if (report_) report_("sensing: " + source->name() + " gives frames again");
            recovery_due = false;
        }
        retry = config_.first_retry;
        MaskUpdate update;
        update.mask = scanner_.scan(
            config_.calibration ? to_table(*config_.calibration, frame->image) : frame->image);
        update.frame = ++frames;
        update.frame_time = frame->time;
        update.arrived = arrived;
        update.scan_ms = std::chrono::duration<double, std::milli>(steady::now() - arrived).count();
        {
            std::lock_guard lock(mutex_);
            status_.running = true;
            status_.problem.clear();
            status_.source = source->name();
            status_.frames = frames;
            status_.last_scan_ms = update.scan_ms;
            status_.last_frame_time = update.frame_time;
            const auto now = steady::now();
            if (fps_window_start_ == steady::time_point{}) fps_window_start_ = now;
            ++fps_window_frames_;
            const double window = std::chrono::duration<double>(now - fps_window_start_).count();
            if (window >= 1.0) {
                status_.fps = double(fps_window_frames_) / window;
                fps_window_start_ = now;
                fps_window_frames_ = 0;
            }
            published_ = now;
            newest_ = std::move(update);
        }
        const uint64_t one = 1;
        (void)!write(notify_fd_, &one, sizeof one);
        // The laser dots after the mask is out, so that looking for them adds nothing to the
        // mask's way to the layout engine; their sample follows behind the same eventfd.
        std::optional<LaserSample> laser;
        if (config_.find_lasers) {
            const std::vector<LaserDot> dots = find_laser_dots(frame->image, config_.lasers);
            if (!dots.empty()) {
                laser = LaserSample{frames, frame->time, arrived, {}};
                std::vector<cv::Point2d> points, mapped;
                for (const LaserDot& d : dots) points.emplace_back(d.at.x(), d.at.y());
                if (config_.calibration)
                    cv::perspectiveTransform(points, mapped,
                                             cv::Mat(config_.calibration->camera_to_table));
                else
                    mapped = points;
                for (const auto& p : mapped) laser->dots.push_back({p.x, p.y});
            }
        }
        if (laser) {
            {
                std::lock_guard lock(mutex_);
                lasers_.push_back(std::move(*laser));
                ++status_.laser_samples;
                if (lasers_.size() > max_queued_lasers) {
                    lasers_.pop_front();
                    ++status_.laser_samples_dropped;
                }
            }
            (void)!write(notify_fd_, &one, sizeof one);
        }
    }
}

} // namespace bubbles::sensing
