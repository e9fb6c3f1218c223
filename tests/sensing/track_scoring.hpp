// Scores laser tracks against the simulator's truth, frame by frame, with the figures the
// tracking must meet: how many frames with a dot give a track near it, how close, how many
// rows are far from their pointer, id switches, and each trigger span decoded as one press
// and one release at the right time. Tracks and pointers are paired each frame by least total
// distance, where pointers cross too: nothing is left out of the score.
#pragma once

#include "sensing/assignment.hpp"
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
    long dot_frames = 0, dot_frames_tracked = 0; // pointer-frames with a dot; its track ≤ 4 px
    double rms = 0;                              // of those tracked, px
    long rows = 0, far_rows = 0;                 // rows; farther than 8 px from their pointer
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
    // Button changes per track, kept with the pointer the track was matched with at that frame.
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
        // Which track is whose: the pairing of pointers (seen or not, so that a blinked-off
        // pointer keeps its coasting track) and rows of least total distance, crossings
        // included: two tracks that swap pointers where the dots meet count as switches.
        // Where two pointers are at one point either pairing fits: a pointer keeps its last
        // track unless another fits better by more than a margin.
        constexpr double keep_margin = 2; // px
        std::vector<std::vector<double>> distance(truth.size(), std::vector<double>(here.size()));
        std::vector<std::vector<double>> cost = distance;
        for (size_t p = 0; p < truth.size(); ++p)
            for (size_t r = 0; r < here.size(); ++r) {
                distance[p][r] =
                    std::hypot(here[r].x - truth[p].at.x(), here[r].y - truth[p].at.y());
                const int last = last_id[size_t(truth[p].laser)];
                cost[p][r] = distance[p][r] + (last && here[r].track != last ? keep_margin : 0);
            }
        const std::vector<int> row_of = assign_min_cost(cost, 1e300);
        std::vector<int> pointer_of(here.size(), -1);
        for (size_t p = 0; p < truth.size(); ++p)
            if (row_of[p] >= 0) pointer_of[size_t(row_of[p])] = int(p);
        for (size_t p = 0; p < truth.size(); ++p) {
            if (!truth[p].visible) continue;
            ++s.dot_frames;
            if (row_of[p] < 0) continue;
            const double d = distance[p][size_t(row_of[p])];
            if (d > 4) continue;
            ++s.dot_frames_tracked;
            sum2 += d * d;
            const int id = here[size_t(row_of[p])].track;
            int& last = last_id[size_t(truth[p].laser)];
            if (last && id != last) ++s.id_switches[size_t(truth[p].laser)];
            last = id;
        }
        for (size_t r = 0; r < here.size(); ++r) {
            const TrackRow& row = here[r];
            ++s.rows;
            // Far: from its own pointer, or (a row no pointer took) from every pointer.
            int pointer = -1;
            double d = 1e9;
            if (pointer_of[r] >= 0) {
                pointer = truth[size_t(pointer_of[r])].laser;
                d = distance[size_t(pointer_of[r])][r];
            } else {
                for (size_t p = 0; p < truth.size(); ++p)
                    if (distance[p][r] < d) d = distance[p][r], pointer = truth[p].laser;
            }
            if (d > 8) ++s.far_rows;
            const bool was = button_of.count(row.track) && button_of[row.track];
            if (row.button != was) changes.push_back({f, pointer, row.button});
            button_of[row.track] = row.button;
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
