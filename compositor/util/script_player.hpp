// Rows played at their times, from the moment play is called: the loop the scripted devices
// share (touch, tablet and laser scripts). Rows of the same time are handed over together,
// as one frame of the device; a row is due when its time has come, and the player waits on
// the event loop for the next, never blocking it.
#pragma once

#include "timer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <span>
#include <vector>

namespace bubbles {

// Row has a `double t_ms`, the rows in order of it.
template <class Row> class ScriptPlayer {
public:
    using Frame = std::function<void(std::span<const Row>)>;

    // on_end runs once the last row has been handed over.
    ScriptPlayer(wl_event_loop* loop, Frame on_frame, std::function<void()> on_end = {})
        : on_frame_(std::move(on_frame))
        , on_end_(std::move(on_end))
        , timer_(std::make_unique<Timer>(loop, [this] { step(); })) {}

    // Starts the rows now (a script playing stops first); its first rows may be handed over
    // before this returns.
    void play(std::vector<Row> rows) {
        rows_ = std::move(rows);
        next_ = 0;
        start_ = std::chrono::steady_clock::now();
        if (!rows_.empty()) step();
    }
    bool playing() const { return next_ < rows_.size(); }
    // The rows of the script played last.
    const std::vector<Row>& rows() const { return rows_; }
    double duration_ms() const { return rows_.empty() ? 0 : rows_.back().t_ms; }

private:
    void step() {
        const double elapsed =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_)
                .count();
        while (next_ < rows_.size() && rows_[next_].t_ms <= elapsed + 0.5) {
            const size_t first = next_;
            const double t = rows_[next_].t_ms;
            while (next_ < rows_.size() && rows_[next_].t_ms == t) ++next_;
            on_frame_(std::span<const Row>(rows_.data() + first, next_ - first));
        }
        if (next_ < rows_.size()) {
            timer_->arm(std::max(1, int(std::ceil(rows_[next_].t_ms - elapsed))));
        } else if (on_end_) {
            on_end_();
        }
    }

    Frame on_frame_;
    std::function<void()> on_end_;
    std::vector<Row> rows_;
    size_t next_ = 0;
    std::chrono::steady_clock::time_point start_;
    std::unique_ptr<Timer> timer_;
};

} // namespace bubbles
