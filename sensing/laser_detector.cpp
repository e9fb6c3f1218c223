#include "laser_detector.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>

namespace bubbles::sensing {

namespace {

constexpr int halo_margin = 5;  // pixels beyond the core's box: the spot's slope and halo
constexpr int patch_margin = 4; // and beyond those, where its bloom still falls
// A rise of all three channels together smaller than this is sensor noise (σ 2 a channel in
// each of two pictures).
constexpr double noise_floor = 15;
// The level before a dot came is taken as known where the window's border has kept it (each
// channel's median within this many levels).
constexpr int kept_level = 8;

// The brightest channel of each pixel: saturation in any of them marks a laser's core.
cv::Mat1b brightest_channel(const cv::Mat3b& picture) {
    cv::Mat1b out(picture.size());
    for (int y = 0; y < picture.rows; ++y) {
        const cv::Vec3b* in = picture.ptr<cv::Vec3b>(y);
        uchar* o = out.ptr<uchar>(y);
        for (int x = 0; x < picture.cols; ++x) o[x] = std::max({in[x][0], in[x][1], in[x][2]});
    }
    return out;
}

std::vector<cv::Point> border_of(const cv::Rect& box) {
    std::vector<cv::Point> border;
    for (int x = box.x; x < box.x + box.width; ++x) {
        border.push_back({x, box.y});
        border.push_back({x, box.y + box.height - 1});
    }
    for (int y = box.y + 1; y < box.y + box.height - 1; ++y) {
        border.push_back({box.x, y});
        border.push_back({box.x + box.width - 1, y});
    }
    return border;
}

template <class Value> int median_over(const std::vector<cv::Point>& points, Value value) {
    std::vector<int> v;
    v.reserve(points.size());
    for (const cv::Point& p : points) v.push_back(value(p));
    std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
    return v[v.size() / 2];
}

// The level each pixel of a dot's window had before the dot: the picture before (given over
// a box at `origin` that holds the window), where the window's border agrees with now and its
// core was not itself saturated (a dot the picture before had there, unfound), moved by the
// border's offset; otherwise each channel's median on the window's border, everywhere.
cv::Mat3i level_before(const cv::Mat3b& now, const cv::Mat3b& before, cv::Point origin,
                       const cv::Rect& window, const cv::Rect& core, int saturation) {
    const std::vector<cv::Point> border = border_of(window);
    cv::Mat3i level(window.size());
    if (!before.empty()) {
        // Whether the level was kept is read farther out than the window, where the dot's
        // bloom has faded.
        const std::vector<cv::Point> outer = border_of({origin, before.size()});
        const auto was = [&](cv::Point p) -> const cv::Vec3b& { return before(p - origin); };
        bool kept = true;
        for (int y = core.y; y < core.y + core.height && kept; ++y)
            for (int x = core.x; x < core.x + core.width && kept; ++x) {
                const cv::Vec3b& b = was({x, y});
                kept = std::max({b[0], b[1], b[2]}) < saturation;
            }
        cv::Vec3i offset;
        for (int c = 0; c < 3 && kept; ++c) {
            offset[c] = median_over(outer, [&](cv::Point p) { return now(p)[c] - was(p)[c]; });
            kept = std::abs(offset[c]) <= kept_level;
        }
        if (kept) {
            for (int y = 0; y < window.height; ++y)
                for (int x = 0; x < window.width; ++x) {
                    const cv::Vec3b& b = was({window.x + x, window.y + y});
                    level(y, x) = cv::Vec3i(b[0], b[1], b[2]) + offset;
                }
            return level;
        }
    }
    cv::Vec3i flat;
    for (int c = 0; c < 3; ++c)
        flat[c] = median_over(border, [&](cv::Point p) { return now(p)[c]; });
    level.setTo(flat);
    return level;
}

struct Core {
    cv::Rect box; // picture coordinates
    double area = 0;
    double elongation = 1;
};

// How much longer than wide a component of `labels` is: the ratio of its principal axes.
double elongation_of(const cv::Mat& labels, int label, const cv::Rect& box) {
    cv::Mat1b mask = labels(box) == label;
    const cv::Moments m = cv::moments(mask, true);
    if (m.m00 <= 0) return 1;
    const double a = m.mu20 / m.m00, b = m.mu02 / m.m00, c = m.mu11 / m.m00;
    const double mid = (a + b) / 2, half = std::sqrt((a - b) * (a - b) / 4 + c * c);
    return mid - half > 1e-9 ? std::sqrt((mid + half) / (mid - half)) : 1e3;
}

// The saturated cores of plausible size whose centres lie in the cells of group `group`.
void cores_in_region(const cv::Mat3b& picture, const cv::Rect& region, int group,
                     const cv::Mat1i& cell_labels, int cell, const LaserParams& params,
                     std::vector<Core>& out) {
    const cv::Mat1b bright = brightest_channel(picture(region));
    cv::Mat1b core;
    cv::threshold(bright, core, params.saturation - 1, 255, cv::THRESH_BINARY);
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(core, labels, stats, centroids, 8, CV_32S);
    for (int i = 1; i < n; ++i) {
        const double area = stats.at<int>(i, cv::CC_STAT_AREA);
        if (area < params.min_area || area > params.max_area) continue;
        // Regions of neighbouring groups may overlap: a dot belongs to its own group's.
        const int cx = region.x + int(centroids.at<double>(i, 0)),
                  cy = region.y + int(centroids.at<double>(i, 1));
        if (cell_labels(cy / cell, cx / cell) != group) continue;
        const cv::Rect box(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                           stats.at<int>(i, cv::CC_STAT_WIDTH),
                           stats.at<int>(i, cv::CC_STAT_HEIGHT));
        out.push_back({box + region.tl(), area, elongation_of(labels, i, box)});
    }
}

// Every saturated core of the picture. Saturated pixels anywhere: each row's brightest byte
// first (a loop the compiler vectorises, with nothing allocated: a fresh frame-sized mask
// costs more in page faults than the whole search), and only rows that have one are looked at
// pixel by pixel. Most frames have none or a few dots' worth, so only the cells around those
// are searched.
std::vector<Core> saturated_cores(const cv::Mat3b& bgr, const LaserParams& params) {
    std::vector<Core> out;
    const uchar saturation = uchar(std::clamp(params.saturation, 1, 255));
    std::vector<cv::Point> hits;
    const int bytes = bgr.cols * 3;
    for (int y = 0; y < bgr.rows; ++y) {
        const uchar* row = bgr.ptr<uchar>(y);
        uchar top = 0;
        for (int x = 0; x < bytes; ++x) top = std::max(top, row[x]);
        if (top < saturation) continue;
        for (int x = 0; x < bytes; ++x)
            if (row[x] >= saturation) hits.emplace_back(x / 3, y);
    }
    if (hits.empty()) return out;
    constexpr int cell = 8;
    cv::Mat1b cells((bgr.rows + cell - 1) / cell, (bgr.cols + cell - 1) / cell, uchar(0));
    for (const cv::Point& p : hits) cells(p.y / cell, p.x / cell) = 255;
    cv::Mat1i cell_labels;
    cv::Mat stats, centroids;
    const int groups =
        cv::connectedComponentsWithStats(cells, cell_labels, stats, centroids, 8, CV_32S);
    const cv::Rect whole(0, 0, bgr.cols, bgr.rows);
    for (int g = 1; g < groups; ++g) {
        // The group's cells and a margin for the halo.
        const cv::Rect region = cv::Rect(stats.at<int>(g, cv::CC_STAT_LEFT) * cell - 4,
                                         stats.at<int>(g, cv::CC_STAT_TOP) * cell - 4,
                                         stats.at<int>(g, cv::CC_STAT_WIDTH) * cell + 8,
                                         stats.at<int>(g, cv::CC_STAT_HEIGHT) * cell + 8) &
                                whole;
        cores_in_region(bgr, region, g, cell_labels, cell, params, out);
    }
    return out;
}

cv::Rect grown(const cv::Rect& box, int by, const cv::Size& within) {
    return cv::Rect(box.x - by, box.y - by, box.width + 2 * by, box.height + 2 * by) &
           cv::Rect(0, 0, within.width, within.height);
}

// The dot of one core, the level before it known over its window.
LaserDot dot_of(const cv::Mat3b& bgr, const Core& core, const cv::Rect& window,
                const cv::Mat3i& before, const LaserParams& params) {
    // The centre weighted by how far each pixel rose above what was there (all channels
    // together: where red saturates, green and blue still climb); a saturated channel has
    // risen at least to saturation, and a pixel saturated in every channel weighs as much as
    // the most risen one. The halo's colour: what each channel rose by where none saturates.
    double sum = 0, sx = 0, sy = 0;
    cv::Vec3d halo(0, 0, 0), whole(0, 0, 0);
    double top = 0;
    cv::Mat1d weight(window.size(), 0.0);
    for (int y = 0; y < window.height; ++y)
        for (int x = 0; x < window.width; ++x) {
            const cv::Vec3b& v = bgr(window.y + y, window.x + x);
            const cv::Vec3i& b = before(y, x);
            double rise = 0;
            bool saturated = false;
            cv::Vec3d channels;
            for (int c = 0; c < 3; ++c) {
                channels[c] = std::max(0, int(v[c]) - b[c]);
                rise += channels[c];
                saturated = saturated || v[c] >= params.saturation;
            }
            whole += channels;
            if (!saturated && rise > noise_floor) halo += channels;
            weight(y, x) = rise > noise_floor ? rise - noise_floor : 0;
            top = std::max(top, weight(y, x));
        }
    for (int y = 0; y < window.height; ++y)
        for (int x = 0; x < window.width; ++x) {
            const cv::Vec3b& v = bgr(window.y + y, window.x + x);
            const bool all =
                v[0] >= params.saturation && v[1] >= params.saturation && v[2] >= params.saturation;
            const double w = all ? top : weight(y, x);
            sum += w;
            sx += w * (window.x + x);
            sy += w * (window.y + y);
        }
    LaserDot dot;
    dot.area = core.area;
    dot.elongation = core.elongation;
    dot.at = sum > 0 ? warp::Vec2(sx / sum, sy / sum)
                     : warp::Vec2(core.box.x + (core.box.width - 1) / 2.0,
                                  core.box.y + (core.box.height - 1) / 2.0);
    dot.halo = cv::Vec3f(float(halo[2]), float(halo[1]), float(halo[0]));
    // Without a halo to read (a dot over content as bright as itself), what rose most.
    const cv::Vec3d& rose = halo[0] + halo[1] + halo[2] > 3 * noise_floor ? halo : whole;
    dot.colour = params.colours.nearest(cv::Vec3f(float(rose[2]), float(rose[1]), float(rose[0])));
    return dot;
}

} // namespace

LaserDetector::LaserDetector(LaserParams params)
    : params_(params) {}

std::vector<LaserDot> LaserDetector::find(const cv::Mat& picture) {
    std::vector<LaserDot> out;
    if (picture.empty() || picture.type() != CV_8UC3) return out;
    const cv::Mat3b bgr = picture;
    if (previous_.size() != bgr.size()) {
        previous_.release();
        patches_.clear();
    }
    const std::vector<Core> cores = saturated_cores(bgr, params_);
    std::vector<Patch> patches;
    for (const Core& core : cores) {
        const cv::Rect window = grown(core.box, halo_margin, bgr.size());
        if (window.width < 3 || window.height < 3) continue;
        // What the table looked like there before: the previous picture, where it had a dot
        // what was there before that dot.
        Patch before;
        if (!previous_.empty()) {
            before.box = grown(window, patch_margin, bgr.size());
            before.pixels = previous_(before.box).clone();
            for (const Patch& p : patches_) {
                const cv::Rect both = p.box & before.box;
                if (both.empty()) continue;
                p.pixels(both - p.box.tl()).copyTo(before.pixels(both - before.box.tl()));
            }
        }
        out.push_back(dot_of(
            bgr, core, window,
            level_before(bgr, before.pixels, before.box.tl(), window, core.box, params_.saturation),
            params_));
        if (!before.pixels.empty()) patches.push_back(std::move(before));
    }
    bgr.copyTo(previous_);
    patches_ = std::move(patches);
    return out;
}

std::vector<LaserDot> find_laser_dots(const cv::Mat& picture, const LaserParams& params) {
    return LaserDetector(params).find(picture);
}

} // namespace bubbles::sensing
