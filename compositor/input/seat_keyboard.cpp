#include "seat_keyboard.hpp"

#include "compositor/input/input_method_relay.hpp"
#include "compositor/input/key_bindings.hpp"
#include "compositor/input/shortcuts_inhibitors.hpp"
#include "compositor/security/session_lock.hpp"
#include "compositor/server.hpp"

#include <algorithm>

namespace bubbles {

Seat::Keyboard::Keyboard(Seat& owner, wlr_input_device* dev, bool is_virtual)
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
            wlr_input_method_keyboard_grab_v2_send_modifiers(grab, &device->keyboard->modifiers);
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

void Seat::Keyboard::handle_key(wlr_event_keyboard_key* event) {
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

void Seat::apply_keyboard_config() {
    std::vector<wlr_input_device*> real;
    for (const auto& k : keyboards_)
        if (!k->virtual_device) real.push_back(k->device);
    // Rebuilding the keyboard state is simplest done by re-adding each real keyboard.
    keyboards_.remove_if([](const auto& k) { return !k->virtual_device; });
    for (wlr_input_device* d : real) add_keyboard(d, false);
}

bool Seat::keyboard_may_reach() const {
    return !(server_.session_lock && server_.session_lock->locked()) ||
           allowed(wlr->keyboard_state.focused_surface);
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

void Seat::handle_new_virtual_keyboard(wlr_virtual_keyboard_v1* keyboard) {
    add_keyboard(&keyboard->input_device, true);
}

} // namespace bubbles
