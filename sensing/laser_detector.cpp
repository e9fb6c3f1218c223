#include "laser_detector.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace bubbles::sensing {

std::vector<LaserDot> find_laser_dots(const cv::Mat& picture, const LaserParams& params) {
    std::vector<LaserDot> out;
    if (picture.empty() || picture.channels() < 3 || picture.depth() != CV_8U) return out;
    std::vector<cv::Mat1b> channels;
    cv::split(picture, channels);
    const cv::Mat1b &blue = channels[0], &green = channels[1], &red = channels[2];
    // How much redder than the other channels each pixel is; the projector's light is grey.
    cv::Mat1b others = cv::max(blue, green), excess;
    cv::subtract(red, others, excess);
    cv::Mat1b core = (red >= params.min_red) & (excess >= params.min_excess);
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(core, labels, stats, centroids, 8, CV_32S);
    for (int i = 1; i < n; ++i) {
        const double area = stats.at<int>(i, cv::CC_STAT_AREA);
        if (area < params.min_area || area > params.max_area) continue;
        // The centre weighted by the excess over the component's bounding box: sub-pixel.
        const cv::Rect box(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                           stats.at<int>(i, cv::CC_STAT_WIDTH),
                           stats.at<int>(i, cv::CC_STAT_HEIGHT));
        double sum = 0, sx = 0, sy = 0;
        for (int y = box.y; y < box.y + box.height; ++y)
            for (int x = box.x; x < box.x + box.width; ++x) {
                if (labels.at<int>(y, x) != i) continue;
                const double w = excess(y, x);
                sum += w;
                sx += w * x;
                sy += w * y;
            }
        if (sum <= 0) continue;
        out.push_back({{sx / sum, sy / sum}, area});
    }
    return out;
}

} // namespace bubbles::sensing
