#include "seat.hpp"

#include "compositor/input/input_method_relay.hpp"
#include "compositor/input/key_bindings.hpp"
#include "compositor/input/libinput_settings.hpp"
#include "compositor/input/shortcuts_inhibitors.hpp"
#include "compositor/input/tablets.hpp"
#include "compositor/interact/interaction.hpp"
#include "compositor/security/session_lock.hpp"
#include "compositor/server.hpp"
#include "compositor/shell/layer_shell.hpp"
#include "compositor/shell/xwayland_shell.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <linux/input-event-codes.h>

namespace bubbles {

struct Seat::Keyboard {
    Keyboard(Seat& owner, wlr_input_device* dev, bool is_virtual)
        : seat(owner)
        , device(dev)
        , virtual_device(is_virtual) {
        wlr_keyboard* kb = dev->keyboard;
        modifiers.connect(&kb->events.modifiers, [this](void*) {
            if (!device->keyboard->keymap) return;
            wlr_seat_set_keyboard(seat.wlr, device);
            seat.keyboard_ready();
            if (!seat.keyboard_may_reach()) return;
            if (auto* grab = seat.input_method_->grab_for(device)) {
                wlr_input_method_keyboard_grab_v2_set_keyboard(grab, device->keyboard);
                wlr_input_method_keyboard_grab_v2_send_modifiers(grab,
                                                                 &device->keyboard->modifiers);
                return;
            }
            wlr_seat_keyboard_notify_modifiers(seat.wlr, &device->keyboard->modifiers);
        });
        key.connect(&kb->events.key,
                    [this](void* data) { handle_key(static_cast<wlr_event_keyboard_key*>(data)); });
        // A virtual keyboard that sets its keymap is about to type: it becomes the seat's
        // now, so that clients have the keymap (and the window its enter) before the first
        // key rather than with it (Xwayland drops a key that comes with a new keymap).
        keymap.connect(&kb->events.keymap, [this](void*) {
            if (!virtual_device || !device->keyboard->keymap) return;
            // Not from a real keyboard in use: its next key would come with a keymap change.
            if (wlr_input_device* current = seat.current_keyboard_device();
                current && current != device && !seat.is_virtual(current))
                return;
            wlr_seat_set_keyboard(seat.wlr, device);
            seat.keyboard_ready();
        });
    }

    void handle_key(wlr_event_keyboard_key* event) {
        wlr_keyboard* kb = device->keyboard;
        bool handled = false;
        wlr_idle_notify_activity(seat.server_.idle, seat.wlr); // every key is activity
        if (event->state == WL_KEYBOARD_KEY_STATE_PRESSED && kb->xkb_state) {
            const uint32_t keycode = event->keycode + 8;
            const xkb_keysym_t* syms = nullptr;
            const int n = xkb_state_key_get_syms(kb->xkb_state, keycode, &syms);
            const xkb_keysym_t* level0 = nullptr;
            const int n0 = xkb_keymap_key_get_syms_by_level(
                kb->keymap, keycode, xkb_state_key_get_layout(kb->xkb_state, keycode), 0, &level0);
            const uint32_t mods = wlr_keyboard_get_modifiers(kb);
            for (int i = 0; i < n; ++i) handled = seat.handle_binding(syms[i], mods) || handled;
            if (!handled && !seat.inhibited() && !seat.shortcuts_inhibitors_->active()) {
                // The configuration's bindings, matched on the key's first level too, so that
                // Shift+Tab is Tab with Shift whatever the layout makes of it.
                if (const Binding* b = match_binding(seat.server_.config.bindings, mods, level0,
                                                     std::max(n0, 0), syms, n)) {
                    run_binding(seat.server_, b->action);
                    handled = true;
                }
            }
        }
        if (handled) return;
        wlr_seat_set_keyboard(seat.wlr, device);
        seat.keyboard_ready();
        // Locked, no key reaches anything but the locker, whatever holds the keyboard.
        if (!seat.keyboard_may_reach()) return;
        // An input method composing text takes the keys (bindings have had theirs).
        if (auto* grab = seat.input_method_->grab_for(device)) {
            wlr_input_method_keyboard_grab_v2_set_keyboard(grab, kb);
            wlr_input_method_keyboard_grab_v2_send_key(grab, event->time_msec, event->keycode,
                                                       event->state);
            return;
        }
        wlr_seat_keyboard_notify_key(seat.wlr, event->time_msec, event->keycode, event->state);
    }

