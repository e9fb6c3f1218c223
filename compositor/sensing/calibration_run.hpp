// A calibration run by the compositor: it shows each Gray-code pattern in turn (as pattern
// frames), takes the camera's picture of each once the camera has surely seen it, and decodes
// them on a worker thread, so that the main loop never waits for either.
#pragma once

#include "sensing/calibration.hpp"

#include <future>
#include <optional>
#include <string>
#include <vector>

namespace bubbles {

class CalibrationRun {
public:
    // grid: the projector pixels the patterns are made of (each drawn as a block of output
    // pixels, so that the camera can resolve the finest pattern).
    CalibrationRun(std::string path, cv::Size grid);

    const std::string& path() const { return path_; }
    cv::Size grid() const { return grid_; }
    // The pattern to show now, its index; null once every picture is taken.
    const cv::Mat1b* pattern() const;
    size_t index() const { return pictures_.size(); }
    size_t count() const { return patterns_.size(); }

    // The pattern now shown was drawn; frame is the camera's frame count at that moment.
    void drawn(uint64_t frame);
    // Whether the camera has surely taken a frame since (two frames later).
    bool wants_picture(uint64_t frame) const;
    // The camera's picture of the pattern now shown (taken after wants_picture).
    void picture(cv::Mat image);

    // Decoding, on a worker once every picture is there; true when it has finished.
    bool poll();
    // After poll() answered true: the calibration, or nullopt with the reason.
    const std::optional<sensing::Calibration>& result() const { return result_; }
    const std::string& error() const { return error_; }
    std::string state() const;

private:
    std::string path_;
    cv::Size grid_;
    std::vector<cv::Mat1b> patterns_;
    std::vector<cv::Mat> pictures_;
    std::optional<uint64_t> drawn_at_;
    std::future<std::pair<std::optional<sensing::Calibration>, std::string>> decoding_;
    bool finished_ = false;
    std::optional<sensing::Calibration> result_;
    std::string error_;
};

} // namespace bubbles
