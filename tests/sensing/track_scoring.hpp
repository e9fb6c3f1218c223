// Scores laser tracks against the simulator's truth, frame by frame, with the figures the
// tracking must meet: how many frames with a dot give a track near it, how close, how many
// rows are far from every pointer, id switches, and each trigger span decoded as one press
// and one release at the right time.
#pragma once

#include "sensing/laser_tracker.hpp"
#include "sensing/tabletop_sim.hpp"

#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace bubbles::sensing::test {

struct TrackRow {
    long frame = 0;
    int track = 0;
    double x = 0, y = 0;
    bool button = false;
};

struct TrackScore {
    long dot_frames = 0, dot_frames_tracked = 0; // pointer-frames with a dot; with a track ≤ 4 px
    double rms = 0;                              // of those tracked, px
    long rows = 0, far_rows = 0;                 // rows; farther than 8 px from every pointer
    std::vector<int> id_switches;                // per pointer
    long presses_expected = 0, presses_ok = 0, releases_ok = 0;
    long stray_presses = 0; // presses outside any span's window, or more than one in one
    std::vector<std::string> problems;

    double tracked_share() const {
        return dot_frames ? double(dot_frames_tracked) / dot_frames : 0;
    }
    double far_share() const { return rows ? double(far_rows) / rows : 0; }
};

inline TrackScore score_tracks(const TabletopSimulator& sim, long frames,
                               const std::vector<TrackRow>& rows) {
    TrackScore s;
    const double fps = sim.scene().fps;
    std::map<long, std::vector<TrackRow>> by_frame;
    for (const TrackRow& r : rows) by_frame[r.frame].push_back(r);
    const size_t lasers = sim.scene().lasers.size();
    std::vector<int> last_id(lasers, 0);
    s.id_switches.assign(lasers, 0);
    double sum2 = 0;
    // Button changes per track, kept with the pointer nearest the track at that frame.
    std::map<int, bool> button_of;
    struct Change {
        long frame;
        int pointer;
        bool pressed;
    };
    std::vector<Change> changes;
    for (long f = 0; f < frames; ++f) {
        const std::vector<SimPointer> truth = sim.pointers_at(double(f) / fps);
        const auto& here = by_frame[f];
        for (const SimPointer& p : truth) {
            if (!p.visible) continue;
            ++s.dot_frames;
            double best = 1e9;
            int id = 0;
            for (const TrackRow& r : here) {
                const double d = std::hypot(r.x - p.at.x(), r.y - p.at.y());
                if (d < best) best = d, id = r.track;
            }
            // Where two pointers meet, which track is whose is undecided: ids are compared
            // before and after such frames.
            bool crowded = false;
            for (const SimPointer& q : truth)
                if (q.laser != p.laser && (q.at - p.at).norm() < 8) crowded = true;
            if (best <= 4) {
                ++s.dot_frames_tracked;
                sum2 += best * best;
                int& last = last_id[size_t(p.laser)];
                if (!crowded) {
                    if (last && id != last) ++s.id_switches[size_t(p.laser)];
                    last = id;
                }
            }
        }
        for (const TrackRow& r : here) {
            ++s.rows;
            double best = 1e9;
            int nearest = -1;
            for (const SimPointer& p : truth) {
                const double d = std::hypot(r.x - p.at.x(), r.y - p.at.y());
                if (d < best) best = d, nearest = p.laser;
            }
            if (best > 8) ++s.far_rows;
            const bool was = button_of.count(r.track) && button_of[r.track];
            if (r.button != was) changes.push_back({f, nearest, r.button});
            button_of[r.track] = r.button;
        }
    }
    s.rms = s.dot_frames_tracked ? std::sqrt(sum2 / double(s.dot_frames_tracked)) : 1e9;
    // Each span: one press from its first frame to 3 frames after, one release from its end
    // to 6 frames after it.
    std::vector<bool> used(changes.size(), false);
    for (size_t li = 0; li < lasers; ++li)
        for (const auto& [from, to] : sim.scene().lasers[li].presses) {
            ++s.presses_expected;
            const long f0 = long(std::ceil(from * fps - 1e-9));
            const long f1 = long(std::ceil(to * fps - 1e-9)); // the first frame after the span
            int presses = 0, releases = 0;
            for (size_t c = 0; c < changes.size(); ++c) {
                const Change& ch = changes[c];
                if (ch.pointer != int(li)) continue;
                if (ch.pressed && ch.frame >= f0 && ch.frame <= f0 + 3) ++presses, used[c] = true;
                if (!ch.pressed && ch.frame >= f1 && ch.frame <= f1 + 6) ++releases, used[c] = true;
            }
            if (presses == 1) ++s.presses_ok;
            if (releases == 1) ++s.releases_ok;
            if (presses != 1 || releases != 1)
                s.problems.push_back("laser " + std::to_string(li) + " span from frame " +
                                     std::to_string(f0) + ": " + std::to_string(presses) +
                                     " presses, " + std::to_string(releases) + " releases");
        }
    for (size_t c = 0; c < changes.size(); ++c)
        if (!used[c] && changes[c].pressed) {
            ++s.stray_presses;
            s.problems.push_back("a press at frame " + std::to_string(changes[c].frame) +
                                 " outside every span");
        }
    return s;
}

} // namespace bubbles::sensing::test
