#include "sensing_thread.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <poll.h>

#include <cmath>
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
    , scanner_(config_.scan)
    , detector_(config_.lasers)
    , tracker_(config_.tracking) {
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

void SensingThread::calibrate_laser_colour(LaserColour colour) {
    // A second of frames with the dot; given up after five without.
    const int second = int(std::lround(config_.tracking.rate));
    std::lock_guard lock(mutex_);
    colour_sampler_.emplace(colour, second, 5 * second);
    colour_measured_.reset();
    status_.laser_colour = colour_sampler_->state();
}

std::optional<LaserColourMeasurement> SensingThread::take_laser_colour() {
    std::lock_guard lock(mutex_);
    return std::exchange(colour_measured_, std::nullopt);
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

void SensingThread::measure_colour(const std::vector<LaserDot>& dots) {
    std::lock_guard lock(mutex_);
    if (!colour_sampler_) return;
    const bool done = colour_sampler_->add(dots);
    status_.laser_colour = colour_sampler_->state();
    if (!done) return;
    LaserColourMeasurement m{colour_sampler_->colour(), colour_sampler_->result(),
                             colour_sampler_->state()};
    if (m.direction) {
        LaserColours colours = detector_.params().colours;
        colours.of(m.colour) = *m.direction;
        detector_.set_colours(colours);
    }
    colour_measured_ = m;
    colour_sampler_.reset();
    status_.laser_colour.clear();
    // Said at once, even with no dot on the table to bring a sample.
    const uint64_t one = 1;
    (void)!write(notify_fd_, &one, sizeof one);
}

void SensingThread::run() {
    std::unique_ptr<FrameSource> source;
    // Each problem is reported when it differs from the last one reported, and the source's
    // return once after it: a file that keeps ending says so once.
    std::string reported;
    bool recovery_due = false;
    double retry = config_.first_retry;
    uint64_t frames = 0;
    bool had_tracks = false;
    const auto trouble = [&](const std::string& why, bool final = false) {
        {
            std::lock_guard lock(mutex_);
            status_.running = false;
            status_.problem = why;
            status_.fps = 0;
        }
        if (why != reported) {
            if (report_) report_("sensing: " + why + (final ? "" : "; trying again"));
            reported = why;
            recovery_due = true;
        }
    };
    while (!stopping_) {
        std::string error;
        if (!source) {
            source = open_frame_source(config_.source, config_.realtime, error, projected_,
                                       config_.rate);
            if (!source) {
                trouble(error);
                {
                    std::lock_guard lock(mutex_);
                    ++status_.failed_opens;
                }
                if (!wait_unless_stopped(retry)) break;
                retry = std::min(retry * 2, config_.last_retry);
                continue;
            }
        }
        std::optional<Frame> frame = source->next(error);
        if (!frame && source->finite()) {
            // A file plays once: its end is said once, and it is not opened again.
            trouble(error, true);
            {
                std::lock_guard lock(mutex_);
                status_.ended = true;
            }
            while (wait_unless_stopped(1)) {
            }
            break;
        }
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
        // The lasers first: a pointer's latency is what a person feels, and finding and
        // tracking dots takes a fraction of what a scan does.
        if (config_.find_lasers) {
            const auto started = steady::now();
            std::vector<LaserDot> dots = detector_.find(frame->image);
            measure_colour(dots);
            if (config_.calibration && !dots.empty()) {
                std::vector<cv::Point2d> points, mapped;
                for (const LaserDot& d : dots) points.emplace_back(d.at.x(), d.at.y());
                mapped = map_to_table(*config_.calibration, points);
                for (size_t i = 0; i < dots.size(); ++i) dots[i].at = {mapped[i].x, mapped[i].y};
            }
            std::vector<LaserTrack> tracks = tracker_.update(dots, frame->time);
            // The frame after the last track went is a sample too: it says they are gone.
            const bool had = had_tracks;
            had_tracks = !tracks.empty();
            if (!dots.empty() || !tracks.empty() || had) {
                LaserSample laser{frames + 1, frame->time, arrived, {}, std::move(tracks), {}, 0};
                for (const LaserDot& d : dots) laser.dots.push_back(d.at);
                laser.picture =
                    config_.calibration ? config_.calibration->table : frame->image.size();
                laser.tracking_ms =
                    std::chrono::duration<double, std::milli>(steady::now() - started).count();
                {
                    std::lock_guard lock(mutex_);
                    lasers_.push_back(std::move(laser));
                    ++status_.laser_samples;
                    if (lasers_.size() > max_queued_lasers) {
                        lasers_.pop_front();
                        ++status_.laser_samples_dropped;
                    }
                }
                const uint64_t one = 1;
                (void)!write(notify_fd_, &one, sizeof one);
            }
        }
        MaskUpdate update;
        if (config_.scan_surface)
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
            if (config_.scan_surface) {
                published_ = now;
                newest_ = std::move(update);
            }
        }
        if (config_.scan_surface) {
            const uint64_t one = 1;
            (void)!write(notify_fd_, &one, sizeof one);
        }
    }
}

} // namespace bubbles::sensing
