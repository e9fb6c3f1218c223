// bubbles-sense: the sensing library for offline work and debugging.
//   bubbles-sense scan --input IMAGE|VIDEO|DEVICE|sim:SCENE.json
//                      (--calibration FILE | --period PX --orientation DEG)
//                      --out MASK.png [--phase RAD] [--debug-dir DIR]
//   bubbles-sense simulate --scene SCENE.json --out DIR [--frames N]
//   bubbles-sense patterns --table WxH --out DIR
//   bubbles-sense track --input DIR/f%04d.png|VIDEO|DEVICE|sim:SCENE.json
//                       [--calibration FILE] [--colours FILE] [--rate FPS] [--frames N]
//                       --out TRACK.csv
//   bubbles-sense calibrate --input sim:SCENE.json|DIR --table WxH --out CALIB.json
// Without a calibration the camera image is taken as table space; the stripes' period and
// orientation are in camera pixels and degrees (0: the intensity varies along x). The mask
// is white where the surface is not admissible; with --phase, also where the stripes are
// shifted by more than RAD (a flat raised object). Bad input: one line on stderr, exit 2.
#include "sensing/calibration.hpp"
#include "sensing/frame_source.hpp"
#include "sensing/laser_detector.hpp"
#include "sensing/laser_tracker.hpp"
#include "sensing/surface_scanner.hpp"
#include "sensing/tabletop_sim.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <optional>
#include <set>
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

