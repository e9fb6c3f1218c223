#include "seat.hpp"

#include "compositor/server.hpp"

namespace bubbles {

void Seat::handle_request_set_selection(wlr_seat_request_set_selection_event* ev) {
    wlr_seat_set_selection(wlr, ev->source, ev->serial);
}

void Seat::handle_request_set_primary_selection(wlr_seat_request_set_primary_selection_event* ev) {
    wlr_seat_set_primary_selection(wlr, ev->source, ev->serial);
}

void Seat::handle_request_start_drag(wlr_seat_request_start_drag_event* ev) {
    if (wlr_seat_validate_pointer_grab_serial(wlr, ev->origin, ev->serial))
        wlr_seat_start_pointer_drag(wlr, ev->drag, ev->serial);
    else
        wlr_data_source_destroy(ev->drag->source);
}

// The drag's icon follows the pointer until the drag ends (the icon goes with it).
void Seat::handle_start_drag(wlr_drag* drag) {
    wlr_drag_icon* icon = drag->icon;
    if (!icon) return;
    drag_icon_ = icon;
    drag_icon_commit_.connect(&icon->surface->events.commit, [this](void*) { damage_drag_icon(); });
    drag_icon_destroy_.connect(&icon->events.destroy, [this](void*) {
        server_.damage_table(drag_icon_box_);
        drag_icon_ = nullptr;
        drag_icon_commit_.disconnect();
        drag_icon_destroy_.disconnect(); // last: this handler is its own
    });
    damage_drag_icon();
}

warp::Vec2 Seat::drag_icon_origin() const {
    return drag_icon_ ? warp::Vec2(cursor->x + drag_icon_->surface->sx,
                                   cursor->y + drag_icon_->surface->sy)
                      : warp::Vec2(cursor->x, cursor->y);
}

void Seat::damage_drag_icon() {
    if (!drag_icon_) return;
    server_.damage_table(drag_icon_box_);
    const warp::Vec2 at = drag_icon_origin();
    drag_icon_box_ = {at.x(), at.y(), at.x() + drag_icon_->surface->current.width,
                      at.y() + drag_icon_->surface->current.height};
    server_.damage_table(drag_icon_box_);
}

} // namespace bubbles
