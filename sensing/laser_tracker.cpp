#include "laser_tracker.hpp"

#include "sensing/assignment.hpp"

#include <algorithm>
#include <limits>

namespace bubbles::sensing {

namespace {

constexpr double forbidden = std::numeric_limits<double>::max();
// Costs are negative log-likelihoods, which the log of a small spread makes negative: this
// keeps every one above zero.
constexpr double cost_floor = 40;
// A tentative track gives way to a confirmed one that explains a dot about as well.
constexpr double tentative_penalty = 2;
// A dot coming back to a coasting track may lie this many times farther out in its σ.
constexpr double rejoin_widening = 2;
// A core this much longer than wide is two dots merged.
constexpr double merged_elongation = 1.7;

} // namespace

LaserTracker::LaserTracker(TrackerParams params)
    : params_(params) {}

LaserTracker::Track LaserTracker::make_track(const LaserDot& dot) {
    Track t{MotionFilter(params_.motion, dot.at), {}, 1, false, 1, false, false, {}};
    t.state.at = dot.at;
    t.state.seen = true;
    t.colour_held = dot.colour == LaserColour::green;
    if (params_.smoothing) t.smoother.emplace(params_.one_euro);
    return t;
}

std::optional<double> LaserTracker::cost(const Track& t, const LaserDot& dot, double widen) const {
    const double d = (t.motion.position() - dot.at).norm();
    if (d > params_.max_gate) return std::nullopt;
    const double d2 = t.motion.distance2(dot.at);
    const double sigmas = params_.gate_sigmas * widen;
    if (d > params_.min_gate && d2 > sigmas * sigmas) return std::nullopt;
    return d2 + t.motion.log_spread() + cost_floor + (t.confirmed ? 0 : tentative_penalty);
}

bool LaserTracker::shares(const Track& t, const LaserDot& dot) const {
    if (!t.confirmed) return false;
    if ((t.motion.position() - dot.at).norm() <= params_.merge_radius) return true;
    // Two dots that overlap only in part make one long blob, its centre between theirs:
    // farther from each prediction, but within reach of both.
    return dot.elongation >= merged_elongation && cost(t, dot, rejoin_widening).has_value();
}

std::vector<int> LaserTracker::shared_dots(const std::vector<LaserDot>& dots) const {
    std::vector<int> near(dots.size(), 0);
    for (size_t k = 0; k < dots.size(); ++k)
        for (const Track& t : tracks_)
            if (shares(t, dots[k])) ++near[k];
    return near;
}

void LaserTracker::decode_trigger(Track& t, const LaserDot* dot, bool hidden) {
    const int off = params_.blink_off, on = params_.blink_on;
    const bool blink = params_.trigger != LaserTrigger::colour;
    const bool colour = params_.trigger != LaserTrigger::blink;
    // Hidden by a shared dot while already away, it is counted as away still; else as on,
    // its colour as it was (a merged dot's is both pointers').
    if (hidden && t.state.missed > 0) dot = nullptr;
    if (dot) {
        // The dot is back after a gap shaped like a blink's off phase: the button is held.
        if (blink && t.state.missed >= 2 && t.state.missed <= off + 1) t.blink_held = true;
        // A single lost frame does not break an on phase (it was counted as on).
        t.on_run = t.state.missed >= 2 ? 1 : t.on_run + 1;
        // On for longer than a blink's on phase (and a frame's slack): let go.
        if (t.blink_held && t.on_run > on + 1) t.blink_held = false;
        if (colour && !hidden) t.colour_held = dot->colour == LaserColour::green;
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
    // The motion model is stated per frame, for a camera of the model's own rate: what a
    // filter can tell apart (a stroke from the tremor on it) is what happens between two
    // frames, and frames whose rate is only declared (a file's) track alike at any rate. A
    // frame late by its time (one dropped) counts for as many frames as it stands for.
    double frames = 1;
    if (last_time_ && time > *last_time_) frames = (time - *last_time_) * params_.rate;
    last_time_ = time;
    for (Track& t : tracks_) t.motion.predict(frames / params_.motion.frame_rate);

    // Dots to tracks: the least total cost, none beyond a gate.
    std::vector<std::vector<double>> costs(tracks_.size(), std::vector<double>(dots.size()));
    for (size_t i = 0; i < tracks_.size(); ++i)
        for (size_t k = 0; k < dots.size(); ++k)
            costs[i][k] = cost(tracks_[i], dots[k], 1).value_or(forbidden);
    std::vector<int> given = assign_min_cost(costs, forbidden);
    std::vector<bool> taken(dots.size(), false);
    for (int k : given)
        if (k >= 0) taken[size_t(k)] = true;
    // A dot nobody claimed near a confirmed track that got none (a blink on a curve, where
    // the coast ran wide; a sudden turn): that track's, rather than a new pointer's while the
    // old one is lost.
    std::vector<size_t> coasting, loose;
    for (size_t i = 0; i < tracks_.size(); ++i)
        if (given[i] < 0 && tracks_[i].confirmed) coasting.push_back(i);
    for (size_t k = 0; k < dots.size(); ++k)
        if (!taken[k]) loose.push_back(k);
    if (!coasting.empty() && !loose.empty()) {
        std::vector<std::vector<double>> back(coasting.size(), std::vector<double>(loose.size()));
        for (size_t i = 0; i < coasting.size(); ++i)
            for (size_t k = 0; k < loose.size(); ++k)
                back[i][k] =
                    cost(tracks_[coasting[i]], dots[loose[k]], rejoin_widening).value_or(forbidden);
        const std::vector<int> rejoined = assign_min_cost(back, forbidden);
        for (size_t i = 0; i < coasting.size(); ++i)
            if (rejoined[i] >= 0) {
                given[coasting[i]] = int(loose[size_t(rejoined[i])]);
                taken[loose[size_t(rejoined[i])]] = true;
            }
    }
    // Every confirmed track whose prediction lies on a shared dot is hidden by it, not lost
    // (its miss would read as a blink), and none of them is pulled to the merged centre: they
    // coast through.
    const std::vector<int> near = shared_dots(dots);
    for (size_t i = 0; i < tracks_.size(); ++i) {
        Track& t = tracks_[i];
        const LaserDot* dot = given[i] >= 0 ? &dots[size_t(given[i])] : nullptr;
        const LaserDot* hiding = nullptr;
        for (size_t k = 0; k < dots.size() && !hiding; ++k)
            if (near[k] > 1 && shares(t, dots[k])) hiding = &dots[k];
        if (hiding) {
            taken[size_t(hiding - dots.data())] = true;
            decode_trigger(t, hiding, true);
            t.state.seen = t.state.missed == 0; // seen, unless it was away and still counts so
            t.state.at = t.motion.position();
            continue;
        }
        t.state.seen = dot != nullptr;
        if (dot) {
            t.motion.correct(dot->at);
            ++t.hits;
        }
        t.state.at = t.motion.position();
        decode_trigger(t, dot, false);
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
