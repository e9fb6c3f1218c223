#include "motion_filter.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace bubbles::sensing {

namespace {

constexpr int states = MotionFilter::states;

// State index of an axis' position, velocity and acceleration.
constexpr int pos(int axis) {
    return axis;
}
constexpr int vel(int axis) {
    return 2 + axis;
}
constexpr int acc(int axis) {
    return 4 + axis;
}
constexpr int shake(int axis) {
    return 6 + axis;
}
constexpr int shake_rate(int axis) {
    return 8 + axis;
}

using State = cv::Matx<double, states, 1>;
using Covariance = cv::Matx<double, states, states>;
using Measuring = cv::Matx<double, 2, states>;

// The dot is where the hand aims plus its tremor.
Measuring measuring() {
    Measuring h = Measuring::zeros();
    for (int a = 0; a < 2; ++a) h(a, pos(a)) = h(a, shake(a)) = 1;
    return h;
}

// The tremor on one axis, a damped oscillator (offset, rate) driven by white noise, over dt
// seconds: its transition, and the noise that keeps its variance (σ² for the offset, ω²σ²
// for the rate) what it is.
cv::Matx22d tremor_step(double dt, const MotionParams& p) {
    const double w = 2 * CV_PI * p.tremor_frequency, z = p.tremor_damping;
    const double wd = w * std::sqrt(1 - z * z), decay = std::exp(-z * w * dt);
    const double c = std::cos(wd * dt), s = std::sin(wd * dt);
    return decay * cv::Matx22d(c + z * w / wd * s, s / wd, -w * w / wd * s, c - z * w / wd * s);
}

cv::Matx22d tremor_noise(double dt, const MotionParams& p) {
    const double w = 2 * CV_PI * p.tremor_frequency;
    const cv::Matx22d still(p.tremor * p.tremor, 0, 0, w * w * p.tremor * p.tremor);
    const cv::Matx22d f = tremor_step(dt, p);
    return still - f * still * f.t();
}

cv::Mat transition(MotionModel kind, double dt, const MotionParams& p) {
    cv::Mat f = cv::Mat::eye(states, states, CV_64F);
    for (int a = 0; a < 2; ++a) {
        f.at<double>(pos(a), vel(a)) = dt;
        if (kind == MotionModel::constant_acceleration) {
            f.at<double>(pos(a), acc(a)) = dt * dt / 2;
            f.at<double>(vel(a), acc(a)) = dt;
        } else {
            f.at<double>(acc(a), acc(a)) = 0; // a gliding hand keeps no acceleration
        }
        const cv::Matx22d t = tremor_step(dt, p);
        f.at<double>(shake(a), shake(a)) = t(0, 0);
        f.at<double>(shake(a), shake_rate(a)) = t(0, 1);
        f.at<double>(shake_rate(a), shake(a)) = t(1, 0);
        f.at<double>(shake_rate(a), shake_rate(a)) = t(1, 1);
    }
    return f;
}

cv::Mat process_noise(MotionModel kind, double jerk_noise, double dt, const MotionParams& p) {
    cv::Mat q = cv::Mat::zeros(states, states, CV_64F);
    const auto set = [&](int i, int k, double v) {
        for (int a = 0; a < 2; ++a) {
            q.at<double>(i + a, k + a) = v;
            q.at<double>(k + a, i + a) = v;
        }
    };
    const double dt2 = dt * dt, dt3 = dt2 * dt, dt4 = dt3 * dt, dt5 = dt4 * dt;
    if (kind == MotionModel::constant_acceleration) {
        // White jerk.
        const double s = jerk_noise * jerk_noise;
        set(0, 0, s * dt5 / 20);
        set(0, 2, s * dt4 / 8);
        set(0, 4, s * dt3 / 6);
        set(2, 2, s * dt3 / 3);
        set(2, 4, s * dt2 / 2);
        set(4, 4, s * dt);
    } else {
        // Piecewise constant acceleration, any of which the next frame may have.
        const double s = p.acceleration_noise * p.acceleration_noise;
        set(0, 0, s * dt4 / 4);
        set(0, 2, s * dt3 / 2);
        set(2, 2, s * dt2);
        set(4, 4, s);
    }
    const cv::Matx22d t = tremor_noise(dt, p);
    set(shake(0), shake(0), t(0, 0));
    set(shake(0), shake_rate(0), t(0, 1));
    set(shake_rate(0), shake_rate(0), t(1, 1));
    return q;
}

State state_of(const cv::Mat& m) {
    return State(m.ptr<double>());
}
Covariance covariance_of(const cv::Mat& m) {
    return Covariance(m.ptr<double>());
}

} // namespace

MotionFilter::MotionFilter(const MotionParams& params, const warp::Vec2& at)
    : params_(params) {
    std::vector<MotionModel> kinds = {params.model};
    if (params.model == MotionModel::interacting)
        kinds = {MotionModel::constant_acceleration, MotionModel::constant_acceleration};
    const double m2 = params.position_noise * params.position_noise;
    const double v2 = params.start_speed * params.start_speed;
    const double a2 = params.start_acceleration * params.start_acceleration;
    const double t2 = params.tremor * params.tremor;
    const double w2 = std::pow(2 * CV_PI * params.tremor_frequency, 2);
    for (size_t k = 0; k < kinds.size(); ++k) {
        // Mixed, the first is the steady hand.
        Model& m = models_.emplace_back(Model{
            kinds[k], kinds.size() > 1 && k == 0 ? params.steady_jerk_noise : params.jerk_noise});
        m.kalman.measurementMatrix = cv::Mat(measuring());
        m.kalman.measurementNoiseCov = cv::Mat::eye(2, 2, CV_64F) * m2;
        m.kalman.statePost = cv::Mat::zeros(states, 1, CV_64F);
        m.kalman.statePost.at<double>(pos(0)) = at.x();
        m.kalman.statePost.at<double>(pos(1)) = at.y();
        m.kalman.errorCovPost = cv::Mat::diag(
            (cv::Mat_<double>(states, 1) << m2, m2, v2, v2, a2, a2, t2, t2, w2 * t2, w2 * t2));
    }
    probability_.assign(models_.size(), 1.0 / double(models_.size()));
    combine(false);
}

