// A window's entry in wlr-foreign-toplevel-management, the list that taskbars and docks
// (waybar's wlr/taskbar) show: its title, app id, states and outputs, and the requests
// those programs send back (activate, close, fullscreen, maximise). xdg-shell and X11
// windows share it, so that a taskbar lists both kinds alike.
#pragma once

#include "compositor/util/listener.hpp"
#include "compositor/wlr.hpp"

#include <string>

namespace bubbles {

class Content;
class Server;

class ToplevelHandle {
public:
    // Made as the window maps: it then has a bubble for the requests to act on.
    ToplevelHandle(Server& server, Content& content);
    ~ToplevelHandle();
    ToplevelHandle(const ToplevelHandle&) = delete;
    ToplevelHandle& operator=(const ToplevelHandle&) = delete;

    void set_title(const std::string& title);
    void set_app_id(const std::string& app_id);
    void set_activated(bool activated);
    void set_state(bool fullscreen, bool maximized);
    // wlroots sends each change once: telling it again is cheap.
    void set_on_output(wlr_output* output, bool on);

private:
    Server& server_;
    Content& content_;
    wlr_foreign_toplevel_handle_v1* handle_;
    Listener request_activate_, request_close_, request_fullscreen_, request_maximize_;
};

} // namespace bubbles
