#include "laser_seat.hpp"

#include "compositor/input/seat.hpp"
#include "compositor/interact/interaction.hpp"
#include "compositor/server.hpp"

namespace bubbles {

LaserSeat::LaserSeat(Server& server, const std::string& name, wlr_input_device* device)
    : server_(server)
    , seat_(wlr_seat_create(server.display, name.c_str()))
    , cursor_(wlr_cursor_create()) {
    wlr_seat_set_capabilities(seat_, WL_SEAT_CAPABILITY_POINTER);
    wlr_cursor_attach_output_layout(cursor_, server.output_layout);
    wlr_cursor_attach_input_device(cursor_, device);
    motion_absolute_.connect(&cursor_->events.motion_absolute, [this](void* data) {
        auto* ev = static_cast<wlr_event_pointer_motion_absolute*>(data);
        double lx = 0, ly = 0;
        wlr_cursor_absolute_to_layout_coords(cursor_, ev->device, ev->x, ev->y, &lx, &ly);
        wlr_cursor_warp_closest(cursor_, ev->device, lx, ly);
        if (server_.interaction->motion(ev->device, {cursor_->x, cursor_->y}, ev->time_msec))
            return;
        moved(ev->time_msec);
    });
    button_.connect(&cursor_->events.button, [this](void* data) {
        auto* ev = static_cast<wlr_event_pointer_button*>(data);
        wlr_idle_notify_activity(server_.idle, seat_);
        if (server_.interaction->button(ev->device, {cursor_->x, cursor_->y}, ev->button,
                                        ev->state == WLR_BUTTON_PRESSED, ev->time_msec))
            return;
        // The session locked since the laser last moved: its focus is taken again first, so
        // that the press reaches the locker or nothing.
        if (!server_.seat->allowed(seat_->pointer_state.focused_surface)) moved(ev->time_msec);
        if (ev->state == WLR_BUTTON_PRESSED) {
            const InputTarget t = server_.seat->target_at({cursor_->x, cursor_->y});
            if (t.bubble) {
                server_.raise(*t.bubble);
                server_.seat->focus(t.bubble);
            }
        }
        wlr_seat_pointer_notify_button(seat_, ev->time_msec, ev->button, ev->state);
    });
    frame_.connect(&cursor_->events.frame, [this](void*) { wlr_seat_pointer_notify_frame(seat_); });
}

LaserSeat::~LaserSeat() {
    motion_absolute_.disconnect();
    button_.disconnect();
    frame_.disconnect();
    wlr_cursor_destroy(cursor_);
    wlr_seat_destroy(seat_);
}

void LaserSeat::moved(uint32_t time_msec) {
    wlr_idle_notify_activity(server_.idle, seat_);
    const InputTarget t = server_.seat->target_at({cursor_->x, cursor_->y});
    if (!t.surface) {
        wlr_seat_pointer_clear_focus(seat_);
        return;
    }
    // A seat made while clients run is bound by them a round trip later: the surface is
    // entered again once its client has a pointer of this seat, or it would never know.
    const wlr_seat_client* client = seat_->pointer_state.focused_client;
    const bool reachable = client && !wl_list_empty(&client->pointers);
    if (seat_->pointer_state.focused_surface != t.surface || !reachable) {
        if (!reachable) wlr_seat_pointer_clear_focus(seat_);
        wlr_seat_pointer_notify_enter(seat_, t.surface, t.sx, t.sy);
    }
    wlr_seat_pointer_notify_motion(seat_, time_msec, t.sx, t.sy);
}

} // namespace bubbles
