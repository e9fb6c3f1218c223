#include "seat.hpp"

#include "compositor/interact/interaction.hpp"
#include "compositor/security/session_lock.hpp"
#include "compositor/server.hpp"
#include "compositor/shell/xwayland_shell.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <linux/input-event-codes.h>

namespace bubbles {

void Seat::handle_new_virtual_pointer(wlr_virtual_pointer_v1_new_pointer_event* event) {
    wlr_input_device* dev = &event->new_pointer->input_device;
    add_input(dev);
    if (event->suggested_output)
        wlr_cursor_map_input_to_output(cursor, dev, event->suggested_output);
}

void Seat::handle_cursor_motion(wlr_event_pointer_motion* ev) {
    wlr_relative_pointer_manager_v1_send_relative_motion(
        relative_, wlr, uint64_t(ev->time_msec) * 1000, ev->delta_x, ev->delta_y, ev->unaccel_dx,
        ev->unaccel_dy);
    // A locked pointer stays where it is; the client still gets relative motion.
    if (active_constraint_ && active_constraint_->type == WLR_POINTER_CONSTRAINT_V1_LOCKED) return;
    // A confined pointer moves only where the point it maps to (through the inverse warp)
    // stays in the surface's confinement region: it stops at the region's warped edge.
    if (active_constraint_ && active_constraint_->type == WLR_POINTER_CONSTRAINT_V1_CONFINED) {
        const InputTarget t = target_at({cursor->x + ev->delta_x, cursor->y + ev->delta_y});
        if (t.surface != active_constraint_->surface ||
            !pixman_region32_contains_point(&active_constraint_->region,
                                            static_cast<int>(std::floor(t.sx)),
                                            static_cast<int>(std::floor(t.sy)), nullptr))
            return;
    }
    wlr_cursor_move(cursor, ev->device, ev->delta_x, ev->delta_y);
    pointer_moved(ev->device, ev->time_msec);
}

void Seat::handle_cursor_motion_absolute(wlr_event_pointer_motion_absolute* ev) {
    double lx = 0, ly = 0;
    wlr_cursor_absolute_to_layout_coords(cursor, ev->device, ev->x, ev->y, &lx, &ly);
    wlr_relative_pointer_manager_v1_send_relative_motion(
        relative_, wlr, uint64_t(ev->time_msec) * 1000, lx - cursor->x, ly - cursor->y,
        lx - cursor->x, ly - cursor->y);
    wlr_cursor_warp_closest(cursor, ev->device, lx, ly);
    pointer_moved(ev->device, ev->time_msec);
}

void Seat::handle_cursor_button(wlr_event_pointer_button* ev) {
    pointer_button(ev->device, ev->time_msec, ev->button, ev->state);
}

void Seat::handle_cursor_axis(wlr_event_pointer_axis* ev) {
    wlr_idle_notify_activity(server_.idle, wlr);
    wlr_seat_pointer_notify_axis(wlr, ev->time_msec, ev->orientation, ev->delta, ev->delta_discrete,
                                 ev->source);
}

void Seat::handle_request_set_cursor(wlr_seat_pointer_request_set_cursor_event* ev) {
    // The cursor image comes from the client under the pointer, and only from it.
    if (wlr->pointer_state.focused_client == ev->seat_client) {
        wlr_cursor_set_surface(cursor, ev->surface, ev->hotspot_x, ev->hotspot_y);
        cursor_image_ = nullptr;
    }
}

void Seat::pointer_moved(wlr_input_device* device, uint32_t time_msec) {
    wlr_idle_notify_activity(server_.idle, wlr);
    damage_drag_icon();
    if (grab_) {
        Bubble* b = server_.find_bubble(grab_->bubble());
        if (!b || !grab_->motion(server_.operations, *b, {cursor->x, cursor->y})) grab_.reset();
        return;
    }
    if (server_.interaction->motion(device, {cursor->x, cursor->y}, time_msec)) return;
    const InputTarget t = target_at({cursor->x, cursor->y});
    pointer_bubble_ = t.bubble;
    edge_scroll_.pointer_at({cursor->x, cursor->y}, t.on_popup ? nullptr : t.bubble, t.hit);
    if (!t.surface) {
        show_cursor("left_ptr");
        wlr_seat_pointer_clear_focus(wlr);
        return;
    }
    if (wlr->pointer_state.focused_surface != t.surface) {
        wlr_seat_pointer_notify_enter(wlr, t.surface, t.sx, t.sy);
        activate_constraint();
    }
    wlr_seat_pointer_notify_motion(wlr, time_msec, t.sx, t.sy);
}

void Seat::pointer_button(wlr_input_device* device, uint32_t time_msec, uint32_t button,
                          wlr_button_state state) {
    wlr_idle_notify_activity(server_.idle, wlr);
    edge_scroll_.button(state == WLR_BUTTON_PRESSED);
    if (grab_) {
        // Other buttons go nowhere while a bubble is held; the one that holds it lets go.
        if (button != grab_->button() || state != WLR_BUTTON_RELEASED) return;
        end_grab();
        // The seat counts the button up: a client whose request began the grab saw it go
        // down (nothing is sent, the pointer is on no surface now).
        wlr_seat_pointer_notify_button(wlr, time_msec, button, state);
        pointer_moved(device, time_msec);
        return;
    }
    // The pointer's mode, a gesture or a pie menu may take the button.
    if (server_.interaction->button(device, {cursor->x, cursor->y}, button,
                                    state == WLR_BUTTON_PRESSED, time_msec))
        return;
    if (state == WLR_BUTTON_PRESSED) {
        const InputTarget t = target_at({cursor->x, cursor->y});
        focus_clicked(t);
        if (start_modifier_grab(t, button)) return;
    }
    wlr_seat_pointer_notify_button(wlr, time_msec, button, state);
}

void Seat::focus_clicked(const InputTarget& t) {
    if (t.bubble) {
        server_.raise(*t.bubble);
        focus(t.bubble);
    } else if (t.surface) {
        // A layer surface that takes the keyboard takes it on a click (on demand).
        wlr_surface* root = wlr_surface_get_root_surface(t.surface);
        if (wlr_surface_is_layer_surface(root) &&
            wlr_layer_surface_v1_from_wlr_surface(root)->current.keyboard_interactive !=
                ZWLR_LAYER_SURFACE_V1_KEYBOARD_INTERACTIVITY_NONE)
            focus_layer(root);
    }
}

void Seat::activate_constraint() {
    wlr_surface* s = wlr->pointer_state.focused_surface;
    wlr_pointer_constraint_v1* c =
        s ? wlr_pointer_constraints_v1_constraint_for_surface(constraints_, s, wlr) : nullptr;
    if (c == active_constraint_) return;
    if (active_constraint_) wlr_pointer_constraint_v1_send_deactivated(active_constraint_);
    active_constraint_ = c;
    constraint_destroy_.disconnect();
    if (c) {
        wlr_pointer_constraint_v1_send_activated(c);
        constraint_destroy_.connect(&c->events.destroy, [this](void*) {
            active_constraint_ = nullptr;
            constraint_destroy_.disconnect();
        });
    }
}

void Seat::show_cursor(const char* name) {
    cursor_image_ = name;
    wlr_xcursor_manager_set_cursor_image(xcursor_, name, cursor);
}

void Seat::output_scale(float scale) {
    // wlr_cursor draws an output the theme's image for its scale when there is one; else a
    // scale-1 image at half the size it should have on a scale-2 output.
    cursor_scales_.insert(scale);
    if (!wlr_xcursor_manager_load(xcursor_, scale))
        wlr_log(WLR_ERROR, "no cursor theme at scale %.2f", static_cast<double>(scale));
    if (cursor_image_) show_cursor(cursor_image_);
}

void Seat::apply_cursor_theme() {
    // The environment bubbles was started with is the default, kept apart from what this
    // sets, so that a theme dropped from the configuration goes back to it.
    if (!started_env_) {
        const char* theme = std::getenv("XCURSOR_THEME");
        const char* size = std::getenv("XCURSOR_SIZE");
        started_env_ =
            std::pair{theme ? std::string(theme) : std::string(), size ? std::atoi(size) : 0};
    }
    const Config& c = server_.config;
    const std::string name = c.cursor_theme.empty() ? started_env_->first : c.cursor_theme;
    const int size = c.cursor_size               ? *c.cursor_size
                     : started_env_->second >= 8 ? started_env_->second
                                                 : 24;
    if (xcursor_ && name == cursor_theme_ && size == cursor_size_) return;
    cursor_theme_ = name;
    cursor_size_ = size;
    if (xcursor_) wlr_xcursor_manager_destroy(xcursor_);
    xcursor_ = wlr_xcursor_manager_create(name.empty() ? nullptr : name.c_str(),
                                          static_cast<uint32_t>(size));
    // Clients that draw their own cursors (GTK, Qt, Xwayland's) read the same theme, as in
    // sway.
    if (name.empty())
        unsetenv("XCURSOR_THEME");
    else
        setenv("XCURSOR_THEME", name.c_str(), 1);
    setenv("XCURSOR_SIZE", std::to_string(size).c_str(), 1);
    cursor_scales_.insert(1.0f);
    for (float scale : cursor_scales_)
        if (!wlr_xcursor_manager_load(xcursor_, scale))
            wlr_log(WLR_ERROR, "cursor theme '%s' has no images at scale %.2f",
                    name.empty() ? "default" : name.c_str(), static_cast<double>(scale));
    if (cursor_image_) show_cursor(cursor_image_);
    if (server_.xwayland) server_.xwayland->give_default_cursor();
}

const wlr_xcursor_image* Seat::theme_image(const char* name) const {
    wlr_xcursor* x = wlr_xcursor_manager_get_xcursor(xcursor_, name, 1);
    return x && x->image_count > 0 ? x->images[0] : nullptr;
}

} // namespace bubbles
