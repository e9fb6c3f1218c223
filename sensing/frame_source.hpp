// Where camera frames come from: a V4L2 device, a video file, an image sequence or a single
// image (all through cv::VideoCapture or cv::imread), or the simulated tabletop.
#pragma once

#include "sensing/tabletop_sim.hpp"

#include <opencv2/core.hpp>

#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace bubbles::sensing {

struct Frame {
    cv::Mat image;                 // BGR or grey, 8-bit
    double time = 0;               // seconds since the source opened
    std::optional<SimFrame> truth; // the simulator's truth, for tests and debugging
};

class FrameSource {
public:
    virtual ~FrameSource() = default;
    // The next frame, waiting for it as a camera does; nullopt with the reason when the
    // source has ended or failed (a device gone, a file at its end).
    virtual std::optional<Frame> next(std::string& error) = 0;
    virtual std::string name() const = 0;
    // A file (a video, an image sequence) plays once: its end is final, not a fault.
    virtual bool finite() const { return false; }
    // The frame rate its frames' times count by (a file's, the simulator's), or 0 for a camera,
    // whose frames are timed by the clock.
    virtual double rate() const { return 0; }
};

// What the projector shows now (the compositor's output with the stripes in it, for the
// simulator's camera to look at); an empty image means the stripe pattern alone.
using ProjectedImage = std::function<cv::Mat()>;

// "sim:SCENE.json", "/dev/videoN" (or a device number), a video file, an image sequence
// ("frame_%04d.png") or an image file; null with a one-line error when it cannot be opened.
// realtime paces files and the simulator at their frame rate, as a camera would be; rate,
// when above 0, is the frame rate of video files and image sequences (30 when a file does
// not say). Frames of files and the simulator are timed by their rate, a camera's by the
// clock.
std::unique_ptr<FrameSource> open_frame_source(const std::string& spec, bool realtime,
                                               std::string& error, ProjectedImage projected = {},
                                               double rate = 0);

} // namespace bubbles::sensing
