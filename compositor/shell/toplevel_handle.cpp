#include "toplevel_handle.hpp"

#include "compositor/bubble/bubble.hpp"
#include "compositor/input/seat.hpp"
#include "compositor/server.hpp"

namespace bubbles {

ToplevelHandle::ToplevelHandle(Server& server, Content& content)
    : server_(server)
    , content_(content)
    , handle_(wlr_foreign_toplevel_handle_v1_create(server.foreign_toplevels)) {
    set_title(content.title());
    set_app_id(content.app_id());
    // A taskbar's click: the window comes to the front with the keyboard, as in sway.
    request_activate_.connect(&handle_->events.request_activate, [this](void*) {
        if (Bubble* b = server_.bubble_of(content_)) {
            server_.raise(*b);
            server_.seat->focus(b);
        }
    });
    request_close_.connect(&handle_->events.request_close, [this](void*) { content_.close(); });
    request_fullscreen_.connect(&handle_->events.request_fullscreen, [this](void* data) {
        const auto* ev = static_cast<wlr_foreign_toplevel_handle_v1_fullscreen_event*>(data);
        if (Bubble* b = server_.bubble_of(content_))
            server_.operations.fill(b->id(),
                                    ev->fullscreen ? WindowFill::output : WindowFill::none);
    });
    request_maximize_.connect(&handle_->events.request_maximize, [this](void* data) {
        const auto* ev = static_cast<wlr_foreign_toplevel_handle_v1_maximized_event*>(data);
        if (Bubble* b = server_.bubble_of(content_))
            server_.operations.fill(b->id(), ev->maximized ? WindowFill::table : WindowFill::none);
    });
}

ToplevelHandle::~ToplevelHandle() {
    // The listeners go first: destroying the handle emits its own destroy, not these.
    request_activate_.disconnect();
    request_close_.disconnect();
    request_fullscreen_.disconnect();
    request_maximize_.disconnect();
    wlr_foreign_toplevel_handle_v1_destroy(handle_);
}

void ToplevelHandle::set_title(const std::string& title) {
    wlr_foreign_toplevel_handle_v1_set_title(handle_, title.c_str());
}

void ToplevelHandle::set_app_id(const std::string& app_id) {
    wlr_foreign_toplevel_handle_v1_set_app_id(handle_, app_id.c_str());
}

void ToplevelHandle::set_activated(bool activated) {
    wlr_foreign_toplevel_handle_v1_set_activated(handle_, activated);
}

void ToplevelHandle::set_state(bool fullscreen, bool maximized) {
    wlr_foreign_toplevel_handle_v1_set_fullscreen(handle_, fullscreen);
    wlr_foreign_toplevel_handle_v1_set_maximized(handle_, maximized);
}

void ToplevelHandle::set_on_output(wlr_output* output, bool on) {
    if (on)
        wlr_foreign_toplevel_handle_v1_output_enter(handle_, output);
    else
        wlr_foreign_toplevel_handle_v1_output_leave(handle_, output);
}

} // namespace bubbles
