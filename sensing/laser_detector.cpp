#include "laser_detector.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>

namespace bubbles::sensing {

namespace {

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

// The level around a dot: the median on the border of its box, of the brightest channel
// (for the weights) and of each channel (for the colour).
struct Surroundings {
    int bright = 0;
    cv::Vec3i channels{0, 0, 0};
};

Surroundings surroundings(const cv::Mat1b& bright, const cv::Mat3b& bgr, const cv::Rect& box) {
    std::vector<cv::Point> border;
    for (int x = box.x; x < box.x + box.width; ++x) {
        border.push_back({x, box.y});
        border.push_back({x, box.y + box.height - 1});
    }
    for (int y = box.y + 1; y < box.y + box.height - 1; ++y) {
        border.push_back({box.x, y});
        border.push_back({box.x + box.width - 1, y});
    }
    const auto median = [&](auto value) {
        std::vector<int> v;
        v.reserve(border.size());
        for (const cv::Point& p : border) v.push_back(value(p));
        std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
        return v[v.size() / 2];
    };
    Surroundings s;
    s.bright = median([&](cv::Point p) { return int(bright(p)); });
    for (int c = 0; c < 3; ++c) s.channels[c] = median([&](cv::Point p) { return int(bgr(p)[c]); });
    return s;
}

// The dots whose cores lie in `region` (a part of the picture with a margin around the
// saturated cells of group `group`), appended to out.
void find_in_region(const cv::Mat3b& picture, const cv::Rect& region, int group,
                    const cv::Mat1i& cell_labels, int cell, const LaserParams& params,
                    std::vector<LaserDot>& out) {
    const cv::Mat3b bgr = picture(region);
    const cv::Mat1b bright = brightest_channel(bgr);
    cv::Mat1b core;
    cv::threshold(bright, core, params.saturation - 1, 255, cv::THRESH_BINARY);
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(core, labels, stats, centroids, 8, CV_32S);
    const cv::Rect whole(0, 0, bgr.cols, bgr.rows);
    for (int i = 1; i < n; ++i) {
        const double area = stats.at<int>(i, cv::CC_STAT_AREA);
        if (area < params.min_area || area > params.max_area) continue;
        // Regions of neighbouring groups may overlap: a dot belongs to its own group's.
        const int cx = region.x + int(centroids.at<double>(i, 0)),
                  cy = region.y + int(centroids.at<double>(i, 1));
        if (cell_labels(cy / cell, cx / cell) != group) continue;
        // The core and its halo: the component's box grown by a few pixels.
        const cv::Rect box =
            cv::Rect(stats.at<int>(i, cv::CC_STAT_LEFT) - 3, stats.at<int>(i, cv::CC_STAT_TOP) - 3,
                     stats.at<int>(i, cv::CC_STAT_WIDTH) + 6,
                     stats.at<int>(i, cv::CC_STAT_HEIGHT) + 6) &
            whole;
        if (box.width < 3 || box.height < 3) continue;
        const Surroundings around = surroundings(bright, bgr, box);
        // The centre weighted by how far each pixel stands above its surroundings: the halo's
        // slope makes it sub-pixel although the core itself is flat at saturation. The colour
        // is the channel that rose most above the surroundings (a green dot on red content
        // raises green far more than red).
        double sum = 0, sx = 0, sy = 0, red = 0, green = 0;
        for (int y = box.y; y < box.y + box.height; ++y)
            for (int x = box.x; x < box.x + box.width; ++x) {
                const double w = std::max(0, int(bright(y, x)) - around.bright);
                if (w <= 0) continue;
                sum += w;
                sx += w * x;
                sy += w * y;
                red += w * (bgr(y, x)[2] - around.channels[2]);
                green += w * (bgr(y, x)[1] - around.channels[1]);
            }
        if (sum <= 0) continue;
        out.push_back({{region.x + sx / sum, region.y + sy / sum},
                       area,
                       green > red ? LaserColour::green : LaserColour::red});
    }
}

} // namespace

std::vector<LaserDot> find_laser_dots(const cv::Mat& picture, const LaserParams& params) {
    std::vector<LaserDot> out;
    if (picture.empty() || picture.type() != CV_8UC3) return out;
    const cv::Mat3b bgr = picture;
    // Saturated pixels anywhere: each row's brightest byte first (a loop the compiler
    // vectorises, with nothing allocated: a fresh frame-sized mask costs more in page faults
    // than the whole search), and only rows that have one are looked at pixel by pixel. Most
    // frames have none or a few dots' worth, so only the cells around those are searched.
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
        find_in_region(bgr, region, g, cell_labels, cell, params, out);
    }
    return out;
}

} // namespace bubbles::sensing
