// Projector–camera calibration by Gray code (OpenCV's structured_light module): the projector
// shows the patterns, the camera takes one picture of each, and decoding tells for each
// camera pixel which projector pixel lit it. The projector's picture is the table, so the
// pairs give the camera→table homography. Saved as a small JSON file.
#pragma once

#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

namespace bubbles::sensing {

struct Calibration {
    cv::Size camera, table;
    cv::Matx33d camera_to_table = cv::Matx33d::eye();
    // Where the table is not a plane (a raised shelf, a bowed board), the homography is off by
    // the parallax there: then the camera pixel of every table pixel, from the decoded pairs
    // themselves (what the homography says, plus their smoothed departure from it). Empty
    // when the homography explains the pairs.
    cv::Mat2f table_to_camera;
    double residual = 0; // RMS distance of the decoded pairs from the homography, table px
    int pairs = 0;       // projector pixels decoded (after outliers were left out)
    int off_plane = 0;   // decoded pixels more than a pixel off the homography
};

// What the projector shows, in order, at the table's size: each Gray-code pattern and its
// inverse, then white, then black.
std::vector<cv::Mat1b> calibration_patterns(cv::Size table);

// The camera's pictures of the patterns (grey or BGR, same order); nullopt with a one-line
// error when they are too few, of different sizes, or decode into too little of the table.
std::optional<Calibration> calibrate(const std::vector<cv::Mat>& pictures, cv::Size table,
                                     std::string& error);

// The JSON file, and beside it (path + ".map") the per-pixel map's departure from the
// homography as raw little-endian floats, when there is a map.
bool save_calibration(const Calibration& c, const std::string& path, std::string& error);
std::optional<Calibration> load_calibration(const std::string& path, std::string& error);

// The camera's picture seen from above: warped into table coordinates, at the table's size
// (through the per-pixel map when there is one).
cv::Mat to_table(const Calibration& c, const cv::Mat& camera_picture);

// Camera points (laser dots) in table coordinates: through the homography, then, where there
// is a per-pixel map, refined until the map takes them back onto the camera point.
std::vector<cv::Point2d> map_to_table(const Calibration& c,
                                      const std::vector<cv::Point2d>& camera_points);

} // namespace bubbles::sensing
