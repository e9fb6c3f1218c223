// A camera picture as one channel: grey pictures as they are, colour ones (BGR, BGRA) mixed
// down as the eye weighs them; the depth is kept.
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace bubbles::sensing {

inline cv::Mat grey_of(const cv::Mat& picture) {
    cv::Mat out;
    if (picture.channels() == 3)
        cv::cvtColor(picture, out, cv::COLOR_BGR2GRAY);
    else if (picture.channels() == 4)
        cv::cvtColor(picture, out, cv::COLOR_BGRA2GRAY);
    else
        out = picture;
    return out;
}

} // namespace bubbles::sensing
