#include "seat.hpp"

#include "compositor/interact/interaction.hpp"
#include "compositor/server.hpp"

namespace bubbles {

// Touch points run through the same inverse mapping, each staying with the bubble it went
// down on.
void Seat::handle_touch_down(wlr_event_touch_down* ev) {
    wlr_idle_notify_activity(server_.idle, wlr);
    double lx = 0, ly = 0;
    wlr_cursor_absolute_to_layout_coords(cursor, ev->device, ev->x, ev->y, &lx, &ly);
    // Each finger has a mode of its own: a gesture or the pie menu may take it.
    if (server_.interaction->touch_down(ev->touch_id, {lx, ly}, ev->time_msec)) {
        touch_taken_.insert(ev->touch_id);
        return;
    }
    const InputTarget t = target_at({lx, ly});
    if (!t.surface) return;
    if (t.bubble) {
        server_.raise(*t.bubble);
        focus(t.bubble);
    }
    touch_bubbles_[ev->touch_id] = t.bubble;
    wlr_seat_touch_notify_down(wlr, t.surface, ev->time_msec, ev->touch_id, t.sx, t.sy);
}

void Seat::handle_touch_motion(wlr_event_touch_motion* ev) {
    wlr_idle_notify_activity(server_.idle, wlr);
    double lx = 0, ly = 0;
    wlr_cursor_absolute_to_layout_coords(cursor, ev->device, ev->x, ev->y, &lx, &ly);
    if (server_.interaction->touch_motion(ev->touch_id, {lx, ly}, ev->time_msec) ||
        touch_taken_.count(ev->touch_id))
        return;
    const auto it = touch_bubbles_.find(ev->touch_id);
    if (it == touch_bubbles_.end() || !it->second) return;
    const ContentHit h = it->second->hit({lx, ly});
    if (h.region == BubbleRegion::none) return;
    const wlr_box geo = it->second->content().geometry();
    wlr_seat_touch_notify_motion(wlr, ev->time_msec, ev->touch_id, h.surface.x() + geo.x,
                                 h.surface.y() + geo.y);
}

void Seat::handle_touch_up(wlr_event_touch_up* ev) {
    const bool taken = server_.interaction->touch_up(ev->touch_id, ev->time_msec) ||
                       touch_taken_.count(ev->touch_id);
    touch_taken_.erase(ev->touch_id);
    touch_bubbles_.erase(ev->touch_id);
    if (!taken) wlr_seat_touch_notify_up(wlr, ev->time_msec, ev->touch_id);
}

void Seat::handle_touch_cancel() {
    touch_bubbles_.clear();
    touch_taken_.clear();
}

} // namespace bubbles