void MotionFilter::predict(double dt) {
    const size_t n = models_.size();
    if (n > 1) {
        // Each model starts from the blend of all, weighted by the chance that the hand was
        // moving as that one says and switched to this one.
        const double stay = std::exp(-dt / params_.switch_time);
        const auto chance = [&](size_t from, size_t to) {
            return from == to ? stay : (1 - stay) / double(n - 1);
        };
        std::vector<double> predicted(n, 0);
        for (size_t j = 0; j < n; ++j)
            for (size_t i = 0; i < n; ++i) predicted[j] += chance(i, j) * probability_[i];
        std::vector<State> estimates;
        std::vector<Covariance> covariances;
        for (const Model& m : models_) {
            estimates.push_back(state_of(m.kalman.statePost));
            covariances.push_back(covariance_of(m.kalman.errorCovPost));
        }
        for (size_t j = 0; j < n; ++j) {
            State x = State::zeros();
            Covariance p = Covariance::zeros();
            std::vector<double> weight(n);
            for (size_t i = 0; i < n; ++i) {
                weight[i] = predicted[j] > 0 ? chance(i, j) * probability_[i] / predicted[j]
                                             : 1.0 / double(n);
                x += weight[i] * estimates[i];
            }
            for (size_t i = 0; i < n; ++i) {
                const State d = estimates[i] - x;
                p += weight[i] * (covariances[i] + d * d.t());
            }
            cv::Mat(x).copyTo(models_[j].kalman.statePost);
            cv::Mat(p).copyTo(models_[j].kalman.errorCovPost);
        }
        probability_ = predicted;
    }
    for (Model& m : models_) {
        m.kalman.transitionMatrix = transition(m.kind, dt, params_);
        m.kalman.processNoiseCov = process_noise(m.kind, m.jerk_noise, dt, params_);
        m.kalman.predict(); // also the estimate, should no dot come
    }
    combine(true);
}

void MotionFilter::correct(const warp::Vec2& measured) {
    const cv::Mat z = (cv::Mat_<double>(2, 1) << measured.x(), measured.y());
    // At most two models (the interacting one's).
    std::array<double, 2> log_likelihood{};
    const cv::Matx22d r = cv::Matx22d::eye() * (params_.position_noise * params_.position_noise);
    const Measuring h = measuring();
    for (size_t j = 0; j < models_.size(); ++j) {
        Model& m = models_[j];
        const cv::Matx22d s = h * covariance_of(m.kalman.errorCovPre) * h.t() + r;
        const cv::Matx21d nu =
            cv::Matx21d(measured.x(), measured.y()) - h * state_of(m.kalman.statePre);
        log_likelihood[j] = -0.5 * (nu.t() * s.inv() * nu)(0) - 0.5 * std::log(cv::determinant(s));
        m.kalman.correct(z);
        // Kept symmetric: rounding would otherwise drift it, and the mixing amplifies that.
        const cv::Mat p = m.kalman.errorCovPost;
        cv::Mat((p + p.t()) * 0.5).copyTo(m.kalman.errorCovPost);
    }
    if (models_.size() > 1) {
        const double best = std::max(log_likelihood[0], log_likelihood[1]);
        double total = 0;
        for (size_t j = 0; j < models_.size(); ++j)
            total += probability_[j] *= std::exp(log_likelihood[j] - best);
        // A model never becomes impossible: the hand may switch back at any moment.
        for (double& p : probability_) p = std::max(p / total, 1e-4);
    }
    combine(false);
}

void MotionFilter::combine(bool predicted) {
    state_ = State::zeros();
    covariance_ = Covariance::zeros();
    double total = 0;
    for (double p : probability_) total += p;
    for (size_t j = 0; j < models_.size(); ++j)
        state_ += (probability_[j] / total) *
                  state_of(predicted ? models_[j].kalman.statePre : models_[j].kalman.statePost);
    for (size_t j = 0; j < models_.size(); ++j) {
        const State d =
            state_of(predicted ? models_[j].kalman.statePre : models_[j].kalman.statePost) - state_;
        covariance_ +=
            (probability_[j] / total) * (covariance_of(predicted ? models_[j].kalman.errorCovPre
                                                                 : models_[j].kalman.errorCovPost) +
                                         d * d.t());
    }
    const Measuring h = measuring();
    innovation_ = h * covariance_ * h.t() +
                  cv::Matx22d::eye() * (params_.position_noise * params_.position_noise);
}

warp::Vec2 MotionFilter::position() const {
    return {state_(pos(0)) + state_(shake(0)), state_(pos(1)) + state_(shake(1))};
}

double MotionFilter::distance2(const warp::Vec2& measured) const {
    const cv::Matx21d nu = cv::Matx21d(measured.x(), measured.y()) - measuring() * state_;
    return (nu.t() * innovation_.inv() * nu)(0);
}

double MotionFilter::log_spread() const {
    return std::log(cv::determinant(innovation_));
}

} // namespace bubbles::sensing
