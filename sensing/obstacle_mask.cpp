#include "obstacle_mask.hpp"

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace bubbles::sensing {

bool ObstacleMask::blocked(const warp::Vec2& p) const {
    if (empty()) return false;
    const int x = static_cast<int>(std::floor((p.x() - table.x0) / scale_x()));
    const int y = static_cast<int>(std::floor((p.y() - table.y0) / scale_y()));
    if (x < 0 || y < 0 || x >= pixels.cols || y >= pixels.rows) return false;
    return pixels(y, x) != 0;
}

std::optional<ObstacleMask> load_obstacle_mask(const std::string& path, const warp::Rect& table,
                                               std::string& error) {
    if (!table.valid()) {
        error = "the table has no area to put an obstacle mask on";
        return std::nullopt;
    }
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        error = path + ": no such file";
        return std::nullopt;
    }
    cv::Mat image;
    try {
        image = cv::imread(path, cv::IMREAD_UNCHANGED);
    } catch (const cv::Exception&) {
        image.release();
    }
    if (image.empty() || image.depth() != CV_8U) {
        error = path + ": not an 8-bit image that can be read";
        return std::nullopt;
    }
    cv::Mat1b grey;
    if (image.channels() == 4) {
        // A drawing on a transparent background: what is drawn (opaque and bright) counts.
        cv::Mat alpha, colour;
        cv::extractChannel(image, alpha, 3);
        cv::cvtColor(image, colour, cv::COLOR_BGRA2GRAY);
        cv::Mat both;
        cv::min(alpha, colour, both);
        grey = both;
    } else if (image.channels() == 3) {
        cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
    } else if (image.channels() == 1) {
        grey = image;
    } else {
        error = path + ": an image with " + std::to_string(image.channels()) +
                " channels is not a mask";
        return std::nullopt;
    }
    ObstacleMask mask;
    cv::threshold(grey, mask.pixels, 127, 255, cv::THRESH_BINARY);
    mask.table = table;
    return mask;
}

bool save_obstacle_mask(const ObstacleMask& mask, const std::string& path, std::string& error) {
    try {
        if (cv::imwrite(path, mask.pixels)) return true;
    } catch (const cv::Exception& e) {
        error = path + ": " + e.what();
        return false;
    }
    error = path + ": cannot be written";
    return false;
}

} // namespace bubbles::sensing
