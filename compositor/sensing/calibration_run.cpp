#include "calibration_run.hpp"

#include <chrono>

namespace bubbles {

CalibrationRun::CalibrationRun(std::string path, cv::Size grid)
    : path_(std::move(path))
    , grid_(grid)
    , patterns_(sensing::calibration_patterns(grid)) {}

const cv::Mat1b* CalibrationRun::pattern() const {
    return pictures_.size() < patterns_.size() ? &patterns_[pictures_.size()] : nullptr;
}

void CalibrationRun::drawn(uint64_t frame) {
    if (!drawn_at_) drawn_at_ = frame;
}

bool CalibrationRun::wants_picture(uint64_t frame) const {
    // The frame under way when the pattern appeared may have begun before it: the one after
    // next has surely seen it.
    return pattern() && drawn_at_ && frame >= *drawn_at_ + 2;
}

void CalibrationRun::picture(cv::Mat image) {
    if (!pattern()) return;
    pictures_.push_back(std::move(image));
    drawn_at_.reset();
    if (!pattern())
        decoding_ = std::async(std::launch::async, [pictures = pictures_, grid = grid_] {
            std::string error;
            auto c = sensing::calibrate(pictures, grid, error);
            return std::make_pair(std::move(c), error);
        });
}

bool CalibrationRun::poll() {
    if (finished_) return true;
    if (!decoding_.valid() ||
        decoding_.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
        return false;
    auto [c, error] = decoding_.get();
    result_ = std::move(c);
    error_ = error;
    if (result_ && !sensing::save_calibration(*result_, path_, error_)) result_.reset();
    finished_ = true;
    return true;
}

std::string CalibrationRun::state() const {
    if (finished_) return result_ ? "done" : "failed: " + error_;
    if (pattern())
        return "showing pattern " + std::to_string(index() + 1) + " of " + std::to_string(count());
    return "decoding";
}

} // namespace bubbles
