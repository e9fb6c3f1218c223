// Paper 6.4, mouse navigation: "mouse locations at the border of the screens automatically
// initiate a scrolling of the image contents by dynamically adjusting the focus". A pointer
// that rests in the outer edge of a bubble's context ring for a moment slides the content
// under S towards it, through the focus-change operation, until it moves away.
#pragma once

#include "compositor/bubble/bubble.hpp"
#include "compositor/util/timer.hpp"

#include <chrono>
#include <cstdint>
#include <optional>

namespace bubbles {

class Server;

class EdgeScroll {
public:
    explicit EdgeScroll(Server& server);

    // Where the pointer is now, the bubble under it (null: none) and where on it.
    void pointer_at(const warp::Vec2& table, const Bubble* bubble, const ContentHit& hit);
    void stop();
    bool scrolling() const { return target_.has_value(); }

private:
    void tick();
    // Whether the point (which hit the bubble there) lies in its edge band, where
    // scrolling starts.
    bool in_edge(const warp::Vec2& table, const Bubble& bubble, const ContentHit& hit) const;

    Server& server_;
    Timer timer_;
    std::optional<uint32_t> target_; // the bubble being scrolled
    warp::Vec2 pointer_ = warp::Vec2::Zero();
    std::chrono::steady_clock::time_point since_, last_;
};

} // namespace bubbles
