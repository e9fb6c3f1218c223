// Where a window's popups show on the table. Menus and tooltips are read item by item, and
// the ring's compression makes them unreadable: they are drawn upright and unwarped (one
// surface pixel to a table pixel) above every bubble, hanging from the table point where the
// bubble shows their anchor, and slid back onto the output there should they stick out.
// Input reaches them through the same placement, so a click lands on the item it shows.
#pragma once

#include "compositor/bubble/bubble.hpp"

#include <functional>
#include <vector>

namespace bubbles {

struct PlacedPopup {
    wlr_surface* surface = nullptr;
    warp::Rect table; // its box on the table, upright, 1:1
};

// How a popup tree's content coordinates become table coordinates (table = content +
// offset): its anchor goes where the bubble shows that point (a point off the content rect R
// as the nearest point of R shows).
std::optional<warp::Vec2> popup_offset(const Bubble& host, const warp::Vec2& anchor);

// The part of the table a popup is kept on, by the table point it hangs from.
using AreaAt = std::function<warp::Rect(const warp::Vec2&)>;

// Every surface of the trees (the bubble's content's popups), back to front, each tree slid
// into the area at its anchor.
std::vector<PlacedPopup> place_popups(const Bubble& host, const std::vector<PopupTree>& trees,
                                      const AreaAt& area_at);

// The topmost placed surface that takes input at a table point (its input region), and the
// point in that surface's coordinates; null when none does.
const PlacedPopup* popup_at(const std::vector<PlacedPopup>& placed, const warp::Vec2& table,
                            double& sx, double& sy);

// The union of the boxes (an empty rectangle when there are none).
warp::Rect extent_of(const std::vector<PlacedPopup>& placed);

} // namespace bubbles
