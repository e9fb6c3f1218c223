// Paper 6.4, mouse navigation: "mouse locations at the border of the screens automatically
// initiate a scrolling of the image contents by dynamically adjusting the focus". A pointer
// brought toward the outer edge of a bubble's context ring, resting there, slides the content
// under S towards it through the focus-change operation.
//
// The ring's outer band is also where header bars, menu bars and toolbars of ordinary apps
// end up, so the scroll must not start where the user is working a control: never while a
// button is held, while a popup of the window is open, or while the pointer rests where it
// clicked; only after the pointer moved toward the edge. It eases in, stops where the
// content's edge reaches S's edge (the content keeps covering S where it can), and one
// scroll is one step for undo.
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

    // Where the pointer is now, the bubble under it (null: none, or one of its popups) and
    // where on it.
    void pointer_at(const warp::Vec2& table, const Bubble* bubble, const ContentHit& hit);
    // A pointer button went down (nothing scrolls while one is held) or up (nor while the
    // pointer rests where it let go).
    void button(bool pressed);
    void stop();
    // "idle", "dwelling" (at the edge, waiting), "scrolling"; bubblectl stats shows it.
    const char* state() const;

private:
    void tick();
    // Whether the point (which hit the bubble there) lies in its edge band, where
    // scrolling starts.
    bool in_edge(const warp::Vec2& table, const Bubble& bubble, const ContentHit& hit) const;
    // Whether something on the bubble's window forbids scrolling now.
    bool held_off(const Bubble& bubble) const;
    // The focus offsets within which the content still covers S (or, narrower than S, stays
    // inside it).
    static warp::Rect covering_offsets(const warp::BubbleGeometry& g);

    Server& server_;
    Timer timer_;
    std::optional<uint32_t> target_; // the bubble being scrolled, or waited on
    bool scrolling_ = false;         // the dwell is over
    bool scrolled_ = false;          // it moved: undo is held over the scroll
    warp::Vec2 pointer_ = warp::Vec2::Zero();
    warp::Vec2 dwell_at_ = warp::Vec2::Zero(); // where the pointer came to rest
    // The last motion's distance to the outline of the bubble it was on.
    std::optional<uint32_t> last_bubble_;
    double last_distance_ = 0;
    int buttons_ = 0;
    // Where a button was let go: the pointer rests there until it moves off.
    std::optional<warp::Vec2> rest_;
    std::chrono::steady_clock::time_point since_, last_;
};

} // namespace bubbles
