#include "input_method_relay.hpp"

namespace bubbles {

namespace {

wl_client* client_of(wlr_surface* surface) {
    return surface ? wl_resource_get_client(surface->resource) : nullptr;
}

} // namespace

InputMethodRelay::InputMethodRelay(wl_display* display, wlr_seat* seat, Hooks hooks)
    : seat_(seat)
    , hooks_(std::move(hooks))
    , text_inputs_(wlr_text_input_manager_v3_create(display))
    , input_methods_(wlr_input_method_manager_v2_create(display)) {
    new_text_input_.connect(&text_inputs_->events.text_input, [this](void* data) {
        add_text_input(static_cast<wlr_text_input_v3*>(data));
    });
    new_input_method_.connect(&input_methods_->events.input_method, [this](void* data) {
        add_input_method(static_cast<wlr_input_method_v2*>(data));
    });
    focus_change_.connect(&seat->keyboard_state.events.focus_change, [this](void* data) {
        focus_changed(static_cast<wlr_seat_keyboard_focus_change_event*>(data)->new_surface);
    });
}

InputMethodRelay::~InputMethodRelay() {
    popups_.clear();
    inputs_.clear();
}

wlr_input_method_keyboard_grab_v2* InputMethodRelay::grab_for(wlr_input_device* keyboard) const {
    if (!grab_ || !input_method_) return nullptr;
    // The input method's own virtual keyboard types into the window: its keys pass.
    if (wlr_virtual_keyboard_v1* vk = wlr_input_device_get_virtual_keyboard(keyboard))
        if (wl_resource_get_client(vk->resource) == wl_resource_get_client(input_method_->resource))
            return nullptr;
    return grab_;
}

void InputMethodRelay::add_text_input(wlr_text_input_v3* wlr) {
    auto entry = std::make_unique<TextInput>();
    TextInput* ti = entry.get();
    ti->wlr = wlr;
    inputs_.push_back(std::move(entry));
    // A window may stay enabled while it loses the keyboard (foot does) and enable again
    // when it has it back: either way, its first commit with the keyboard activates.
    const auto enabled = [this, wlr](void*) {
        if (wlr->current_enabled && wlr == active()) activate(wlr);
    };
    ti->enable.connect(&wlr->events.enable, enabled);
    ti->commit.connect(&wlr->events.commit, enabled);
    ti->disable.connect(&wlr->events.disable, [this, wlr](void*) {
        if (wlr->focused_surface == seat_->keyboard_state.focused_surface) deactivate();
    });
    ti->destroy.connect(&wlr->events.destroy, [this, ti](void*) {
        // The handler dies with the entry: what it needs after is copied first.
        InputMethodRelay* self = this;
        const bool was_active = ti->wlr->current_enabled &&
                                ti->wlr->focused_surface == seat_->keyboard_state.focused_surface;
        inputs_.remove_if([ti](const auto& t) { return t.get() == ti; });
        if (was_active) self->deactivate();
    });
    // A window that asks once it has the keyboard is told at once.
    wlr_surface* focused = seat_->keyboard_state.focused_surface;
    if (focused && client_of(focused) == wl_resource_get_client(wlr->resource))
        wlr_text_input_v3_send_enter(wlr, focused);
}

void InputMethodRelay::add_input_method(wlr_input_method_v2* im) {
    if (input_method_) {
        // One input method per seat, as the protocol says.
        wlr_input_method_v2_send_unavailable(im);
        return;
    }
    input_method_ = im;
    im_commit_.connect(&im->events.commit, [this](void*) { deliver(); });
    im_new_popup_.connect(&im->events.new_popup_surface, [this](void* data) {
        add_popup(static_cast<wlr_input_popup_surface_v2*>(data));
    });
    im_grab_.connect(&im->events.grab_keyboard, [this](void* data) {
        grab_ = static_cast<wlr_input_method_keyboard_grab_v2*>(data);
        if (wlr_keyboard* kb = wlr_seat_get_keyboard(seat_))
            wlr_input_method_keyboard_grab_v2_set_keyboard(grab_, kb);
        grab_destroy_.connect(&grab_->events.destroy, [this](void*) {
            grab_ = nullptr;
            grab_destroy_.disconnect();
            // The window's idea of the modifiers may be stale after the grab.
            if (wlr_keyboard* kb = wlr_seat_get_keyboard(seat_))
                wlr_seat_keyboard_notify_modifiers(seat_, &kb->modifiers);
        });
    });
    im_destroy_.connect(&im->events.destroy, [this](void*) {
        input_method_ = nullptr;
        activated_ = false;
        grab_ = nullptr;
        grab_destroy_.disconnect();
        im_commit_.disconnect();
        im_new_popup_.disconnect();
        im_grab_.disconnect();
        im_destroy_.disconnect();
        // What it left half-typed goes from the window.
        if (wlr_text_input_v3* ti = active()) {
            wlr_text_input_v3_send_preedit_string(ti, nullptr, 0, 0);
            wlr_text_input_v3_send_done(ti);
        }
    });
    if (wlr_text_input_v3* ti = active()) activate(ti);
}

void InputMethodRelay::focus_changed(wlr_surface* surface) {
    for (const auto& t : inputs_)
        if (t->wlr->focused_surface && t->wlr->focused_surface != surface)
            wlr_text_input_v3_send_leave(t->wlr);
    deactivate();
    // The window's text inputs are told it has the keyboard; one still enabled from before
    // is composed for at once, the others when they enable in answer.
    for (const auto& t : inputs_)
        if (surface && !t->wlr->focused_surface &&
            client_of(surface) == wl_resource_get_client(t->wlr->resource))
            wlr_text_input_v3_send_enter(t->wlr, surface);
    if (wlr_text_input_v3* ti = active()) activate(ti);
}

wlr_text_input_v3* InputMethodRelay::active() const {
    wlr_surface* focused = seat_->keyboard_state.focused_surface;
    if (!focused) return nullptr;
    for (const auto& t : inputs_)
        if (t->wlr->focused_surface == focused && t->wlr->current_enabled) return t->wlr;
    return nullptr;
}

void InputMethodRelay::activate(wlr_text_input_v3* ti) {
    if (!input_method_) return;
    if (!activated_) wlr_input_method_v2_send_activate(input_method_);
    activated_ = true;
    send_state(ti);
}

void InputMethodRelay::add_popup(wlr_input_popup_surface_v2* wlr) {
    auto entry = std::make_unique<Popup>();
    Popup* p = entry.get();
    p->wlr = wlr;
    popups_.push_back(std::move(entry));
    p->map.connect(&wlr->events.map, [this](void*) { hooks_.damage(); });
    p->unmap.connect(&wlr->events.unmap, [this](void*) { hooks_.damage(); });
    p->commit.connect(&wlr->surface->events.commit, [this](void*) { hooks_.damage(); });
    p->destroy.connect(&wlr->events.destroy, [this, p](void*) {
        InputMethodRelay* self = this; // the handler dies with the popup
        popups_.remove_if([p](const auto& x) { return x.get() == p; });
        self->hooks_.damage();
    });
    send_rectangle(wlr);
}

void InputMethodRelay::send_rectangle(wlr_input_popup_surface_v2* popup) {
    const std::optional<wlr_box> cursor = text_cursor();
    if (!cursor) return;
    // The popup's corner is at the cursor's bottom-left: the cursor is just above it.
    wlr_box box{0, -cursor->height, cursor->width, cursor->height};
    wlr_input_popup_surface_v2_send_text_input_rectangle(popup, &box);
}

std::optional<wlr_box> InputMethodRelay::text_cursor() const {
    wlr_text_input_v3* ti = active();
    if (!ti || !input_method_ || !activated_) return std::nullopt;
    return ti->current.cursor_rectangle;
}

std::optional<warp::Vec2> InputMethodRelay::popup_origin() const {
    const std::optional<wlr_box> cursor = text_cursor();
    if (!cursor) return std::nullopt;
    return hooks_.to_table(active()->focused_surface, cursor->x, cursor->y + cursor->height);
}

void InputMethodRelay::for_each_popup(
    const std::function<void(wlr_surface*, const warp::Vec2&)>& visit) const {
    if (popups_.empty()) return;
    const std::optional<warp::Vec2> at = popup_origin();
    if (!at) return;
    for (const auto& p : popups_)
        if (p->wlr->mapped && p->wlr->surface) visit(p->wlr->surface, *at);
}

void InputMethodRelay::send_state(wlr_text_input_v3* ti) {
    const auto& state = ti->current;
    if (ti->active_features & WLR_TEXT_INPUT_V3_FEATURE_SURROUNDING_TEXT)
        wlr_input_method_v2_send_surrounding_text(
            input_method_, state.surrounding.text ? state.surrounding.text : "",
            state.surrounding.cursor, state.surrounding.anchor);
    wlr_input_method_v2_send_text_change_cause(input_method_, state.text_change_cause);
    if (ti->active_features & WLR_TEXT_INPUT_V3_FEATURE_CONTENT_TYPE)
        wlr_input_method_v2_send_content_type(input_method_, state.content_type.hint,
                                              state.content_type.purpose);
    wlr_input_method_v2_send_done(input_method_);
    if (!popups_.empty()) {
        for (const auto& p : popups_) send_rectangle(p->wlr);
        hooks_.damage();
    }
}

void InputMethodRelay::deactivate() {
    if (!input_method_ || !activated_) return;
    activated_ = false;
    if (!popups_.empty()) hooks_.damage();
    wlr_input_method_v2_send_deactivate(input_method_);
    wlr_input_method_v2_send_done(input_method_);
}

void InputMethodRelay::deliver() {
    wlr_text_input_v3* ti = active();
    if (!ti || !input_method_) return;
    const auto& im = input_method_->current;
    if (im.preedit.text)
        wlr_text_input_v3_send_preedit_string(ti, im.preedit.text,
                                              uint32_t(im.preedit.cursor_begin),
                                              uint32_t(im.preedit.cursor_end));
    if (im.commit_text) wlr_text_input_v3_send_commit_string(ti, im.commit_text);
    if (im.delete_.before_length || im.delete_.after_length)
        wlr_text_input_v3_send_delete_surrounding_text(ti, im.delete_.before_length,
                                                       im.delete_.after_length);
    wlr_text_input_v3_send_done(ti);
}

} // namespace bubbles
