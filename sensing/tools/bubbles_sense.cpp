// bubbles-sense: the sensing library for offline work and debugging.
//   bubbles-sense scan --input IMAGE|VIDEO|DEVICE --period PX --orientation DEG
//                      --out MASK.png [--phase RAD] [--debug-dir DIR]
// Without a calibration the camera image is taken as table space; the stripes' period and
// orientation are in camera pixels and degrees (0: the intensity varies along x). The mask
// is white where the surface is not admissible; with --phase, also where the stripes are
// shifted by more than RAD (a flat raised object). Bad input: one line on stderr, exit 2.
#include "sensing/surface_scanner.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <string>

namespace {

int fail(const std::string& message) {
    std::fprintf(stderr, "bubbles-sense: %s\n", message.c_str());
    return 2;
}

bool number(const std::string& text, double& out) {
    char* end = nullptr;
    out = std::strtod(text.c_str(), &end);
    return !text.empty() && end == text.c_str() + text.size() && std::isfinite(out);
}

// One frame of the input: an image file, or the first frame of a video file or camera
// device (/dev/videoN).
cv::Mat first_frame(const std::string& input, std::string& error) {
    std::error_code ec;
    if (!std::filesystem::exists(input, ec)) {
        error = input + ": no such file or device";
        return {};
    }
    cv::Mat frame;
    try {
        frame = cv::imread(input, cv::IMREAD_GRAYSCALE);
        if (frame.empty()) {
            cv::VideoCapture capture(input);
            if (capture.isOpened()) capture.read(frame);
        }
    } catch (const cv::Exception&) {
        frame.release();
    }
    if (frame.empty()) error = input + ": not an image, a video or a camera that gives frames";
    return frame;
}

int scan(const std::map<std::string, std::string>& options) {
    for (const auto& [key, value] : options)
        if (key != "--input" && key != "--period" && key != "--orientation" && key != "--out" &&
            key != "--debug-dir" && key != "--phase")
            return fail("scan does not know " + key);
    for (const char* required : {"--input", "--period", "--orientation", "--out"})
        if (!options.count(required)) return fail(std::string("scan needs ") + required);
    double period = 0, orientation = 0;
    if (!number(options.at("--period"), period) || period < 2 || period > 1000)
        return fail("--period wants a number of pixels from 2 to 1000, not '" +
                    options.at("--period") + "'");
    if (!number(options.at("--orientation"), orientation))
        return fail("--orientation wants a number of degrees, not '" + options.at("--orientation") +
                    "'");
    double phase = 0;
    if (options.count("--phase") &&
        (!number(options.at("--phase"), phase) || phase < 0 || phase > CV_PI))
        return fail("--phase wants radians from 0 to 3.14, not '" + options.at("--phase") + "'");
    std::string error;
    const cv::Mat frame = first_frame(options.at("--input"), error);
    if (frame.empty()) return fail(error);
    bubbles::sensing::ScanParams params;
    params.period = period;
    params.orientation = orientation;
    params.phase_threshold = phase;
    const bubbles::sensing::SurfaceScanner scanner(params);
    const cv::Mat1b mask = scanner.scan(frame);
    try {
        if (!cv::imwrite(options.at("--out"), mask))
            return fail(options.at("--out") + ": cannot be written");
        if (options.count("--debug-dir")) {
            const std::filesystem::path dir = options.at("--debug-dir");
            std::error_code ec;
            std::filesystem::create_directories(dir, ec);
            cv::Mat1b response;
            scanner.response(frame).convertTo(response, CV_8U, 127.5); // 2 (twice typical) is white
            if (!cv::imwrite((dir / "response.png").string(), response) ||
                !cv::imwrite((dir / "mask.png").string(), mask))
                return fail(dir.string() + ": cannot be written");
        }
    } catch (const cv::Exception&) {
        return fail(options.at("--out") + ": cannot be written");
    }
    std::printf("%s: %dx%d, %.1f%% not admissible\n", options.at("--out").c_str(), mask.cols,
                mask.rows, 100.0 * cv::countNonZero(mask) / mask.total());
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    const std::string usage =
        "usage: bubbles-sense scan --input IMAGE|VIDEO|DEVICE --period PX --orientation DEG "
        "--out MASK.png [--phase RAD] [--debug-dir DIR]";
    if (argc < 2) return fail(usage);
    const std::string command = argv[1];
    if (command == "--help" || command == "-h") {
        std::printf("%s\n", usage.c_str());
        return 0;
    }
    std::map<std::string, std::string> options;
    for (int i = 2; i < argc; i += 2) {
        const std::string key = argv[i];
        if (key.rfind("--", 0) != 0 || i + 1 >= argc) return fail(usage);
        options[key] = argv[i + 1];
    }
    if (command == "scan") return scan(options);
    return fail("unknown command '" + command + "' (" + usage + ")");
}
