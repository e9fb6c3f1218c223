#include "surface_scanner.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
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

bool SurfaceScanner::filter(const cv::Mat& image, cv::Mat1f& even, cv::Mat1f& odd) const {
    if (image.empty()) return false;
    cv::Mat grey;
    if (image.channels() == 3)
        cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
    else if (image.channels() == 4)
        cv::cvtColor(image, grey, cv::COLOR_BGRA2GRAY);
    else
        grey = image;
    cv::Mat1f f;
    grey.convertTo(f, CV_32F, grey.depth() == CV_8U ? 1.0 / 255 : 1.0);
    cv::filter2D(f, even, CV_32F, even_, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
    cv::filter2D(f, odd, CV_32F, odd_, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
    return true;
}

cv::Mat1f SurfaceScanner::normalised_magnitude(const cv::Mat1f& even, const cv::Mat1f& odd) const {
    cv::Mat1f magnitude;
    cv::magnitude(even, odd, magnitude);
    // Typical free surface: the 75th percentile, since most of a table is free. (A table
    // that is mostly cluttered needs a calibrated reference instead.)
    std::vector<float> values(magnitude.begin(), magnitude.end());
    const size_t k = values.size() * 3 / 4;
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
    magnitude /= std::max(values[k], 1e-6f);
    return magnitude;
}

cv::Mat1f SurfaceScanner::shift_of(const cv::Mat1f& even, const cv::Mat1f& odd,
                                   const cv::Mat1f& magnitude) const {
    // The answer's phase less the carrier's: constant over a plane seen without perspective,
    // another constant where the stripes fall shifted. Which sign the carrier takes depends
    // on the kernels' convention: the one that leaves the steadier phase is it.
    const double k = 2 * CV_PI / std::max(2.0, params_.period);
    const double theta = params_.orientation * CV_PI / 180;
    cv::Mat1f demodulated[2] = {cv::Mat1f(even.size()), cv::Mat1f(even.size())};
    double spread[2] = {0, 0};
    std::complex<double> mean[2];
    for (int sign = 0; sign < 2; ++sign) {
        std::complex<double> sum = 0;
        for (int y = 0; y < even.rows; ++y)
            for (int x = 0; x < even.cols; ++x) {
                const double carrier = k * (x * std::cos(theta) + y * std::sin(theta));
                const double phase =
                    std::atan2(double(odd(y, x)), double(even(y, x))) + (sign ? carrier : -carrier);
                demodulated[sign](y, x) = static_cast<float>(phase);
                if (double(magnitude(y, x)) >= params_.threshold) sum += std::polar(1.0, phase);
            }
        mean[sign] = sum;
        spread[sign] = -std::abs(sum); // the steadier, the longer the mean vector
    }
    const int best = spread[0] <= spread[1] ? 0 : 1;
    const double reference = std::arg(mean[best]);
    cv::Mat1f shift(even.size());
    for (int y = 0; y < even.rows; ++y)
        for (int x = 0; x < even.cols; ++x)
            shift(y, x) = static_cast<float>(
                std::abs(std::remainder(double(demodulated[best](y, x)) - reference, 2 * CV_PI)));
    return shift;
}

cv::Mat1f SurfaceScanner::response(const cv::Mat& image) const {
    cv::Mat1f e, o;
    if (!filter(image, e, o)) return {};
    return normalised_magnitude(e, o);
}

cv::Mat1f SurfaceScanner::phase_shift(const cv::Mat& image) const {
    cv::Mat1f e, o;
    if (!filter(image, e, o)) return {};
    return shift_of(e, o, normalised_magnitude(e, o));
}

cv::Mat1b SurfaceScanner::scan(const cv::Mat& image) const {
    cv::Mat1f e, o;
    if (!filter(image, e, o)) return {};
    const cv::Mat1f r = normalised_magnitude(e, o);
    cv::Mat1b blocked;
    cv::compare(r, params_.threshold, blocked, cv::CMP_LT);
    if (params_.phase_threshold > 0) {
        cv::Mat1b shifted;
        cv::compare(shift_of(e, o, r), params_.phase_threshold, shifted, cv::CMP_GT);
        blocked |= shifted;
    }
    if (params_.erosion > 0) {
        const int k = 2 * params_.erosion + 1;
        cv::dilate(blocked, blocked, cv::getStructuringElement(cv::MORPH_ELLIPSE, {k, k}));
    }
    return blocked;
}

} // namespace bubbles::sensing
