#include "frame_source.hpp"

#include <chrono>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <thread>

namespace bubbles::sensing {

namespace {

using steady = std::chrono::steady_clock;

double seconds_since(steady::time_point start) {
    return std::chrono::duration<double>(steady::now() - start).count();
}

// Waits until `due` seconds after start, when pacing.
void pace(bool realtime, steady::time_point start, double due) {
    if (realtime)
        std::this_thread::sleep_until(start + std::chrono::duration_cast<steady::duration>(
                                                  std::chrono::duration<double>(due)));
}

class SimulatedSource : public FrameSource {
public:
    SimulatedSource(std::string path, SimScene scene, bool realtime, ProjectedImage projected)
        : path_(std::move(path))
        , sim_(std::move(scene))
        , realtime_(realtime)
        , projected_(std::move(projected)) {}
    std::optional<Frame> next(std::string&) override {
        // Frame k shows the scene at k / fps, paced to the wall clock when real time: a
        // machine that falls behind sees the scene late, never with frames left out, so that
        // a scene plays the same on a loaded machine as on an idle one (a blink of three
        // frames is three frames).
        const double t = double(count_) / sim_.scene().fps;
        pace(realtime_, start_, t);
        ++count_;
        Frame f;
        SimFrame s = sim_.render(t, projected_ ? projected_() : cv::Mat());
        f.image = s.camera;
        f.time = s.time;
        f.truth = std::move(s);
        return f;
    }
    std::string name() const override { return "sim:" + path_; }
    double rate() const override { return sim_.scene().fps; }

private:
    std::string path_;
    TabletopSimulator sim_;
    bool realtime_;
    ProjectedImage projected_;
    steady::time_point start_ = steady::now();
    long count_ = 0;
};

class StillSource : public FrameSource {
public:
    StillSource(std::string path, cv::Mat image, bool realtime)
        : path_(std::move(path))
        , image_(std::move(image))
        , realtime_(realtime) {}
    std::optional<Frame> next(std::string&) override {
        // A still image is a camera that always sees the same: 30 frames a second.
        pace(realtime_, start_, double(count_++) / 30);
        return Frame{image_, seconds_since(start_), std::nullopt};
    }
    std::string name() const override { return path_; }

private:
    std::string path_;
    cv::Mat image_;
    bool realtime_;
    steady::time_point start_ = steady::now();
    long count_ = 0;
};

class CaptureSource : public FrameSource {
public:
    CaptureSource(std::string spec, std::unique_ptr<cv::VideoCapture> capture, bool is_file,
                  bool realtime, double rate)
        : spec_(std::move(spec))
        , capture_(std::move(capture))
        , is_file_(is_file)
        , realtime_(realtime) {
        const double fps = capture_->get(cv::CAP_PROP_FPS);
        fps_ = rate > 0 ? rate : fps > 0 && fps < 1000 ? fps : 30;
    }
    bool finite() const override { return is_file_; }
    double rate() const override { return is_file_ ? fps_ : 0; }
    std::optional<Frame> next(std::string& error) override {
        if (is_file_) pace(realtime_, start_, double(count_) / fps_);
        cv::Mat image;
        bool ok = false;
        try {
            ok = capture_->read(image);
        } catch (const cv::Exception& e) {
            error = spec_ + ": " + e.what();
            return std::nullopt;
        }
        if (!ok || image.empty()) {
            error =
                is_file_ ? spec_ + ": the file has ended" : spec_ + ": the camera gives no frames";
            return std::nullopt;
        }
        const double time = is_file_ ? double(count_) / fps_ : seconds_since(start_);
        ++count_;
        return Frame{image, time, std::nullopt};
    }
    std::string name() const override { return spec_; }

private:
    std::string spec_;
    std::unique_ptr<cv::VideoCapture> capture_;
    bool is_file_, realtime_;
    double fps_ = 30;
    steady::time_point start_ = steady::now();
    long count_ = 0;
};

} // namespace

std::unique_ptr<FrameSource> open_frame_source(const std::string& spec, bool realtime,
                                               std::string& error, ProjectedImage projected,
                                               double rate) {
    if (spec.rfind("sim:", 0) == 0) {
        const std::string path = spec.substr(4);
        auto scene = load_scene(path, error);
        if (!scene) return nullptr;
        return std::make_unique<SimulatedSource>(path, std::move(*scene), realtime,
                                                 std::move(projected));
    }
    const bool device =
        spec.rfind("/dev/video", 0) == 0 ||
        (!spec.empty() && spec.find_first_not_of("0123456789") == std::string::npos);
    const bool sequence = spec.find('%') != std::string::npos;
    // An image sequence has no rate of its own (OpenCV says 25 for any): 30 unless given.
    if (sequence && rate <= 0) rate = 30;
    std::error_code ec;
    if (!device && !sequence && !std::filesystem::exists(spec, ec)) {
        error = spec + ": no such file or device";
        return nullptr;
    }
    try {
        if (!device && !sequence) {
            cv::Mat still = cv::imread(spec, cv::IMREAD_COLOR);
            if (!still.empty()) return std::make_unique<StillSource>(spec, still, realtime);
        }
        auto capture = std::make_unique<cv::VideoCapture>();
        const bool opened = device && spec.find_first_not_of("0123456789") == std::string::npos
                                ? capture->open(std::stoi(spec), cv::CAP_V4L2)
                                : capture->open(spec, device ? cv::CAP_V4L2 : cv::CAP_ANY);
        if (!opened) {
            error = spec + ": not an image, a video or a camera that opens";
            return nullptr;
        }
        return std::make_unique<CaptureSource>(spec, std::move(capture), !device, realtime, rate);
    } catch (const cv::Exception& e) {
        error = spec + ": " + e.what();
        return nullptr;
    }
}

} // namespace bubbles::sensing
