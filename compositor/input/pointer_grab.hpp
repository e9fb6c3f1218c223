// A pointer that holds a bubble while its button is down: Super and a button on any bubble
// (left moves, right resizes, as sway does with floating windows), or a client's own title
// bar or border asking for it (xdg-shell move and resize requests). Meanwhile the client
// gets no pointer events; the grab goes when the button that started it is let go.
#pragma once

#include "warp/geometry.hpp"

#include <cstdint>
#include <optional>

namespace bubbles {

class Bubble;
class Operations;

class PointerGrab {
public:
    enum class Kind { move, resize };

    // The bubble follows the pointer, keeping the offset it had when the button went down.
    static PointerGrab move(const Bubble& bubble, const warp::Vec2& pointer, uint32_t button);
    // The window is resized by the edges (wlr_edges bits) that follow the pointer; the
    // opposite edges stay where they are on the table. Null when the bubble has no warp yet.
    static std::optional<PointerGrab> resize(const Bubble& bubble, const warp::Vec2& pointer,
                                             uint32_t button, uint32_t edges);

    Kind kind() const { return kind_; }
    uint32_t bubble() const { return bubble_; }
    uint32_t button() const { return button_; }
    uint32_t edges() const { return edges_; }
    // The pointer moved: the bubble is dragged, or its window asked for a new size. False
    // when the bubble is gone (the grab ends).
    bool motion(Operations& ops, Bubble& bubble, const warp::Vec2& pointer);
    // The window took a new size: the bubble is placed so that the fixed edges stay put.
    // True once the window has the size asked last.
    bool resized(Operations& ops, Bubble& bubble);
    void end(Operations& ops) const;

private:
    PointerGrab(Kind kind, uint32_t bubble, uint32_t button)
        : kind_(kind)
        , bubble_(bubble)
        , button_(button) {}
    // The window point (its own coordinates) that stays fixed while it is resized.
    warp::Vec2 anchor(double width, double height) const;

    Kind kind_;
    uint32_t bubble_;
    uint32_t button_;
    uint32_t edges_ = 0;
    warp::Vec2 offset_ = warp::Vec2::Zero();        // move: pointer → pose translation
    warp::Vec2 start_pointer_ = warp::Vec2::Zero(); // resize: where the button went down
    int start_w_ = 0, start_h_ = 0;
    int asked_w_ = 0, asked_h_ = 0;
    warp::Vec2 anchor_table_ = warp::Vec2::Zero(); // resize: where the fixed point stays
};

} // namespace bubbles
