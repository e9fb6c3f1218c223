// The surface scanner of paper 5.1: the table, lit by a stripe pattern, is seen by the
// camera; a Gabor filter tuned to the stripes' period and orientation answers strongly where
// the stripes show undisturbed (flat, bright, even surface) and weakly where they do not
// (clutter, dark or uneven surface, depth edges, shadows). A weak answer, eroded and
// thresholded, marks surface not admissible for display.
#pragma once

#include <opencv2/core.hpp>

#include <mutex>

namespace bubbles::sensing {

struct ScanParams {
    double period = 8;      // the stripes' period in the image, pixels
    double orientation = 0; // degrees; 0: the intensity varies along x (vertical stripes)
    // The Gaussian envelope's width in periods: wider is steadier, narrower sharper.
    double envelope = 0.6;
    // Surface answering less than this fraction of the typical free surface's response is
    // not admissible.
    double threshold = 0.4;
    int erosion = 2; // pixels by which the admissible area shrinks (obstacles grow)
    // Beyond the paper: gaps in an obstacle up to twice this many pixels wide are closed. An
    // uneven object (crumpled paper, a hand) bends its stripes unevenly, and where they happen
    // to run straight for a moment the filter answers as on free surface: holes far too small
    // for any bubble, which only give the layout engine needless contours.
    int closing = 8;
    // Beyond the paper: surface whose stripes are shifted by more than this (radians) from
    // the table's (a flat raised object, a book) is not admissible either, though its
    // response is as strong as free surface's. 0 turns it off. Needs the camera image in
    // table space (no perspective), as without a calibration.
    double phase_threshold = 0;
};

class SurfaceScanner {
public:
    explicit SurfaceScanner(ScanParams params = {});
    SurfaceScanner(const SurfaceScanner& other);
    const ScanParams& params() const { return params_; }
    // The Gabor response magnitude of a camera image (grey or colour, 8-bit or float),
    // normalised so that typical free surface answers about 1; empty for an empty image.
    cv::Mat1f response(const cv::Mat& image) const;
    // Not admissible (255) where the response is weak, after erosion of the admissible area.
    cv::Mat1b scan(const cv::Mat& image) const;
    // How far (radians, 0 to π) the stripes' phase is shifted from the table's, which is
    // taken as the phase of most of the strongly answering surface.
    cv::Mat1f phase_shift(const cv::Mat& image) const;

private:
    // The even and odd answers of a camera image; false for an empty image.
    bool filter(const cv::Mat& image, cv::Mat1f& even, cv::Mat1f& odd) const;
    cv::Mat1f normalised_magnitude(const cv::Mat1f& even, const cv::Mat1f& odd) const;
    cv::Mat1f shift_of(const cv::Mat1f& even, const cv::Mat1f& odd,
                       const cv::Mat1f& magnitude) const;

    // The stripes' carrier, cos and -sin of its phase at every pixel of a frame size, made
    // once per size.
    struct Carrier {
        cv::Mat1f cos, sin;
    };
    const Carrier& carrier(cv::Size size) const;

    ScanParams params_;
    mutable std::mutex carrier_mutex_;
    mutable Carrier carrier_;
};

} // namespace bubbles::sensing
