// The sensing thread at work in the compositor: started from the configuration, its masks
// taken on the main loop (its eventfd is watched there, so nothing waits for the camera) and
// handed to the layout engine as obstacles, shadows included, so that bubbles keep off
// clutter and the shadows of hands (paper 5.3).
#pragma once

#include "compositor/config/config.hpp"
#include "compositor/util/fd_watch.hpp"
#include "sensing/sensing_thread.hpp"

#include <nlohmann/json.hpp>

#include <memory>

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

private:
    void take();
    Server& server_;
    SensingSettings settings_;
    std::unique_ptr<sensing::SensingThread> thread_;
    std::unique_ptr<FdWatch> watch_;
    cv::Mat1b shown_;     // the mask the layout engine has
    std::string problem_; // why sensing is off though a camera is configured
    uint64_t masks_taken_ = 0, masks_applied_ = 0;
    double last_latency_ms_ = 0; // from the frame's arrival to the layout engine having it
};

} // namespace bubbles
