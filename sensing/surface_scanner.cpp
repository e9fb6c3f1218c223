#include "surface_scanner.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace bubbles::sensing {

SurfaceScanner::SurfaceScanner(ScanParams params)
    : params_(params) {
    const double period = std::max(2.0, params_.period);
    const double sigma = std::max(1.0, params_.envelope * period);
    const int half = static_cast<int>(std::ceil(3 * sigma));
    const cv::Size size(2 * half + 1, 2 * half + 1);
    const double theta = params_.orientation * CV_PI / 180;
    // A quadrature pair: the magnitude of their answers does not depend on where in its
    // period a stripe falls.
    even_ = cv::getGaborKernel(size, sigma, theta, period, 1.0, 0, CV_32F);
    odd_ = cv::getGaborKernel(size, sigma, theta, period, 1.0, CV_PI / 2, CV_32F);
    // The even kernel answers a uniform image too; without its mean it answers stripes only.
    even_ -= cv::mean(even_)[0];
}

cv::Mat1f SurfaceScanner::response(const cv::Mat& image) const {
    if (image.empty()) return {};
    cv::Mat grey;
    if (image.channels() == 3)
        cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
    else if (image.channels() == 4)
        cv::cvtColor(image, grey, cv::COLOR_BGRA2GRAY);
    else
        grey = image;
    cv::Mat1f f;
    grey.convertTo(f, CV_32F, grey.depth() == CV_8U ? 1.0 / 255 : 1.0);
    cv::Mat1f e, o;
    cv::filter2D(f, e, CV_32F, even_, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
    cv::filter2D(f, o, CV_32F, odd_, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
    cv::Mat1f magnitude;
    cv::magnitude(e, o, magnitude);
    // Typical free surface: the 75th percentile, since most of a table is free. (A table
    // that is mostly cluttered needs a calibrated reference instead.)
    std::vector<float> values(magnitude.begin(), magnitude.end());
    if (values.empty()) return magnitude;
    const size_t k = values.size() * 3 / 4;
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
    const float reference = std::max(values[k], 1e-6f);
    magnitude /= reference;
    return magnitude;
}

cv::Mat1b SurfaceScanner::scan(const cv::Mat& image) const {
    const cv::Mat1f r = response(image);
    if (r.empty()) return {};
    cv::Mat1b blocked;
    cv::compare(r, params_.threshold, blocked, cv::CMP_LT);
    if (params_.erosion > 0) {
        const int k = 2 * params_.erosion + 1;
        cv::dilate(blocked, blocked, cv::getStructuringElement(cv::MORPH_ELLIPSE, {k, k}));
    }
    return blocked;
}

} // namespace bubbles::sensing
