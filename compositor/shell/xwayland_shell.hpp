// Xwayland: each managed X11 window becomes a bubble; override-redirect windows (menus,
// tooltips) are the popups of the window they belong to, drawn unwarped over its bubble.
#pragma once

#include "compositor/bubble/content.hpp"
#include "compositor/util/listener.hpp"
#include "compositor/util/owned_list.hpp"
#include "surface_tracker.hpp"
#include "toplevel_handle.hpp"

#include <list>
#include <memory>

namespace bubbles {

class Server;
class XwaylandShell;

class XwaylandWindow final : public Content {
public:
    XwaylandWindow(XwaylandShell& shell, wlr_xwayland_surface* xsurface);
    ~XwaylandWindow() override;

    const char* kind() const override { return "xwayland"; }
    std::string app_id() const override;
    std::string title() const override;
    wlr_surface* surface() const override { return xsurface_->surface; }
    wlr_box geometry() const override;
    void for_each_surface(const SurfaceVisitor& visit) const override;
    wlr_surface* surface_at(double x, double y, double& sx, double& sy) const override;
    std::vector<PopupTree> popups() const override;
    wlr_surface* parent_surface() const override {
        return xsurface_->parent ? xsurface_->parent->surface : nullptr;
    }
    void set_activated(bool activated) override;
    void close() override;
    void configure(int width, int height) override;
    void set_window_state(bool fullscreen, bool maximized) override;
    void set_on_output(wlr_output* output, bool on) const override;

    wlr_xwayland_surface* xsurface() const { return xsurface_; }
    bool override_redirect() const { return xsurface_->override_redirect; }
    bool mapped() const { return mapped_; }
    // The managed window an override-redirect one is a popup of.
    XwaylandWindow* owner = nullptr;

private:
    void handle_map();
    void handle_unmap();
    // What the client asks for in _NET_WM_STATE: full screen, maximised, or back.
    void apply_requested_state();

    XwaylandShell& shell_;
    wlr_xwayland_surface* xsurface_;
    bool mapped_ = false;
    std::unique_ptr<SurfaceTracker> tracker_;
    // Managed windows only, while mapped: override-redirect ones are not on a taskbar.
    std::unique_ptr<ToplevelHandle> handle_;
    Listener map_, unmap_, request_configure_, set_title_, set_class_, request_activate_;
    Listener request_move_, request_resize_, request_fullscreen_, request_maximize_;
};

class XwaylandShell {
public:
    explicit XwaylandShell(Server& server);
    ~XwaylandShell();
    bool ok() const { return xwayland_ != nullptr; }
    // The theme's arrow as the X root's cursor, which X windows that set none show (X's own
    // default is a cross). At start, and again when the theme changes.
    void give_default_cursor();

    Server& server;
    OwnedList<XwaylandWindow> windows;
    XwaylandWindow* last_focused = nullptr;

private:
    wlr_xwayland* xwayland_;
    bool ready_seen_ = false;
    Listener ready_, new_surface_;
};

} // namespace bubbles
