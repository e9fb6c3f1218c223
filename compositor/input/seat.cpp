#include "seat_keyboard.hpp"

#include "compositor/input/input_method_relay.hpp"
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
        handle_new_virtual_pointer(static_cast<wlr_virtual_pointer_v1_new_pointer_event*>(data));
    });
    // wlr-input-inhibitor (swaylock 1.7): while a client holds it, input reaches its
    // surfaces alone and no key binding runs.
    inhibit_ = wlr_input_inhibit_manager_create(server.display);
    inhibit_activate_.connect(&inhibit_->events.activate,
                              [this](void*) { handle_inhibit_activate(); });
    inhibit_deactivate_.connect(&inhibit_->events.deactivate,
                                [this](void*) { handle_inhibit_deactivate(); });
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
        handle_new_virtual_keyboard(static_cast<wlr_virtual_keyboard_v1*>(data));
    });

    // The cursor's signals (seat_cursor.cpp), its touch points' (seat_touch.cpp), and the
    // seat's requests for the cursor image, selections and drags (seat_drag.cpp).
    motion_.connect(&cursor->events.motion, [this](void* data) {
        handle_cursor_motion(static_cast<wlr_event_pointer_motion*>(data));
    });
    motion_absolute_.connect(&cursor->events.motion_absolute, [this](void* data) {
        handle_cursor_motion_absolute(static_cast<wlr_event_pointer_motion_absolute*>(data));
    });
    button_.connect(&cursor->events.button, [this](void* data) {
        handle_cursor_button(static_cast<wlr_event_pointer_button*>(data));
    });
    axis_.connect(&cursor->events.axis, [this](void* data) {
        handle_cursor_axis(static_cast<wlr_event_pointer_axis*>(data));
    });
    frame_.connect(&cursor->events.frame, [this](void*) { wlr_seat_pointer_notify_frame(wlr); });
    touch_down_.connect(&cursor->events.touch_down, [this](void* data) {
        handle_touch_down(static_cast<wlr_event_touch_down*>(data));
    });
    touch_motion_.connect(&cursor->events.touch_motion, [this](void* data) {
        handle_touch_motion(static_cast<wlr_event_touch_motion*>(data));
    });
    touch_up_.connect(&cursor->events.touch_up, [this](void* data) {
        handle_touch_up(static_cast<wlr_event_touch_up*>(data));
    });
    touch_frame_.connect(&cursor->events.touch_frame,
                         [this](void*) { wlr_seat_touch_notify_frame(wlr); });
    touch_cancel_.connect(&cursor->events.touch_cancel, [this](void*) { handle_touch_cancel(); });
    request_cursor_.connect(&wlr->events.request_set_cursor, [this](void* data) {
        handle_request_set_cursor(static_cast<wlr_seat_pointer_request_set_cursor_event*>(data));
    });
    request_selection_.connect(&wlr->events.request_set_selection, [this](void* data) {
        handle_request_set_selection(static_cast<wlr_seat_request_set_selection_event*>(data));
    });
    request_primary_.connect(&wlr->events.request_set_primary_selection, [this](void* data) {
        handle_request_set_primary_selection(
            static_cast<wlr_seat_request_set_primary_selection_event*>(data));
    });
    request_drag_.connect(&wlr->events.request_start_drag, [this](void* data) {
        handle_request_start_drag(static_cast<wlr_seat_request_start_drag_event*>(data));
    });
    start_drag_.connect(&wlr->events.start_drag,
                        [this](void* data) { handle_start_drag(static_cast<wlr_drag*>(data)); });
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

void Seat::handle_inhibit_activate() {
    wlr_seat_pointer_clear_focus(wlr);
    if (wlr->keyboard_state.focused_surface && !allowed(wlr->keyboard_state.focused_surface))
        wlr_seat_keyboard_clear_focus(wlr);
    end_grab();
}

void Seat::handle_inhibit_deactivate() {
    // Unlocked. The lock screen's surface hands the keyboard back as it goes (focus_layer on
    // its unmap); a lock that had none gives it back now.
    give_keyboard_back();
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

void Seat::apply_input_config() {
    for (wlr_input_device* device : pointing_devices_)
        apply_input_settings(device, server_.config.inputs);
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

} // namespace bubbles
