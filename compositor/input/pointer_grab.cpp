#include "pointer_grab.hpp"

#include "compositor/bubble/bubble.hpp"
#include "compositor/ops/operations.hpp"
#include "compositor/wlr.hpp"

#include <algorithm>
#include <cmath>

namespace bubbles {

namespace {

// Smaller than this a window shows nothing of use, and a bubble cannot be warped.
constexpr int min_window_size = 32;

} // namespace

PointerGrab PointerGrab::move(const Bubble& bubble, const warp::Vec2& pointer, uint32_t button) {
    PointerGrab grab(Kind::move, bubble.id(), button);
    grab.offset_ = bubble.pose().translation - pointer;
    return grab;
}

std::optional<PointerGrab> PointerGrab::resize(const Bubble& bubble, const warp::Vec2& pointer,
                                               uint32_t button, uint32_t edges) {
    if (!bubble.has_warp() ||
        !(edges & (WLR_EDGE_LEFT | WLR_EDGE_RIGHT | WLR_EDGE_TOP | WLR_EDGE_BOTTOM)))
        return std::nullopt;
    PointerGrab grab(Kind::resize, bubble.id(), button);
    grab.edges_ = edges;
    grab.start_pointer_ = pointer;
    grab.start_w_ = grab.asked_w_ = static_cast<int>(bubble.geometry().content_w);
    grab.start_h_ = grab.asked_h_ = static_cast<int>(bubble.geometry().content_h);
    grab.anchor_table_ = bubble.content_to_table().apply(grab.anchor(grab.start_w_, grab.start_h_) +
                                                         bubble.geometry().focus_offset);
    return grab;
}

warp::Vec2 PointerGrab::anchor(double width, double height) const {
    // The edge opposite the one that is dragged, or the middle on an axis that is not.
    const auto along = [](bool low, bool high, double extent) {
        return low && !high ? extent : high && !low ? 0.0 : extent / 2;
    };
    return {along(edges_ & WLR_EDGE_LEFT, edges_ & WLR_EDGE_RIGHT, width),
            along(edges_ & WLR_EDGE_TOP, edges_ & WLR_EDGE_BOTTOM, height)};
}

bool PointerGrab::motion(Operations& ops, Bubble& bubble, const warp::Vec2& pointer) {
    if (kind_ == Kind::move) return !ops.drag(bubble_, pointer + offset_);
    // The pointer's way in the window's own pixels: the bubble may be turned and scaled.
    const warp::Similarity to_table = bubble.content_to_table();
    const warp::Similarity turn_back{1 / to_table.scale, -to_table.angle, warp::Vec2::Zero()};
    const warp::Vec2 d = turn_back.apply(pointer - start_pointer_);
    const auto extent = [](int start, double delta, bool low, bool high) {
        const double grown = start + (high ? delta : 0) - (low ? delta : 0);
        return std::max(min_window_size, static_cast<int>(std::lround(grown)));
    };
    const int w = extent(start_w_, d.x(), edges_ & WLR_EDGE_LEFT, edges_ & WLR_EDGE_RIGHT);
    const int h = extent(start_h_, d.y(), edges_ & WLR_EDGE_TOP, edges_ & WLR_EDGE_BOTTOM);
    if (w != asked_w_ || h != asked_h_) {
        asked_w_ = w;
        asked_h_ = h;
        bubble.content().configure(w, h);
    }
    return true;
}

bool PointerGrab::resized(Operations& ops, Bubble& bubble) {
    if (kind_ != Kind::resize || !bubble.has_warp()) return true;
    const warp::BubbleGeometry& g = bubble.geometry();
    const warp::Vec2 now =
        bubble.content_to_table().apply(anchor(g.content_w, g.content_h) + g.focus_offset);
    ops.drag(bubble_, bubble.pose().translation + (anchor_table_ - now));
    return static_cast<int>(g.content_w) == asked_w_ && static_cast<int>(g.content_h) == asked_h_;
}

void PointerGrab::end(Operations& ops) const {
    ops.drop(bubble_);
}

} // namespace bubbles
