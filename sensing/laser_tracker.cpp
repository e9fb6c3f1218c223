#include "laser_tracker.hpp"

#include "sensing/assignment.hpp"

#include <algorithm>
#include <limits>

namespace bubbles::sensing {

LaserTracker::LaserTracker(TrackerParams params)
    : params_(params) {}

LaserTracker::Track LaserTracker::make_track(const LaserDot& dot) {
    Track t;
    // State (x, y, vx, vy), constant velocity; the measurement is the dot's centre.
    t.kalman.measurementMatrix = (cv::Mat_<double>(2, 4) << 1, 0, 0, 0, 0, 1, 0, 0);
    t.kalman.measurementNoiseCov =
        cv::Mat::eye(2, 2, CV_64F) * (params_.position_noise * params_.position_noise);
    t.kalman.statePost = (cv::Mat_<double>(4, 1) << dot.at.x(), dot.at.y(), 0, 0);
    // Unknown speed at first: up to a few hundred pixels a second.
    t.kalman.errorCovPost = cv::Mat::diag(
        (cv::Mat_<double>(4, 1) << params_.position_noise * params_.position_noise,
         params_.position_noise * params_.position_noise, 500.0 * 500.0, 500.0 * 500.0));
    t.state.at = dot.at;
    t.state.seen = true;
    t.hits = 1;
    t.on_run = 1;
    t.colour_held = dot.colour == LaserColour::green;
    if (params_.smoothing) t.smoother.emplace(params_.one_euro);
    return t;
}

void LaserTracker::predict(Track& t, double dt) {
    // Piecewise-constant acceleration as the process noise (white acceleration).
    const double q = params_.acceleration_noise * params_.acceleration_noise;
    const double dt2 = dt * dt, dt3 = dt2 * dt / 2, dt4 = dt2 * dt2 / 4;
    t.kalman.transitionMatrix =
        (cv::Mat_<double>(4, 4) << 1, 0, dt, 0, 0, 1, 0, dt, 0, 0, 1, 0, 0, 0, 0, 1);
    t.kalman.processNoiseCov =
        (cv::Mat_<double>(4, 4) << dt4, 0, dt3, 0, 0, dt4, 0, dt3, dt3, 0, dt2, 0, 0, dt3, 0, dt2) *
        q;
    const cv::Mat p = t.kalman.predict();
    t.state.at = {p.at<double>(0), p.at<double>(1)};
}

void LaserTracker::correct(Track& t, const LaserDot& dot) {
    const cv::Mat m = (cv::Mat_<double>(2, 1) << dot.at.x(), dot.at.y());
    const cv::Mat s = t.kalman.correct(m);
    t.state.at = {s.at<double>(0), s.at<double>(1)};
}

void LaserTracker::decode_trigger(Track& t, const LaserDot* dot) {
    const int off = params_.blink_off, on = params_.blink_on;
    const bool blink = params_.trigger != LaserTrigger::colour;
    const bool colour = params_.trigger != LaserTrigger::blink;
    if (dot) {
        // The dot is back after a gap shaped like a blink's off phase: the button is held.
        if (blink && t.state.missed >= 2 && t.state.missed <= off + 1) t.blink_held = true;
        // A single lost frame does not break an on phase (it was counted as on).
        t.on_run = t.state.missed >= 2 ? 1 : t.on_run + 1;
        // On for longer than a blink's on phase (and a frame's slack): let go.
        if (t.blink_held && t.on_run > on + 1) t.blink_held = false;
        if (colour) t.colour_held = dot->colour == LaserColour::green;
        t.state.missed = 0;
    } else {
        ++t.state.missed;
        // The first lost frame may be a dropout: counted as on until a second one says not.
        t.on_run = t.state.missed == 1 ? t.on_run + 1 : 0;
        // Away for longer than an off phase: the pointer is gone or switched off.
        if (t.state.missed > off + 1) t.blink_held = t.colour_held = false;
    }
    t.state.button = t.blink_held || t.colour_held;
}

std::vector<LaserTrack> LaserTracker::update(const std::vector<LaserDot>& dots, double time) {
    double dt = 1 / params_.rate;
    if (last_time_ && time > *last_time_) dt = time - *last_time_;
    last_time_ = time;
    for (Track& t : tracks_) predict(t, dt);

    // Dots to tracks: least total distance to the predictions, none beyond the gate. A
    // confirmed track is preferred to a tentative one at the same distance.
    const double forbidden = std::numeric_limits<double>::max();
    std::vector<std::vector<double>> cost(tracks_.size(), std::vector<double>(dots.size()));
    for (size_t i = 0; i < tracks_.size(); ++i)
        for (size_t k = 0; k < dots.size(); ++k) {
            const double d = (tracks_[i].state.at - dots[k].at).norm();
            cost[i][k] = d > params_.gate ? forbidden : d + (tracks_[i].confirmed ? 0 : 1);
        }
    const std::vector<int> given = assign_min_cost(cost, forbidden);
    std::vector<bool> taken(dots.size(), false);
    // Two dots that cross merge into one for a frame or two: every confirmed track whose
    // prediction lies on such a dot is hidden by it, not lost (its miss would read as a
    // blink), and none of them is pulled to the merged centre: they coast through.
    std::vector<int> near_dot(dots.size(), 0);
    for (size_t k = 0; k < dots.size(); ++k)
        for (const Track& t : tracks_)
            if (t.confirmed && (t.state.at - dots[k].at).norm() <= params_.merge_radius)
                ++near_dot[k];
    for (size_t i = 0; i < tracks_.size(); ++i) {
        Track& t = tracks_[i];
        const LaserDot* dot = given[i] >= 0 ? &dots[size_t(given[i])] : nullptr;
        if (dot) taken[size_t(given[i])] = true;
        const LaserDot* hiding = nullptr;
        if (t.confirmed)
            for (size_t k = 0; k < dots.size() && !hiding; ++k)
                if (near_dot[k] > 1 && (t.state.at - dots[k].at).norm() <= params_.merge_radius)
                    hiding = &dots[k];
        if (hiding) {
            taken[size_t(hiding - dots.data())] = true;
            t.state.seen = true;
            decode_trigger(t, hiding);
            continue;
        }
        t.state.seen = dot != nullptr;
        if (dot) {
            correct(t, *dot);
            ++t.hits;
        }
        decode_trigger(t, dot);
        if (!t.confirmed && t.hits >= params_.confirm_frames) {
            t.confirmed = true;
            t.state.id = next_id_++;
        }
    }
    // A tentative track dies at its first miss, a confirmed one after max_missed.
    std::erase_if(tracks_, [&](const Track& t) {
        return t.confirmed ? t.state.missed > params_.max_missed : t.state.missed > 0;
    });
    for (size_t k = 0; k < dots.size(); ++k) {
        if (taken[k]) continue;
        tracks_.push_back(make_track(dots[k]));
        Track& t = tracks_.back();
        if (params_.confirm_frames <= 1) {
            t.confirmed = true;
            t.state.id = next_id_++;
        }
    }

    std::vector<LaserTrack> out;
    for (Track& t : tracks_) {
        if (!t.confirmed || t.state.missed > params_.blink_off + 1) continue;
        LaserTrack shown = t.state;
        if (t.smoother) shown.at = t.smoother->filter(t.state.at, time);
        out.push_back(shown);
    }
    return out;
}

} // namespace bubbles::sensing
