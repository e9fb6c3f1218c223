#include "surface_scanner.hpp"

#include "grey.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace bubbles::sensing {

SurfaceScanner::SurfaceScanner(ScanParams params)
    : params_(params) {}

SurfaceScanner::SurfaceScanner(const SurfaceScanner& other)
    : params_(other.params_) {}

const SurfaceScanner::Carrier& SurfaceScanner::carrier(cv::Size size) const {
    std::lock_guard lock(carrier_mutex_);
    if (carrier_.cos.size() != size) {
        const double k = 2 * CV_PI / std::max(2.0, params_.period);
        const double theta = params_.orientation * CV_PI / 180;
        carrier_.cos.create(size);
        carrier_.sin.create(size);
        for (int y = 0; y < size.height; ++y)
            for (int x = 0; x < size.width; ++x) {
                const double phase = k * (x * std::cos(theta) + y * std::sin(theta));
                carrier_.cos(y, x) = static_cast<float>(std::cos(phase));
                carrier_.sin(y, x) = static_cast<float>(-std::sin(phase));
            }
    }
    return carrier_;
}

bool SurfaceScanner::filter(const cv::Mat& image, cv::Mat1f& even, cv::Mat1f& odd) const {
    if (image.empty()) return false;
    const cv::Mat grey = grey_of(image);
    cv::Mat1f f;
    grey.convertTo(f, CV_32F, grey.depth() == CV_8U ? 1.0 / 255 : 1.0);
    // The complex Gabor filter as demodulation: the image times the conjugate carrier,
    // smoothed by the Gaussian envelope, is the filter's answer with the carrier's phase taken
    // out. Its modulus is the quadrature pair's magnitude; its argument is the stripes' phase
    // relative to the table's plane. Two separable blurs instead of two 2-D convolutions with
    // 31x31 kernels: a few times faster, which is what lets a frame be scanned in a few ms.
    const Carrier& c = carrier(f.size());
    cv::multiply(f, c.cos, even);
    cv::multiply(f, c.sin, odd);
    const double sigma = std::max(1.0, params_.envelope * std::max(2.0, params_.period));
    const int k = 2 * static_cast<int>(std::ceil(3 * sigma)) + 1;
    cv::GaussianBlur(even, even, {k, k}, sigma, sigma, cv::BORDER_REFLECT);
    cv::GaussianBlur(odd, odd, {k, k}, sigma, sigma, cv::BORDER_REFLECT);
    return true;
}

cv::Mat1f SurfaceScanner::normalised_magnitude(const cv::Mat1f& even, const cv::Mat1f& odd) const {
    cv::Mat1f magnitude;
    cv::magnitude(even, odd, magnitude);
    // Typical free surface: the 75th percentile, since most of a table is free. (A table
    // that is mostly cluttered needs a calibrated reference instead.) Every fourth pixel of
    // every other row is plenty for a percentile, and eight times quicker.
    std::vector<float> values;
    values.reserve(magnitude.total() / 8 + 1);
    for (int y = 0; y < magnitude.rows; y += 2)
        for (int x = (y / 2) % 4; x < magnitude.cols; x += 4) values.push_back(magnitude(y, x));
    const size_t k = values.size() * 3 / 4;
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
    magnitude /= std::max(values[k], 1e-6f);
    return magnitude;
}

cv::Mat1f SurfaceScanner::shift_of(const cv::Mat1f& even, const cv::Mat1f& odd,
                                   const cv::Mat1f& magnitude) const {
    // The table's phase: the mean direction of the strongly answering surface (most of it is
    // table). Each pixel's shift is its angle from there, 0 to π.
    double re = 0, im = 0;
    for (int y = 0; y < magnitude.rows; ++y)
        for (int x = 0; x < magnitude.cols; ++x) {
            const float m = magnitude(y, x);
            if (double(m) < params_.threshold) continue;
            const float length = std::hypot(even(y, x), odd(y, x));
            if (length <= 0) continue;
            re += double(even(y, x) / length);
            im += double(odd(y, x) / length);
        }
    const double reference = std::atan2(im, re);
    const float c = static_cast<float>(std::cos(reference)),
                s = static_cast<float>(std::sin(reference));
    const cv::Mat1f turned_re = even * c + odd * s, turned_im = odd * c - even * s;
    cv::Mat1f angle;
    cv::phase(turned_re, turned_im, angle); // 0 to 2π
    cv::Mat1f other_way = 2 * CV_PI - angle;
    return cv::min(angle, other_way);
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
    if (params_.closing > 0) {
        const int k = 2 * params_.closing + 1;
        cv::morphologyEx(blocked, blocked, cv::MORPH_CLOSE,
                         cv::getStructuringElement(cv::MORPH_ELLIPSE, {k, k}));
    }
    if (params_.erosion > 0) {
        const int k = 2 * params_.erosion + 1;
        cv::dilate(blocked, blocked, cv::getStructuringElement(cv::MORPH_ELLIPSE, {k, k}));
    }
    return blocked;
}

} // namespace bubbles::sensing