    Seat& seat;
    wlr_input_device* device;
    bool virtual_device;
    Listener modifiers, key, keymap, destroy;
};

Seat::Seat(Server& server)
    : wlr(wlr_seat_create(server.display, "seat0"))
    , cursor(wlr_cursor_create())
    , server_(server)
    , relative_(wlr_relative_pointer_manager_v1_create(server.display))
    , constraints_(wlr_pointer_constraints_v1_create(server.display))
    , edge_scroll_(server) {
    wlr_cursor_attach_output_layout(cursor, server.output_layout);
    apply_cursor_theme();

    new_input_.connect(&server.backend->events.new_input,
                       [this](void* data) { add_input(static_cast<wlr_input_device*>(data)); });
    auto* vptr = wlr_virtual_pointer_manager_v1_create(server.display);
    new_virtual_pointer_.connect(&vptr->events.new_virtual_pointer, [this](void* data) {
        auto* ev = static_cast<wlr_virtual_pointer_v1_new_pointer_event*>(data);
        wlr_input_device* dev = &ev->new_pointer->input_device;
        add_input(dev);
        if (ev->suggested_output) wlr_cursor_map_input_to_output(cursor, dev, ev->suggested_output);
    });
    // wlr-input-inhibitor (swaylock 1.7): while a client holds it, input reaches its
    // surfaces alone and no key binding runs.
    inhibit_ = wlr_input_inhibit_manager_create(server.display);
    inhibit_activate_.connect(&inhibit_->events.activate, [this](void*) {
        wlr_seat_pointer_clear_focus(wlr);
        if (wlr->keyboard_state.focused_surface && !allowed(wlr->keyboard_state.focused_surface))
            wlr_seat_keyboard_clear_focus(wlr);
        end_grab();
    });
    inhibit_deactivate_.connect(&inhibit_->events.deactivate, [this](void*) {
        // Unlocked. The lock screen's surface hands the keyboard back as it goes (focus_layer
        // on its unmap); a lock that had none gives it back now.
        give_keyboard_back();
    });
    shortcuts_inhibitors_ = std::make_unique<ShortcutsInhibitors>(server.display, wlr, [this] {
        return keyboard_target_ ? keyboard_target_ : wlr->keyboard_state.focused_surface;
    });
    gestures_ = std::make_unique<PointerGestures>(server.display, wlr, cursor);
    input_method_ = std::make_unique<InputMethodRelay>(
        server.display, wlr,
        InputMethodRelay::Hooks{
            .to_table = [this](wlr_surface* surface, double x,
                               double y) -> std::optional<warp::Vec2> {
                const Bubble* b = server_.bubble_of(surface);
                if (!b) return std::nullopt;
                const wlr_box geo = b->content().geometry();
                return b->table_point({x - geo.x, y - geo.y});
            },
            .damage = [this] { server_.damage_whole(); },
        });
    tablets_ = std::make_unique<Tablets>(
        server.display, wlr, cursor,
        Tablets::Hooks{
            .target =
                [this] {
                    return target_at({cursor->x, cursor->y});
                },
            .pointer_moved = [this](wlr_input_device* d, uint32_t t) { pointer_moved(d, t); },
            .pointer_button =
                [this](wlr_input_device* d, uint32_t t, uint32_t button, bool pressed) {
                    pointer_button(d, t, button,
                                   pressed ? WLR_BUTTON_PRESSED : WLR_BUTTON_RELEASED);
                    wlr_seat_pointer_notify_frame(wlr);
                },
            .pressed_on = [this](const InputTarget& t) { focus_clicked(t); },
            .activity = [this] { wlr_idle_notify_activity(server_.idle, wlr); },
        });
    auto* vkbd = wlr_virtual_keyboard_manager_v1_create(server.display);
    new_virtual_keyboard_.connect(&vkbd->events.new_virtual_keyboard, [this](void* data) {
        add_keyboard(&static_cast<wlr_virtual_keyboard_v1*>(data)->input_device, true);
    });

    motion_.connect(&cursor->events.motion, [this](void* data) {
        auto* ev = static_cast<wlr_event_pointer_motion*>(data);
        wlr_relative_pointer_manager_v1_send_relative_motion(
            relative_, wlr, uint64_t(ev->time_msec) * 1000, ev->delta_x, ev->delta_y,
            ev->unaccel_dx, ev->unaccel_dy);
        // A locked pointer stays where it is; the client still gets relative motion.
        if (active_constraint_ && active_constraint_->type == WLR_POINTER_CONSTRAINT_V1_LOCKED)
            return;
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
    });
    motion_absolute_.connect(&cursor->events.motion_absolute, [this](void* data) {
        auto* ev = static_cast<wlr_event_pointer_motion_absolute*>(data);
        double lx = 0, ly = 0;
        wlr_cursor_absolute_to_layout_coords(cursor, ev->device, ev->x, ev->y, &lx, &ly);
        wlr_relative_pointer_manager_v1_send_relative_motion(
            relative_, wlr, uint64_t(ev->time_msec) * 1000, lx - cursor->x, ly - cursor->y,
            lx - cursor->x, ly - cursor->y);
        wlr_cursor_warp_closest(cursor, ev->device, lx, ly);
        pointer_moved(ev->device, ev->time_msec);
    });
    button_.connect(&cursor->events.button, [this](void* data) {
        auto* ev = static_cast<wlr_event_pointer_button*>(data);
        pointer_button(ev->device, ev->time_msec, ev->button, ev->state);
    });
    axis_.connect(&cursor->events.axis, [this](void* data) {
        auto* ev = static_cast<wlr_event_pointer_axis*>(data);
        wlr_idle_notify_activity(server_.idle, wlr);
        wlr_seat_pointer_notify_axis(wlr, ev->time_msec, ev->orientation, ev->delta,
                                     ev->delta_discrete, ev->source);
    });
    frame_.connect(&cursor->events.frame, [this](void*) { wlr_seat_pointer_notify_frame(wlr); });

    // Touch points run through the same inverse mapping, each staying with the bubble it
    // went down on.
    touch_down_.connect(&cursor->events.touch_down, [this](void* data) {
        auto* ev = static_cast<wlr_event_touch_down*>(data);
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
    });
    touch_motion_.connect(&cursor->events.touch_motion, [this](void* data) {
        auto* ev = static_cast<wlr_event_touch_motion*>(data);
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
    });
    touch_up_.connect(&cursor->events.touch_up, [this](void* data) {
        auto* ev = static_cast<wlr_event_touch_up*>(data);
        const bool taken = server_.interaction->touch_up(ev->touch_id, ev->time_msec) ||
                           touch_taken_.count(ev->touch_id);
        touch_taken_.erase(ev->touch_id);
        if (taken) {
            touch_bubbles_.erase(ev->touch_id);
            return;
        }
        touch_bubbles_.erase(ev->touch_id);
        wlr_seat_touch_notify_up(wlr, ev->time_msec, ev->touch_id);
    });
    touch_frame_.connect(&cursor->events.touch_frame,
                         [this](void*) { wlr_seat_touch_notify_frame(wlr); });
    touch_cancel_.connect(&cursor->events.touch_cancel, [this](void*) {
        touch_bubbles_.clear();
        touch_taken_.clear();
    });

    request_cursor_.connect(&wlr->events.request_set_cursor, [this](void* data) {
        auto* ev = static_cast<wlr_seat_pointer_request_set_cursor_event*>(data);
        // The cursor image comes from the client under the pointer, and only from it.
        if (wlr->pointer_state.focused_client == ev->seat_client) {
            wlr_cursor_set_surface(cursor, ev->surface, ev->hotspot_x, ev->hotspot_y);
            cursor_image_ = nullptr;
        }
    });
    request_selection_.connect(&wlr->events.request_set_selection, [this](void* data) {
        auto* ev = static_cast<wlr_seat_request_set_selection_event*>(data);
        wlr_seat_set_selection(wlr, ev->source, ev->serial);
    });
    request_primary_.connect(&wlr->events.request_set_primary_selection, [this](void* data) {
        auto* ev = static_cast<wlr_seat_request_set_primary_selection_event*>(data);
        wlr_seat_set_primary_selection(wlr, ev->source, ev->serial);
    });
    request_drag_.connect(&wlr->events.request_start_drag, [this](void* data) {
        auto* ev = static_cast<wlr_seat_request_start_drag_event*>(data);
        if (wlr_seat_validate_pointer_grab_serial(wlr, ev->origin, ev->serial))
            wlr_seat_start_pointer_drag(wlr, ev->drag, ev->serial);
        else
            wlr_data_source_destroy(ev->drag->source);
    });
    // The drag's icon follows the pointer until the drag ends (the icon goes with it).
    start_drag_.connect(&wlr->events.start_drag, [this](void* data) {
        wlr_drag_icon* icon = static_cast<wlr_drag*>(data)->icon;
        if (!icon) return;
        drag_icon_ = icon;
        drag_icon_commit_.connect(&icon->surface->events.commit,
                                  [this](void*) { damage_drag_icon(); });
        drag_icon_destroy_.connect(&icon->events.destroy, [this](void*) {
            server_.damage_table(drag_icon_box_);
            drag_icon_ = nullptr;
            drag_icon_commit_.disconnect();
            drag_icon_destroy_.disconnect(); // last: this handler is its own
        });
        damage_drag_icon();
    });
    new_constraint_.connect(&constraints_->events.new_constraint,
                            [this](void*) { activate_constraint(); });
    update_capabilities();
}

Seat::~Seat() {
    input_method_.reset();
    tablets_.reset();  // its listeners are on the cursor
    gestures_.reset(); // its listeners are on the cursor
    keyboards_.clear();
    device_destroy_.clear();
    wlr_xcursor_manager_destroy(xcursor_);
    wlr_cursor_destroy(cursor);
}

void Seat::add_input(wlr_input_device* device) {
    switch (device->type) {
    case WLR_INPUT_DEVICE_KEYBOARD:
        add_keyboard(device, false);
        return;
    case WLR_INPUT_DEVICE_POINTER:
        ++pointers_;
        break;
    case WLR_INPUT_DEVICE_TOUCH:
        has_touch_ = true;
        break;
    case WLR_INPUT_DEVICE_TABLET_TOOL:
        // A pen is a pointer too, for the windows that know no tablets.
        ++pointers_;
        tablets_->add(device);
        break;
    default:
        return;
    }
    wlr_cursor_attach_input_device(cursor, device);
    apply_input_settings(device, server_.config.inputs);
    pointing_devices_.push_back(device);
    auto l = std::make_unique<Listener>();
    Listener* raw = l.get();
    device_destroy_.push_back(std::move(l));
    raw->connect(&device->events.destroy, [this, raw, device, type = device->type](void*) {
        std::erase(pointing_devices_, device);
        if (type == WLR_INPUT_DEVICE_POINTER || type == WLR_INPUT_DEVICE_TABLET_TOOL) --pointers_;
        update_capabilities();
        device_destroy_.remove_if([raw](const auto& x) { return x.get() == raw; });
    });
    update_capabilities();
}

void Seat::add_keyboard(wlr_input_device* device, bool virtual_device) {
    auto kb = std::make_unique<Keyboard>(*this, device, virtual_device);
    Keyboard* k = kb.get();
    keyboards_.push_back(std::move(kb));
    // A virtual keyboard brings its own keymap; real ones take the configured one.
    if (!virtual_device) {
        const KeyboardConfig& c = server_.config.keyboard;
        xkb_rule_names names{};
        names.layout = c.layout.empty() ? nullptr : c.layout.c_str();
        names.variant = c.variant.empty() ? nullptr : c.variant.c_str();
        names.options = c.options.empty() ? nullptr : c.options.c_str();
        names.model = c.model.empty() ? nullptr : c.model.c_str();
        xkb_context* ctx = xkb_context_new(XKB_CONTEXT_NO_FLAGS);
        xkb_keymap* keymap = xkb_keymap_new_from_names(ctx, &names, XKB_KEYMAP_COMPILE_NO_FLAGS);
        if (!keymap) {
            wlr_log(WLR_ERROR,
                    "keyboard: layout '%s' variant '%s' does not compile; using the default",
                    c.layout.c_str(), c.variant.c_str());
            keymap = xkb_keymap_new_from_names(ctx, nullptr, XKB_KEYMAP_COMPILE_NO_FLAGS);
        }
        if (keymap) wlr_keyboard_set_keymap(device->keyboard, keymap);
        xkb_keymap_unref(keymap);
        xkb_context_unref(ctx);
        wlr_keyboard_set_repeat_info(device->keyboard, c.repeat_rate, c.repeat_delay);
    }
    k->destroy.connect(&device->events.destroy, [this, k](void*) {
        // This handler lives in k, which the removal destroys: nothing captured after it.
        Seat* self = this;
        self->keyboards_.remove_if([k](const auto& x) { return x.get() == k; });
        self->update_capabilities();
    });
    // A keyboard becomes the seat's only once it has a keymap: wlroots would otherwise hand
    // clients an invalid keymap fd, and libwayland then drops every later event to them. A
    // virtual keyboard sets its keymap before its first key, and the key makes it current.
    if (device->keyboard->keymap) wlr_seat_set_keyboard(wlr, device);
    update_capabilities();
}

wlr_input_device* Seat::current_keyboard_device() const {
    wlr_keyboard* kb = wlr_seat_get_keyboard(wlr);
    for (const auto& k : keyboards_)
        if (k->device->keyboard == kb) return k->device;
    return nullptr;
}

bool Seat::is_virtual(const wlr_input_device* device) const {
    for (const auto& k : keyboards_)
        if (k->device == device) return k->virtual_device;
    return false;
}

void Seat::apply_input_config() {
    for (wlr_input_device* device : pointing_devices_)
        apply_input_settings(device, server_.config.inputs);
}

void Seat::apply_keyboard_config() {
    std::vector<wlr_input_device*> real;
    for (const auto& k : keyboards_)
        if (!k->virtual_device) real.push_back(k->device);
    // Rebuilding the keyboard state is simplest done by re-adding each real keyboard.
    keyboards_.remove_if([](const auto& k) { return !k->virtual_device; });
    for (wlr_input_device* d : real) add_keyboard(d, false);
}

void Seat::update_capabilities() {
    // Pointer and keyboard are always offered, even with no device plugged in: a client
    // that lost its wl_keyboard when the last keyboard went would miss the first keys of the
    // next one (a virtual keyboard types at once), and the cursor exists without a mouse.
    uint32_t caps = WL_SEAT_CAPABILITY_POINTER | WL_SEAT_CAPABILITY_KEYBOARD;
    if (has_touch_) caps |= WL_SEAT_CAPABILITY_TOUCH;
    wlr_seat_set_capabilities(wlr, caps);
}

bool Seat::inhibited() const {
    return inhibit_->active_client != nullptr ||
           (server_.session_lock && server_.session_lock->locked());
}

bool Seat::allowed(wlr_surface* surface) const {
    if (server_.session_lock && server_.session_lock->locked())
        return server_.session_lock->allows(surface);
    return !inhibit_->active_client ||
           (surface && wl_resource_get_client(surface->resource) == inhibit_->active_client);
}

bool Seat::keyboard_may_reach() const {
    return !(server_.session_lock && server_.session_lock->locked()) ||
           allowed(wlr->keyboard_state.focused_surface);
}

void Seat::lock_changed() {
    const SessionLock& lock = *server_.session_lock;
    if (lock.locked()) {
        end_grab();
        // A client's grab (an open menu's) would keep the keyboard and pointer from the
        // locker: the grabs end (the menu is told to close), touches are cancelled.
        wlr_seat_pointer_end_grab(wlr);
        wlr_seat_keyboard_end_grab(wlr);
        wlr_seat_touch_end_grab(wlr);
        for (bool cancelled = true; cancelled;) {
            cancelled = false;
            wlr_touch_point* point;
            wl_list_for_each(point, &wlr->touch_state.touch_points, link) {
                if (point->surface && !allowed(point->surface)) {
                    wlr_seat_touch_notify_cancel(wlr, point->surface);
                    cancelled = true;
                    break;
                }
            }
        }
        touch_bubbles_.clear();
        wlr_seat_pointer_notify_clear_focus(wlr);
        // The keyboard to the lock surface of the output under the pointer, else to any.
        wlr_output* under =
            wlr_output_layout_output_at(server_.output_layout, cursor->x, cursor->y);
        wlr_surface* target = lock.surface_on(under);
        if (!target) target = lock.any_surface();
        if (target) {
            if (wlr->keyboard_state.focused_surface != target) keyboard_enter(target);
        } else {
            keyboard_target_ = nullptr;
            keyboard_target_destroy_.disconnect();
            wlr_seat_keyboard_clear_focus(wlr);
        }
        pointer_moved(nullptr, 0);
        return;
    }
    give_keyboard_back();
}

void Seat::give_keyboard_back() {
    // To the layer surface that had it (a launcher open when the lock came), else to the
    // bubble that had it; the pointer enters what is under it again.
    if (layer_focus_) {
        keyboard_enter(layer_focus_);
    } else {
        Bubble* back = focused_;
        focused_ = nullptr;
        focus(back);
    }
    pointer_moved(nullptr, 0);
}

InputTarget Seat::target_at(const warp::Vec2& table) const {
    // While a client inhibits input (a lock screen), nothing else takes the pointer.
    InputTarget t = unfiltered_target_at(table);
    return allowed(t.surface) ? t : InputTarget{};
}

InputTarget Seat::unfiltered_target_at(const warp::Vec2& table) const {
    InputTarget t;
    // Locked: the locker's surfaces are all there is.
    if (server_.session_lock && server_.session_lock->locked()) {
        t.surface = server_.session_lock->surface_at(table, t.sx, t.sy);
        return t;
    }
    if ((t.surface = server_.layer_shell->surface_at(table, LayerShell::Band::above, t.sx, t.sy)))
        return t;
    // Popups lie over every bubble, unwarped: the point goes to them as it is.
    const auto& bubbles = server_.bubbles();
    for (auto it = bubbles.rbegin(); it != bubbles.rend(); ++it) {
        const std::vector<PlacedPopup> placed = server_.popups_of(**it);
        if (const PlacedPopup* p = popup_at(placed, table, t.sx, t.sy)) {
            t.bubble = it->get();
            t.surface = p->surface;
            t.on_popup = true;
            return t;
        }
    }
    if (Bubble* b = server_.bubble_at(table, &t.hit)) {
        t.bubble = b;
        t.surface = b->content().surface_at(t.hit.surface.x(), t.hit.surface.y(), t.sx, t.sy);
        if (t.surface) return t;
        // On the bubble but not on a surface (an input region): nothing takes the point,
        // and nothing beneath it either.
        return t;
    }
    t.surface = server_.layer_shell->surface_at(table, LayerShell::Band::below, t.sx, t.sy);
    return t;
}

bool Seat::start_modifier_grab(const InputTarget& t, uint32_t button) {
    // As in sway's floating windows: Super and the left button drag a bubble, the right one
    // resizes its window by the corner nearest the pointer, whatever the client under the
    // pointer would have done with the click.
    wlr_keyboard* keyboard = wlr_seat_get_keyboard(wlr);
    if (!t.bubble || t.on_popup || (button != BTN_LEFT && button != BTN_RIGHT) || !keyboard ||
        !(wlr_keyboard_get_modifiers(keyboard) & WLR_MODIFIER_LOGO))
        return false;
    const warp::Vec2 at(cursor->x, cursor->y);
    if (button == BTN_LEFT) {
        begin_grab(PointerGrab::move(*t.bubble, at, button));
        return true;
    }
    if (!t.bubble->has_warp()) return false;
    const warp::BubbleGeometry& g = t.bubble->geometry();
    const warp::Vec2 window = g.surface_point(t.hit.content);
    const uint32_t edges = (window.x() < g.content_w / 2 ? WLR_EDGE_LEFT : WLR_EDGE_RIGHT) |
                           (window.y() < g.content_h / 2 ? WLR_EDGE_TOP : WLR_EDGE_BOTTOM);
    auto grab = PointerGrab::resize(*t.bubble, at, button, edges);
    if (!grab) return false;
    begin_grab(*grab);
    return true;
}

Bubble* Seat::requesting_bubble(const Content& content, std::optional<uint32_t> serial) const {
    // The request must come from a press still held: xdg-shell names the press by its
    // serial; Xwayland's requests carry none, so a button must be down.
    if (grab_ || inhibited()) return nullptr;
    if (serial ? !wlr_seat_validate_pointer_grab_serial(wlr, nullptr, *serial)
               : wlr->pointer_state.button_count == 0)
        return nullptr;
    // A window may show in several bubbles (clones): the one pressed is the one under the
    // pointer.
    if (pointer_bubble_ && &pointer_bubble_->content() == &content) return pointer_bubble_;
    return nullptr;
}

bool Seat::request_move(const Content& content, std::optional<uint32_t> serial) {
    Bubble* b = requesting_bubble(content, serial);
    if (!b) return false;
    begin_grab(PointerGrab::move(*b, {cursor->x, cursor->y}, wlr->pointer_state.grab_button));
    return true;
}

bool Seat::request_resize(const Content& content, std::optional<uint32_t> serial, uint32_t edges) {
    Bubble* b = requesting_bubble(content, serial);
    if (!b) return false;
    auto grab =
        PointerGrab::resize(*b, {cursor->x, cursor->y}, wlr->pointer_state.grab_button, edges);
    if (!grab) return false;
    begin_grab(*grab);
    return true;
}

void Seat::begin_grab(PointerGrab grab) {
    grab_ = grab;
    settling_.reset();
    // The client sees the pointer leave: it gets no motion while its window is held.
    wlr_seat_pointer_notify_clear_focus(wlr);
    const char* image = grab.kind() == PointerGrab::Kind::move
                            ? "grabbing"
                            : wlr_xcursor_get_resize_name(static_cast<wlr_edges>(grab.edges()));
    show_cursor(image);
    if (Bubble* b = server_.find_bubble(grab.bubble());
        b && grab.kind() == PointerGrab::Kind::resize)
        b->content().set_resizing(true);
}

void Seat::end_grab() {
    if (!grab_) return;
    const PointerGrab grab = *grab_;
    grab_.reset();
    Bubble* b = server_.find_bubble(grab.bubble());
    if (!b) return;
    grab.end(server_.operations);
    if (grab.kind() != PointerGrab::Kind::resize) return;
    b->content().set_resizing(false);
    settling_ = grab;
    settle_until_ = std::chrono::steady_clock::now() + std::chrono::seconds(1);
}

void Seat::content_resized(Bubble& bubble) {
    if (grab_ && grab_->bubble() == bubble.id()) {
        grab_->resized(server_.operations, bubble);
        return;
    }
    if (!settling_ || settling_->bubble() != bubble.id()) return;
    if (std::chrono::steady_clock::now() > settle_until_) {
        settling_.reset();
        return;
    }
    const bool done = settling_->resized(server_.operations, bubble);
    settling_->end(server_.operations);
    if (done) settling_.reset();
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

const char* Seat::grab_name() const {
    if (!grab_) return nullptr;
    return grab_->kind() == PointerGrab::Kind::move ? "move" : "resize";
}

const char* Seat::edge_scroll_state() const {
    return edge_scroll_.state();
}

const char* Seat::pen_path() const {
    return tablets_->pen_path();
}

uint32_t Seat::modifiers() const {
    wlr_keyboard* keyboard = wlr_seat_get_keyboard(wlr);
    return keyboard ? wlr_keyboard_get_modifiers(keyboard) : 0;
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

void Seat::keyboard_enter(wlr_surface* surface) {
    if (surface != keyboard_target_) {
        keyboard_target_ = surface;
        keyboard_target_destroy_.connect(&surface->events.destroy, [this](void*) {
            keyboard_target_ = nullptr;
            keyboard_target_destroy_.disconnect();
        });
        shortcuts_inhibitors_->follow_focus();
    }
    // With no keyboard there is no keymap: an enter now would bring modifiers before any
    // keymap, which some clients (fuzzel) do not survive. The first keyboard enters it.
    wlr_keyboard* kb = wlr_seat_get_keyboard(wlr);
    if (!kb || !kb->keymap) {
        wlr_seat_keyboard_clear_focus(wlr);
        return;
    }
    wlr_seat_keyboard_notify_enter(wlr, surface, kb->keycodes, kb->num_keycodes, &kb->modifiers);
}

void Seat::keyboard_ready() {
    if (keyboard_target_ && wlr->keyboard_state.focused_surface != keyboard_target_)
        keyboard_enter(keyboard_target_);
}

void Seat::focus(Bubble* bubble) {
    if (bubble && !allowed(bubble->content().surface())) {
        // Locked: the bubble is focused for later, the keyboard stays with the lock.
        if (focused_) focused_->content().set_activated(false);
        focused_ = bubble;
        return;
    }
    if (bubble == focused_ && !(bubble && layer_focus_ && !layer_exclusive())) return;
    if (focused_) focused_->content().set_activated(false);
    focused_ = bubble;
    // An exclusive layer surface (a launcher, a lock screen) keeps the keyboard; an
    // on-demand one gives it up to the bubble clicked.
    if (layer_focus_ && layer_exclusive()) return;
    layer_focus_ = nullptr;
    if (wlr_surface* exclusive = server_.layer_shell->exclusive_keyboard()) {
        keyboard_enter(exclusive);
        return;
    }
    if (!bubble || !bubble->content().surface()) {
        keyboard_target_ = nullptr;
        keyboard_target_destroy_.disconnect();
        wlr_seat_keyboard_clear_focus(wlr);
        shortcuts_inhibitors_->follow_focus();
        return;
    }
    bubble->content().set_activated(true);
    keyboard_enter(bubble->content().surface());
}

bool Seat::layer_exclusive() const {
    if (!layer_focus_ || !wlr_surface_is_layer_surface(layer_focus_)) return false;
    const wlr_layer_surface_v1* l = wlr_layer_surface_v1_from_wlr_surface(layer_focus_);
    return l && l->current.keyboard_interactive ==
                    ZWLR_LAYER_SURFACE_V1_KEYBOARD_INTERACTIVITY_EXCLUSIVE;
}

void Seat::focus_layer(wlr_surface* surface) {
    if (surface && !allowed(surface)) return;
    if (surface) {
        layer_focus_ = surface;
        keyboard_enter(surface);
        return;
    }
    // The layer surface went: the keyboard goes back to the bubble that had it.
    layer_focus_ = nullptr;
    Bubble* back = focused_;
    focused_ = nullptr;
    focus(back);
}

void Seat::bubble_going(Bubble& bubble) {
    if (pointer_bubble_ == &bubble) pointer_bubble_ = nullptr;
    if (grab_ && grab_->bubble() == bubble.id()) grab_.reset();
    if (settling_ && settling_->bubble() == bubble.id()) settling_.reset();
    for (auto& [id, b] : touch_bubbles_)
        if (b == &bubble) b = nullptr;
    if (focused_ != &bubble) return;
    focused_ = nullptr;
    // A dialog hands the keyboard back to its window at once; otherwise the next bubble
    // down takes it, as in a stacking window manager.
    Bubble* next = nullptr;
    if (wlr_surface* parent = bubble.content().parent_surface()) next = server_.bubble_of(parent);
    if (next == &bubble) next = nullptr;
    if (!next)
        for (const auto& b : server_.bubbles())
            if (b.get() != &bubble && &b->content() != &bubble.content()) next = b.get();
    focus(next);
}

bool Seat::handle_binding(xkb_keysym_t sym, uint32_t modifiers) {
    // VT switching on a session (DRM from a TTY).
    if (sym >= XKB_KEY_XF86Switch_VT_1 && sym <= XKB_KEY_XF86Switch_VT_12) {
        if (wlr_session* session = wlr_backend_get_session(server_.backend)) {
            wlr_session_change_vt(session,
                                  static_cast<unsigned>(sym - XKB_KEY_XF86Switch_VT_1 + 1));
            return true;
        }
        return false;
    }
    const uint32_t ctrl_alt = WLR_MODIFIER_CTRL | WLR_MODIFIER_ALT;
    // Not while locked: ending the compositor would open what the lock keeps shut.
    const bool locked = server_.session_lock && server_.session_lock->locked();
    if (!locked && (modifiers & ctrl_alt) == ctrl_alt && sym == XKB_KEY_BackSpace) {
        server_.terminate();
        return true;
    }
    return false;
}

} // namespace bubbles
