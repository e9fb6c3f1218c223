// A laser pointer's motion as the tracker predicts it: Kalman filters (cv::KalmanFilter) of
// where the hand aims, with constant velocity (white acceleration: a hand that glides) or
// constant acceleration (white jerk). The tracker's is an interacting multiple model (Blom and
// Bar-Shalom) of two of constant acceleration, a steady hand (little jerk) and a sweeping one
// (much): each frame the filters start from a blend of each other's estimates, weighted by
// how likely the hand switched, and their estimates are blended by how well each predicted
// the dot. (Mixed with a filter of constant velocity, which knows no acceleration, a curve's
// acceleration would be pulled towards none every frame.) The dot is the aim plus the hand's
// tremor, a fast shake (8 to 12 Hz) that a camera of 30 frames a second samples only three
// times a cycle: it is a state of its own (a damped oscillator driven by noise, on each axis)
// so that the aim's velocity and acceleration do not follow it, and a coasting prediction
// carries on the aim's stroke with the shake dying out. State: x, y, vx, vy, ax, ay of the
// aim, then the tremor's dx, dy and their rates; the measurement is a dot's centre. While a
// dot is away the prediction coasts and its covariance grows, so the tracker's gate grows
// with it.
#pragma once

#include "warp/geometry.hpp"

#include <opencv2/video/tracking.hpp>

#include <vector>

namespace bubbles::sensing {

// One filter of constant velocity or acceleration (the sweeping hand's jerk), or the two
// constant-acceleration filters mixed.
enum class MotionModel { constant_velocity, constant_acceleration, interacting };

struct MotionParams {
    MotionModel model = MotionModel::interacting;
    double position_noise = 0.3;       // σ of a dot's measured centre, table pixels
    double acceleration_noise = 1500;  // constant velocity: σ of the acceleration, px/s²
    double jerk_noise = 35000;         // constant acceleration: σ of the jerk, px/s³
    double steady_jerk_noise = 700;    // interacting: that of the steady hand
    double switch_time = 1;            // interacting: seconds a model holds on average
    double start_speed = 1000;         // σ of a new pointer's speed, px/s
    double start_acceleration = 10000; // and of its acceleration, px/s²
    double tremor = 2;                 // σ of the tremor, table pixels
    double tremor_frequency = 10;      // Hz, its middle
    double tremor_damping = 0.2;       // and its damping ratio (the band's width, ±2 Hz)
    double frame_rate = 30;            // frames a second of the camera these are for
};

class MotionFilter {
public:
    MotionFilter(const MotionParams& params, const warp::Vec2& at);
    // Moves the estimate on by dt seconds (the prediction, until a correction).
    void predict(double dt);
    void correct(const warp::Vec2& measured);
    // Where the dot is (aim and tremor), and how fast the aim moves.
    warp::Vec2 position() const;
    warp::Vec2 velocity() const { return {state_(2), state_(3)}; }
    // A measurement's squared Mahalanobis distance from the prediction, and the log of the
    // determinant of its covariance: together its negative log-likelihood (less a constant).
    double distance2(const warp::Vec2& measured) const;
    double log_spread() const;
    // How likely each model is now, in the order of MotionModel (one entry unless mixed).
    const std::vector<double>& probabilities() const { return probability_; }

    static constexpr int states = 10;

private:
    struct Model {
        MotionModel kind;
        double jerk_noise;
        cv::KalmanFilter kalman{states, 2, 0, CV_64F};
    };
    void combine(bool predicted);

    MotionParams params_;
    std::vector<Model> models_;
    std::vector<double> probability_;
    cv::Matx<double, states, 1> state_;
    cv::Matx<double, states, states> covariance_;
    cv::Matx22d innovation_; // of the combined prediction
};

} // namespace bubbles::sensing
