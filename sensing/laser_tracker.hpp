// Laser tracks (paper 6: camera-tracked, Kalman-filtered laser paths), several at once: the
// dots of each frame, in table coordinates, are assigned to tracks optimally (least total
// negative log-likelihood under each track's prediction, within a gate that grows with the
// prediction's uncertainty), a track is born after a short confirmation, coasts through lost
// frames and dies after a number of them; ids stay with their pointer when two dots cross,
// because each track's prediction carries its velocity and acceleration (motion_filter.hpp).
// A dot that comes back after a blink farther than the gate from its coasting track's
// prediction still rejoins it, if no other track claims it: a blink on a fast curving stroke
// is a blink, not a new pointer.
//
// Triggers (the second button of a dual-mode pointer) are decoded per track:
// - blink: while the button is held the dot goes off and on at a steady rhythm (blink_off
//   frames off, blink_on frames on). A gap of 2 to blink_off + 1 frames that ends with the
//   dot back is a blink: the first one presses; the dot staying on for longer than a blink's
//   on phase, or away for longer than an off phase, releases. A single lost frame is never a
//   press.
// - colour: a dot of the second colour (green) means the button is held.
#pragma once

#include "sensing/laser_detector.hpp"
#include "sensing/motion_filter.hpp"
#include "sensing/one_euro_filter.hpp"

#include <optional>
#include <vector>

namespace bubbles::sensing {

enum class LaserTrigger { blink, colour, both };

struct TrackerParams {
    int confirm_frames = 2;  // frames in a row with a dot before a track is born
    int max_missed = 10;     // frames in a row without a dot after which a track dies
    double gate_sigmas = 4;  // the farthest a dot may be from a prediction, in its σ
    double min_gate = 6;     // table pixels: never a smaller gate (a hand's tremor)
    double max_gate = 160;   // table pixels: never a larger one
    double merge_radius = 7; // table pixels: two predictions this near one dot share it
    LaserTrigger trigger = LaserTrigger::both;
    int blink_off = 3, blink_on = 3; // frames, at the camera's rate
    double rate = 30;                // frames a second, when a frame's time does not say
    MotionParams motion;
    bool smoothing = false; // the One Euro filter on top of the Kalman filter
    OneEuroParams one_euro;
};

struct LaserTrack {
    int id = 0;          // from 1, never reused
    warp::Vec2 at{0, 0}; // table coordinates: filtered, or predicted while coasting
    bool button = false; // the trigger is held
    bool seen = false;   // a dot was assigned to it in this frame
    int missed = 0;      // frames in a row without a dot
};

class LaserTracker {
public:
    explicit LaserTracker(TrackerParams params = {});
    // One frame's dots (table coordinates) at `time` seconds: the live tracks afterwards,
    // oldest first. A track that is away for longer than a blink's off phase is kept (it may
    // come back) but not reported.
    std::vector<LaserTrack> update(const std::vector<LaserDot>& dots, double time);
    const TrackerParams& params() const { return params_; }

private:
    struct Track {
        MotionFilter motion;
        LaserTrack state;
        int hits = 0; // frames with a dot since birth (confirmation)
        bool confirmed = false;
        int on_run = 0; // frames in a row with a dot
        bool blink_held = false, colour_held = false;
        std::optional<OneEuroFilter> smoother;
    };
    Track make_track(const LaserDot& dot);
    // The dot's cost under the track's prediction, or nullopt beyond the gate (`widen` times
    // as many σ, for a dot coming back).
    std::optional<double> cost(const Track& t, const LaserDot& dot, double widen) const;
    // Two dots that cross merge into one for a frame or two: whether the dot may be the
    // confirmed track's merged with another's, and how many tracks each dot may be.
    bool shares(const Track& t, const LaserDot& dot) const;
    std::vector<int> shared_dots(const std::vector<LaserDot>& dots) const;
    // A frame of the trigger: the dot seen (or none); `hidden` when a shared dot hides the
    // track, which tells neither way, so its run goes on as it was.
    void decode_trigger(Track& t, const LaserDot* dot, bool hidden);

    TrackerParams params_;
    std::vector<Track> tracks_;
    std::optional<double> last_time_;
    int next_id_ = 1;
};

} // namespace bubbles::sensing
