// xdg-shell: every toplevel becomes a bubble when it maps; its popups and subsurfaces are
// drawn inside the same bubble and take input there. Decorations are negotiated as
// server-side, and none are drawn: bubbles are frameless.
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

class XdgToplevel final : public Content {
public:
    XdgToplevel(Server& server, wlr_xdg_surface* xdg);
    ~XdgToplevel() override;

    const char* kind() const override { return "xdg"; }
    std::string app_id() const override;
    std::string title() const override;
    wlr_surface* surface() const override { return xdg_->surface; }
    wlr_box geometry() const override;
    void for_each_surface(const SurfaceVisitor& visit) const override;
    wlr_surface* surface_at(double x, double y, double& sx, double& sy) const override;
    std::vector<PopupTree> popups() const override;
    wlr_surface* parent_surface() const override {
        return xdg_->toplevel && xdg_->toplevel->parent ? xdg_->toplevel->parent->surface : nullptr;
    }
    void set_activated(bool activated) override;
    void close() override;
    void configure(int width, int height) override;
    void set_window_state(bool fullscreen, bool maximized) override;
    void set_resizing(bool resizing) override;
    void set_on_output(wlr_output* output, bool on) const override;

private:
    struct Popup;
    void add_popup(wlr_xdg_popup* popup);
    // Where a popup that hangs from the toplevel hangs from, in content coordinates.
    warp::Vec2 anchor_of(const wlr_xdg_popup& root) const;
    void handle_map();
    void handle_unmap();
    // What the client asks for (before or after it maps): full screen, maximised, or back.
    void apply_requested_state();

    Server& server_;
    wlr_xdg_surface* xdg_;
    std::unique_ptr<ToplevelHandle> handle_;
    bool mapped_ = false;
    std::unique_ptr<SurfaceTracker> tracker_;
    std::list<std::unique_ptr<Popup>> popups_;
    Listener map_, unmap_, destroy_, new_popup_, set_title_, set_app_id_;
    Listener request_maximize_, request_fullscreen_, request_minimize_;
    Listener request_move_, request_resize_;
};

class XdgShell {
public:
    explicit XdgShell(Server& server);
    ~XdgShell();

private:
    Server& server_;
    wlr_xdg_shell* shell_;
    wlr_xdg_decoration_manager_v1* decorations_;
    OwnedList<XdgToplevel> toplevels_;
    struct Decoration {
        Listener destroy, request_mode;
    };
    std::list<std::unique_ptr<Decoration>> decoration_listeners_;
    Listener new_surface_, new_decoration_;
};

} // namespace bubbles
