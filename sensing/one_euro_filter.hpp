// The One Euro filter (Casiez, Roussel and Vogel, CHI 2012): a low-pass filter whose cut-off
// rises with speed, so a cursor held still stops trembling and one that moves fast does not
// lag. For laser cursors, optional and off by default (the Kalman filter already smooths).
#pragma once

#include "warp/geometry.hpp"

#include <cmath>

namespace bubbles::sensing {

struct OneEuroParams {
    double min_cutoff = 1.0; // Hz, at rest
    double beta = 0.007;     // how fast the cut-off rises with speed (per table pixel/s)
    double d_cutoff = 1.0;   // Hz, for the speed estimate
};

class OneEuroFilter {
public:
    explicit OneEuroFilter(OneEuroParams params = {})
        : params_(params) {}

    warp::Vec2 filter(const warp::Vec2& x, double time) {
        if (!started_) {
            started_ = true;
            last_time_ = time;
            x_ = x;
            dx_ = {0, 0};
            return x;
        }
        const double dt = time - last_time_;
        last_time_ = time;
        if (dt <= 0) return x_;
        const warp::Vec2 speed = (x - x_) / dt;
        dx_ += alpha(params_.d_cutoff, dt) * (speed - dx_);
        const double cutoff = params_.min_cutoff + params_.beta * dx_.norm();
        x_ += alpha(cutoff, dt) * (x - x_);
        return x_;
    }

private:
    static double alpha(double cutoff, double dt) {
        const double tau = 1 / (2 * M_PI * cutoff);
        return 1 / (1 + tau / dt);
    }
    OneEuroParams params_;
    bool started_ = false;
    double last_time_ = 0;
    warp::Vec2 x_{0, 0}, dx_{0, 0};
};

} // namespace bubbles::sensing
