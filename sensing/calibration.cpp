#include "calibration.hpp"

#include "grey.hpp"

#include <nlohmann/json.hpp>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/structured_light.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

namespace bubbles::sensing {

namespace {

cv::Ptr<cv::structured_light::GrayCodePattern> gray_code(cv::Size table) {
    cv::structured_light::GrayCodePattern::Params p;
    p.width = table.width;
    p.height = table.height;
    return cv::structured_light::GrayCodePattern::create(p);
}

// Where the homography puts every table pixel in the camera: the map's plane part, which the
// file leaves out (it keeps only the departure from it).
cv::Mat2f homography_grid(const cv::Matx33d& camera_to_table, cv::Size table) {
    const cv::Matx33d to_camera = camera_to_table.inv();
    cv::Mat2f out(table);
    for (int y = 0; y < table.height; ++y)
        for (int x = 0; x < table.width; ++x) {
            const cv::Vec3d h = to_camera * cv::Vec3d(x, y, 1);
            out(y, x) = cv::Vec2f(float(h[0] / h[2]), float(h[1] / h[2]));
        }
    return out;
}

cv::Mat1b grey(const cv::Mat& picture) {
    cv::Mat1b bytes;
    grey_of(picture).convertTo(bytes, CV_8U);
    return bytes;
}

} // namespace

std::vector<cv::Mat1b> calibration_patterns(cv::Size table) {
    auto code = gray_code(table);
    std::vector<cv::Mat> patterns;
    code->generate(patterns);
    cv::Mat white, black;
    code->getImagesForShadowMasks(black, white);
    patterns.push_back(white);
    patterns.push_back(black);
    std::vector<cv::Mat1b> out;
    for (const cv::Mat& p : patterns) out.push_back(grey(p));
    return out;
}

std::optional<Calibration> calibrate(const std::vector<cv::Mat>& pictures, cv::Size table,
                                     std::string& error) {
    auto code = gray_code(table);
    const size_t patterns = code->getNumberOfPatternImages();
    if (pictures.size() != patterns + 2) {
        error = "calibration needs " + std::to_string(patterns + 2) + " pictures for a " +
                std::to_string(table.width) + "x" + std::to_string(table.height) + " table, not " +
                std::to_string(pictures.size());
        return std::nullopt;
    }
    std::vector<cv::Mat> coded;
    for (size_t i = 0; i < patterns; ++i) coded.push_back(grey(pictures[i]));
    const cv::Mat1b white = grey(pictures[patterns]), black = grey(pictures[patterns + 1]);
    for (const cv::Mat& m : coded)
        if (m.size() != white.size()) {
            error = "the calibration pictures are not all of one size";
            return std::nullopt;
        }
    // Pixels the projector lights well enough to decode: white clearly above black.
    code->setWhiteThreshold(5);
    code->setBlackThreshold(40);
    // Each projector pixel seen: the centroid of the camera pixels it lit, which is far more
    // precise than any one of them. Pixel centres are at whole coordinates on both sides, as
    // cv::warpPerspective takes them (half-pixel offsets would bend a perspective homography).
    std::vector<cv::Point2d> sum(size_t(table.area()), cv::Point2d(0, 0));
    std::vector<int> count(size_t(table.area()), 0);
    for (int y = 0; y < white.rows; ++y)
        for (int x = 0; x < white.cols; ++x) {
            if (int(white(y, x)) - int(black(y, x)) < 40) continue;
            cv::Point projector;
            // getProjPixel answers true when the pixel cannot be decoded.
            if (code->getProjPixel(coded, x, y, projector)) continue;
            if (projector.x < 0 || projector.y < 0 || projector.x >= table.width ||
                projector.y >= table.height)
                continue;
            const size_t k = size_t(projector.y) * size_t(table.width) + size_t(projector.x);
            sum[k] += cv::Point2d(x, y);
            ++count[k];
        }
    std::vector<cv::Point2d> from, to;
    for (int y = 0; y < table.height; ++y)
        for (int x = 0; x < table.width; ++x) {
            const size_t k = size_t(y) * size_t(table.width) + size_t(x);
            if (!count[k]) continue;
            from.push_back(sum[k] / count[k]);
            to.push_back(cv::Point2d(x, y));
        }
    if (from.size() < size_t(table.area()) / 20) {
        error = "only " + std::to_string(from.size()) +
                " projector pixels could be decoded: is the camera looking at the table?";
        return std::nullopt;
    }
    cv::Mat inliers;
    const cv::Mat H = cv::findHomography(from, to, cv::RANSAC, 1.5, inliers, 4000, 0.999);
    if (H.empty()) {
        error = "no homography fits the decoded pixels";
        return std::nullopt;
    }
    // Refined on the inliers alone by least squares.
    std::vector<cv::Point2d> in_from, in_to;
    for (size_t i = 0; i < from.size(); ++i)
        if (inliers.at<uchar>(int(i))) {
            in_from.push_back(from[i]);
            in_to.push_back(to[i]);
        }
    const cv::Mat refined = cv::findHomography(in_from, in_to, 0);
    Calibration c;
    c.camera = white.size();
    c.table = table;
    c.camera_to_table = cv::Matx33d(refined.empty() ? H : refined);
    std::vector<cv::Point2d> mapped;
    cv::perspectiveTransform(in_from, mapped, cv::Mat(c.camera_to_table));
    double squares = 0;
    for (size_t i = 0; i < mapped.size(); ++i) {
        const cv::Point2d d = mapped[i] - in_to[i];
        squares += d.dot(d);
    }
    c.residual = std::sqrt(squares / double(std::max<size_t>(mapped.size(), 1)));
    c.pairs = int(in_from.size());

    // How far each decoded table pixel's camera pixel is from the homography's.
    const cv::Matx33d to_camera = c.camera_to_table.inv();
    cv::Mat2f departure(table, cv::Vec2f(0, 0));
    cv::Mat1f weight(table, 0.f);
    for (size_t i = 0; i < from.size(); ++i) {
        const cv::Vec3d h = to_camera * cv::Vec3d(to[i].x, to[i].y, 1);
        const cv::Vec2f d(float(from[i].x - h[0] / h[2]), float(from[i].y - h[1] / h[2]));
        const int x = int(to[i].x), y = int(to[i].y);
        departure(y, x) = d;
        weight(y, x) = 1;
        if (std::hypot(d[0], d[1]) > 1.0f) ++c.off_plane;
    }
    // A plane explains (nearly) all of them: no map.
    if (c.off_plane < std::max(50, int(from.size()) / 200)) return c;
    // Smoothed where decoded (normalised convolution), so that the decoding's own spread of a
    // few tenths of a pixel does not shake the map, and filled where nothing was decoded.
    cv::Mat2f smooth;
    cv::Mat1f smooth_weight;
    const double sigma = 2.0;
    cv::GaussianBlur(departure, smooth, {0, 0}, sigma);
    cv::GaussianBlur(weight, smooth_weight, {0, 0}, sigma);
    c.table_to_camera = homography_grid(c.camera_to_table, table);
    for (int y = 0; y < table.height; ++y)
        for (int x = 0; x < table.width; ++x)
            if (smooth_weight(y, x) > 0.05f)
                c.table_to_camera(y, x) += smooth(y, x) / smooth_weight(y, x);
    return c;
}

bool save_calibration(const Calibration& c, const std::string& path, std::string& error) {
    nlohmann::json rows = nlohmann::json::array();
    for (int i = 0; i < 3; ++i)
        rows.push_back({c.camera_to_table(i, 0), c.camera_to_table(i, 1), c.camera_to_table(i, 2)});
    const nlohmann::json doc = {{"camera", {c.camera.width, c.camera.height}},
                                {"table", {c.table.width, c.table.height}},
                                {"camera_to_table", rows},
                                {"residual", c.residual},
                                {"pairs", c.pairs},
                                {"off_plane", c.off_plane},
                                {"map", !c.table_to_camera.empty()}};
    if (!c.table_to_camera.empty()) {
        // The map's departure from the homography: small numbers, one float pair a pixel.
        std::ofstream raw(path + ".map", std::ios::binary);
        const cv::Mat2f departure = c.table_to_camera - homography_grid(c.camera_to_table, c.table);
        for (int y = 0; y < c.table.height && raw; ++y)
            raw.write(reinterpret_cast<const char*>(departure.ptr(y)),
                      std::streamsize(sizeof(cv::Vec2f)) * c.table.width);
        if (!raw) {
            error = path + ".map: cannot be written";
            return false;
        }
    }
    std::ofstream out(path);
    out << doc.dump(2) << "\n";
    if (!out) {
        error = path + ": cannot be written";
        return false;
    }
    return true;
}

std::optional<Calibration> load_calibration(const std::string& path, std::string& error) {
    std::ifstream in(path);
    if (!in) {
        error = path + ": cannot read the calibration";
        return std::nullopt;
    }
    std::stringstream text;
    text << in.rdbuf();
    const nlohmann::json doc = nlohmann::json::parse(text.str(), nullptr, false);
    // Cameras and projectors are far below this; a size past it is not a calibration.
    constexpr double max_side = 16384;
    const auto size_of = [&](const char* key, cv::Size& out) {
        const auto it = doc.find(key);
        if (it == doc.end() || !it->is_array() || it->size() != 2 ||
            !(*it)[0].is_number_integer() || !(*it)[1].is_number_integer() ||
            (*it)[0].get<double>() < 1 || (*it)[1].get<double>() < 1 ||
            (*it)[0].get<double>() > max_side || (*it)[1].get<double>() > max_side)
            return false;
        out = cv::Size((*it)[0].get<int>(), (*it)[1].get<int>());
        return true;
    };
    Calibration c;
    bool ok = doc.is_object() && size_of("camera", c.camera) && size_of("table", c.table);
    const auto h = ok ? doc.find("camera_to_table") : doc.end();
    ok = ok && h != doc.end() && h->is_array() && h->size() == 3;
    for (int i = 0; ok && i < 3; ++i) {
        const auto& row = (*h)[size_t(i)];
        ok = row.is_array() && row.size() == 3;
        for (int k = 0; ok && k < 3; ++k) {
            ok = row[size_t(k)].is_number() && std::isfinite(row[size_t(k)].get<double>());
            if (ok) c.camera_to_table(i, k) = row[size_t(k)].get<double>();
        }
    }
    if (!ok || std::abs(cv::determinant(c.camera_to_table)) < 1e-12) {
        error = path + ": not a calibration (camera, table, camera_to_table: 3 rows of 3)";
        return std::nullopt;
    }
    // The figures are only reported; one that is not a number reads as 0.
    const auto figure = [&](const char* key) {
        const auto it = doc.find(key);
        return it != doc.end() && it->is_number() && std::isfinite(it->get<double>())
                   ? it->get<double>()
                   : 0.0;
    };
    c.residual = figure("residual");
    c.pairs = int(std::clamp(figure("pairs"), 0.0, 1e9));
    c.off_plane = int(std::clamp(figure("off_plane"), 0.0, 1e9));
    const auto map = doc.find("map");
    if (map != doc.end() && !map->is_boolean()) {
        error = path + ": \"map\" must be true or false";
        return std::nullopt;
    }
    if (map != doc.end() && map->get<bool>()) {
        std::ifstream raw(path + ".map", std::ios::binary);
        cv::Mat2f departure(c.table);
        for (int y = 0; y < c.table.height && raw; ++y)
            raw.read(reinterpret_cast<char*>(departure.ptr(y)),
                     std::streamsize(sizeof(cv::Vec2f)) * c.table.width);
        c.table_to_camera = homography_grid(c.camera_to_table, c.table) + departure;
        if (!raw || !std::isfinite(cv::sum(c.table_to_camera)[0])) {
            error = path + ".map: missing, short or not numbers";
            return std::nullopt;
        }
    }
    return c;
}

cv::Mat to_table(const Calibration& c, const cv::Mat& camera_picture) {
    cv::Mat out;
    if (!c.table_to_camera.empty()) {
        cv::remap(camera_picture, out, c.table_to_camera, cv::noArray(), cv::INTER_LINEAR,
                  cv::BORDER_REPLICATE);
        return out;
    }
    cv::warpPerspective(camera_picture, out, cv::Mat(c.camera_to_table), c.table, cv::INTER_LINEAR,
                        cv::BORDER_REPLICATE);
    return out;
}

namespace {

// The per-pixel map at a table point, bilinear; nullopt off the map.
std::optional<cv::Point2d> camera_point_of(const cv::Mat2f& map, const cv::Point2d& t) {
    const int x0 = int(std::floor(t.x)), y0 = int(std::floor(t.y));
    if (x0 < 0 || y0 < 0 || x0 + 1 >= map.cols || y0 + 1 >= map.rows) return std::nullopt;
    const double fx = t.x - x0, fy = t.y - y0;
    const auto at = [&](int y, int x) { return cv::Point2d(map(y, x)[0], map(y, x)[1]); };
    return (1 - fy) * ((1 - fx) * at(y0, x0) + fx * at(y0, x0 + 1)) +
           fy * ((1 - fx) * at(y0 + 1, x0) + fx * at(y0 + 1, x0 + 1));
}

} // namespace

std::vector<cv::Point2d> map_to_table(const Calibration& c,
                                      const std::vector<cv::Point2d>& camera_points) {
    std::vector<cv::Point2d> out;
    if (camera_points.empty()) return out;
    cv::perspectiveTransform(camera_points, out, cv::Mat(c.camera_to_table));
    if (c.table_to_camera.empty()) return out;
    // Newton steps on map(t) = camera point, the Jacobian by central differences: the map is
    // smooth (it is the homography plus a smoothed departure), so a few steps settle.
    for (size_t i = 0; i < out.size(); ++i) {
        cv::Point2d t = out[i];
        for (int step = 0; step < 6; ++step) {
            const auto m = camera_point_of(c.table_to_camera, t);
            const auto mx0 = camera_point_of(c.table_to_camera, t - cv::Point2d(0.5, 0));
            const auto mx1 = camera_point_of(c.table_to_camera, t + cv::Point2d(0.5, 0));
            const auto my0 = camera_point_of(c.table_to_camera, t - cv::Point2d(0, 0.5));
            const auto my1 = camera_point_of(c.table_to_camera, t + cv::Point2d(0, 0.5));
            if (!m || !mx0 || !mx1 || !my0 || !my1) break;
            const cv::Point2d dx = *mx1 - *mx0, dy = *my1 - *my0;
            const double det = dx.x * dy.y - dy.x * dx.y;
            if (std::abs(det) < 1e-9) break;
            const cv::Point2d r = camera_points[i] - *m;
            const cv::Point2d d((dy.y * r.x - dy.x * r.y) / det, (-dx.y * r.x + dx.x * r.y) / det);
            t += d;
            if (d.x * d.x + d.y * d.y < 1e-6) break;
        }
        out[i] = t;
    }
    return out;
}

} // namespace bubbles::sensing