// "WxH", 16 to 8192 each.
bool table_size(const std::string& text, cv::Size& out) {
    int w = 0, h = 0;
    char tail = 0;
    if (std::sscanf(text.c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < 16 || h < 16 || w > 8192 ||
        h > 8192)
        return false;
    out = cv::Size(w, h);
    return true;
}

// One frame of the input: an image file, the first frame of a video file or camera device
// (/dev/videoN), or of a simulated scene (sim:SCENE.json).
cv::Mat first_frame(const std::string& input, std::string& error) {
    auto source = bubbles::sensing::open_frame_source(input, false, error);
    if (!source) return {};
    auto frame = source->next(error);
    if (!frame || frame->image.empty()) {
        if (error.empty()) error = input + ": gives no frame";
        return {};
    }
    return frame->image;
}

// calibrate --input sim:SCENE.json|DIR --table WxH --out CALIB.json: the Gray-code patterns'
// pictures, taken by the simulated camera or found in DIR as picture_NN.png (in the order
// `patterns` writes them), decoded into the camera→table homography.
int calibrate_command(const std::map<std::string, std::string>& options) {
    for (const auto& [key, value] : options)
        if (key != "--input" && key != "--table" && key != "--out")
            return fail("calibrate does not know " + key);
    for (const char* required : {"--input", "--table", "--out"})
        if (!options.count(required)) return fail(std::string("calibrate needs ") + required);
    cv::Size table;
    if (!table_size(options.at("--table"), table))
        return fail("--table wants WxH (16 to 8192), not '" + options.at("--table") + "'");
    const std::string input = options.at("--input");
    const auto patterns = bubbles::sensing::calibration_patterns(table);
    std::vector<cv::Mat> pictures;
    std::string error;
    if (input.rfind("sim:", 0) == 0) {
        auto scene = bubbles::sensing::load_scene(input.substr(4), error);
        if (!scene) return fail(error);
        scene->objects.clear(); // calibration is done on the bare table
        const bubbles::sensing::TabletopSimulator sim(*scene);
        for (const auto& p : patterns) pictures.push_back(sim.render(0, p).camera);
    } else {
        for (size_t i = 0; i < patterns.size(); ++i) {
            char name[48];
            std::snprintf(name, sizeof name, "picture_%02zu.png", i);
            const std::string path = (std::filesystem::path(input) / name).string();
            cv::Mat picture = cv::imread(path, cv::IMREAD_GRAYSCALE);
            if (picture.empty()) return fail(path + ": missing or not an image");
            pictures.push_back(picture);
        }
    }
    const auto c = bubbles::sensing::calibrate(pictures, table, error);
    if (!c) return fail(error);
    if (!bubbles::sensing::save_calibration(*c, options.at("--out"), error)) return fail(error);
    std::printf("%s: %d projector pixels decoded, residual %.3f table pixels\n",
                options.at("--out").c_str(), c->pairs, c->residual);
    return 0;
}

// patterns --table WxH --out DIR: the pictures to project for calibration, pattern_NN.png.
int patterns_command(const std::map<std::string, std::string>& options) {
    for (const auto& [key, value] : options)
        if (key != "--table" && key != "--out") return fail("patterns does not know " + key);
    for (const char* required : {"--table", "--out"})
        if (!options.count(required)) return fail(std::string("patterns needs ") + required);
    cv::Size table;
    if (!table_size(options.at("--table"), table))
        return fail("--table wants WxH (16 to 8192), not '" + options.at("--table") + "'");
    const std::filesystem::path dir = options.at("--out");
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    const auto patterns = bubbles::sensing::calibration_patterns(table);
    for (size_t i = 0; i < patterns.size(); ++i) {
        char name[48];
        std::snprintf(name, sizeof name, "pattern_%02zu.png", i);
        if (!cv::imwrite((dir / name).string(), patterns[i]))
            return fail(dir.string() + ": cannot be written");
    }
    std::printf("%s: %zu patterns to project in turn; photograph each as picture_NN.png\n",
                dir.c_str(), patterns.size());
    return 0;
}

// simulate --scene FILE --out DIR [--frames N]: the simulated camera's frames and their truth.
int simulate(const std::map<std::string, std::string>& options) {
    for (const auto& [key, value] : options)
        if (key != "--scene" && key != "--out" && key != "--frames")
            return fail("simulate does not know " + key);
    for (const char* required : {"--scene", "--out"})
        if (!options.count(required)) return fail(std::string("simulate needs ") + required);
    double frames = 1;
    if (options.count("--frames") && (!number(options.at("--frames"), frames) || frames < 1 ||
                                      frames > 100000 || frames != std::floor(frames)))
        return fail("--frames wants a whole number from 1 to 100000, not '" +
                    options.at("--frames") + "'");
    std::string error;
    const auto scene = bubbles::sensing::load_scene(options.at("--scene"), error);
    if (!scene) return fail(error);
    const std::filesystem::path dir = options.at("--out");
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    const bubbles::sensing::TabletopSimulator sim(*scene);
    std::string lasers = "[";
    for (int i = 0; i < int(frames); ++i) {
        const double t = i / scene->fps;
        const auto f = sim.render(t);
        char name[32];
        std::snprintf(name, sizeof name, "%04d.png", i);
        try {
            if (!cv::imwrite((dir / ("camera_" + std::string(name))).string(), f.camera) ||
                !cv::imwrite((dir / ("truth_" + std::string(name))).string(), f.truth))
                return fail(dir.string() + ": cannot be written");
        } catch (const cv::Exception&) {
            return fail(dir.string() + ": cannot be written");
        }
        lasers += std::string(i ? "," : "") + "{\"frame\":" + std::to_string(i) +
                  ",\"time\":" + std::to_string(t) + ",\"lasers\":[";
        for (size_t k = 0; k < f.lasers.size(); ++k)
            lasers += std::string(k ? "," : "") + "[" + std::to_string(f.lasers[k].x()) + "," +
                      std::to_string(f.lasers[k].y()) + "]";
        lasers += "]}";
    }
    lasers += "]\n";
    if (FILE* out = std::fopen((dir / "truth.json").c_str(), "w")) {
        std::fputs(lasers.c_str(), out);
        std::fclose(out);
    } else {
        return fail(dir.string() + ": cannot be written");
    }
    std::printf("%s: %d frames of %dx%d, truth in truth_*.png and truth.json\n", dir.c_str(),
                int(frames), scene->camera_width, scene->camera_height);
    return 0;
}

int scan(const std::map<std::string, std::string>& options) {
    for (const auto& [key, value] : options)
        if (key != "--input" && key != "--period" && key != "--orientation" && key != "--out" &&
            key != "--debug-dir" && key != "--phase" && key != "--calibration")
            return fail("scan does not know " + key);
    // With a calibration the picture is warped onto the table first, and the stripes are as
    // the projector drew them (table pixels; 8 and 0 unless given); without one, their
    // period and orientation as the camera sees them must be given.
    const bool calibrated = options.count("--calibration") > 0;
    for (const char* required : {"--input", "--out"})
        if (!options.count(required)) return fail(std::string("scan needs ") + required);
    if (!calibrated)
        for (const char* required : {"--period", "--orientation"})
            if (!options.count(required))
                return fail(std::string("scan needs ") + required + " or --calibration");
    double period = 8, orientation = 0;
    if (options.count("--period") &&
        (!number(options.at("--period"), period) || period < 2 || period > 1000))
        return fail("--period wants a number of pixels from 2 to 1000, not '" +
                    options.at("--period") + "'");
    if (options.count("--orientation") && !number(options.at("--orientation"), orientation))
        return fail("--orientation wants a number of degrees, not '" + options.at("--orientation") +
                    "'");
    double phase = 0;
    if (options.count("--phase") &&
        (!number(options.at("--phase"), phase) || phase < 0 || phase > CV_PI))
        return fail("--phase wants radians from 0 to 3.14, not '" + options.at("--phase") + "'");
    std::string error;
    std::optional<bubbles::sensing::Calibration> calibration;
    if (calibrated) {
        calibration = bubbles::sensing::load_calibration(options.at("--calibration"), error);
        if (!calibration) return fail(error);
    }
    cv::Mat frame = first_frame(options.at("--input"), error);
    if (frame.empty()) return fail(error);
    if (calibration) {
        if (frame.size() != calibration->camera)
            return fail("the calibration is for a camera of " +
                        std::to_string(calibration->camera.width) + "x" +
                        std::to_string(calibration->camera.height) + ", not " +
                        std::to_string(frame.cols) + "x" + std::to_string(frame.rows));
        frame = bubbles::sensing::to_table(*calibration, frame);
    }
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

// track --input ... --out TRACK.csv: the laser tracks of every frame, one row per live track
// (frame,track,x,y,button), in table pixels (the camera's without a calibration). Every frame
// of a file is tracked, in order, however long that takes: its frames are --rate apart (30 a
// second unless the file says); the simulator's for --frames frames. --colours reads a
// laser-colours file.
int track(const std::map<std::string, std::string>& options) {
    for (const auto& [key, value] : options)
        if (key != "--input" && key != "--calibration" && key != "--rate" && key != "--out" &&
            key != "--frames" && key != "--colours")
            return fail("track does not know " + key);
    for (const char* required : {"--input", "--out"})
        if (!options.count(required)) return fail(std::string("track needs ") + required);
    double rate = 0, frames = 0;
    if (options.count("--rate") && (!number(options.at("--rate"), rate) || rate < 1 || rate > 1000))
        return fail("--rate wants frames a second from 1 to 1000, not '" + options.at("--rate") +
                    "'");
    if (options.count("--frames") && (!number(options.at("--frames"), frames) || frames < 1 ||
                                      frames > 1e6 || frames != std::floor(frames)))
        return fail("--frames wants a whole number from 1 to 1000000, not '" +
                    options.at("--frames") + "'");
    std::string error;
    std::optional<bubbles::sensing::Calibration> calibration;
    if (options.count("--calibration")) {
        calibration = bubbles::sensing::load_calibration(options.at("--calibration"), error);
        if (!calibration) return fail(error);
    }
    bubbles::sensing::LaserParams lasers;
    if (options.count("--colours")) {
        const auto colours = bubbles::sensing::load_laser_colours(options.at("--colours"), error);
        if (!colours) return fail(error);
        lasers.colours = *colours;
    }
    const std::string input = options.at("--input");
    auto source = bubbles::sensing::open_frame_source(input, false, error, {}, rate);
    if (!source) return fail(error);
    // A file to its end; the simulator, or a camera, for --frames (300 unless given).
    if (frames == 0) frames = source->finite() ? 1e9 : 300;
    FILE* out = std::fopen(options.at("--out").c_str(), "w");
    if (!out) return fail(options.at("--out") + ": cannot be written");
    std::fprintf(out, "frame,track,x,y,button\n");
    // The tracker counts frames by the rate their times are at (a camera's: its own).
    bubbles::sensing::TrackerParams params;
    if (source->rate() > 0) params.rate = source->rate();
    bubbles::sensing::LaserTracker tracker(params);
    bubbles::sensing::LaserDetector detector(lasers);
    long frame = 0, rows = 0;
    std::set<int> ids;
    for (; double(frame) < frames; ++frame) {
        auto f = source->next(error);
        if (!f) break;
        auto dots = detector.find(f->image);
        if (calibration && !dots.empty()) {
            std::vector<cv::Point2d> points;
            for (const auto& d : dots) points.emplace_back(d.at.x(), d.at.y());
            const auto mapped = bubbles::sensing::map_to_table(*calibration, points);
            for (size_t i = 0; i < dots.size(); ++i) dots[i].at = {mapped[i].x, mapped[i].y};
        }
        for (const auto& t : tracker.update(dots, f->time)) {
            std::fprintf(out, "%ld,%d,%.3f,%.3f,%d\n", frame, t.id, t.at.x(), t.at.y(),
                         t.button ? 1 : 0);
            ++rows;
            ids.insert(t.id);
        }
    }
    if (std::fclose(out) != 0) return fail(options.at("--out") + ": cannot be written");
    if (frame == 0)
        return fail(input + ": gives no frame" + (error.empty() ? "" : " (" + error + ")"));
    std::printf("%s: %ld frames, %zu tracks, %ld rows\n", options.at("--out").c_str(), frame,
                ids.size(), rows);
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    const std::string usage =
        "usage: bubbles-sense scan --input IMAGE|VIDEO|DEVICE|sim:SCENE.json (--calibration "
        "FILE | --period PX --orientation DEG) --out MASK.png [--phase RAD] [--debug-dir DIR] | "
        "bubbles-sense "
        "simulate --scene SCENE.json --out DIR [--frames N] | bubbles-sense calibrate --input "
        "sim:SCENE.json|DIR --table WxH --out CALIB.json | bubbles-sense patterns --table WxH "
        "--out DIR | bubbles-sense track --input DIR/f%04d.png|VIDEO|DEVICE|sim:SCENE.json "
        "[--calibration FILE] [--colours FILE] [--rate FPS] [--frames N] --out TRACK.csv";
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
    if (command == "simulate") return simulate(options);
    if (command == "calibrate") return calibrate_command(options);
    if (command == "patterns") return patterns_command(options);
    if (command == "track") return track(options);
    return fail("unknown command '" + command + "' (" + usage + ")");
}
