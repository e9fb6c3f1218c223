#include "xwayland_shell.hpp"

#include "compositor/input/seat.hpp"
#include "compositor/server.hpp"
#include "compositor/shell/surface_tree.hpp"

#include <cstdlib>

namespace bubbles {

XwaylandWindow::XwaylandWindow(XwaylandShell& shell, wlr_xwayland_surface* xsurface)
    : shell_(shell)
    , xsurface_(xsurface) {
    map_.connect(&xsurface->events.map, [this](void*) { handle_map(); });
    unmap_.connect(&xsurface->events.unmap, [this](void*) { handle_unmap(); });
    request_configure_.connect(&xsurface->events.request_configure, [this](void* data) {
        auto* ev = static_cast<wlr_xwayland_surface_configure_event*>(data);
        // The size is the client's to choose; its place on the X root is the compositor's.
        wlr_xwayland_surface_configure(xsurface_, override_redirect() ? ev->x : xsurface_->x,
                                       override_redirect() ? ev->y : xsurface_->y, ev->width,
                                       ev->height);
    });
    set_title_.connect(&xsurface->events.set_title, [this](void*) {
        if (handle_) handle_->set_title(title());
    });
    set_class_.connect(&xsurface->events.set_class, [this](void*) {
        if (handle_) handle_->set_app_id(app_id());
    });
    const auto requested = [this](void*) {
        if (mapped_ && !override_redirect()) apply_requested_state();
    };
    request_fullscreen_.connect(&xsurface->events.request_fullscreen, requested);
    request_maximize_.connect(&xsurface->events.request_maximize, requested);
    request_activate_.connect(&xsurface->events.request_activate, [this](void*) {
        if (Bubble* b = shell_.server.bubble_of(*this)) shell_.server.seat->focus(b);
    });
    // An X client's own title bar (_NET_WM_MOVERESIZE): held while its button is down.
    request_move_.connect(&xsurface->events.request_move, [this](void*) {
        if (mapped_ && !override_redirect()) shell_.server.seat->request_move(*this, std::nullopt);
    });
    request_resize_.connect(&xsurface->events.request_resize, [this](void* data) {
        auto* ev = static_cast<wlr_xwayland_resize_event*>(data);
        if (mapped_ && !override_redirect())
            shell_.server.seat->request_resize(*this, std::nullopt, ev->edges);
    });
}

XwaylandWindow::~XwaylandWindow() {
    handle_unmap();
    // Menus of a window that never mapped (a hidden leader) point at it too.
    for (const auto& w : shell_.windows)
        if (w->owner == this) w->owner = nullptr;
}

std::string XwaylandWindow::app_id() const {
    return xsurface_->class_ ? xsurface_->class_ : "";
}
std::string XwaylandWindow::title() const {
    return xsurface_->title ? xsurface_->title : "";
}

wlr_box XwaylandWindow::geometry() const {
    wlr_surface* s = xsurface_->surface;
    return {0, 0, s ? s->current.width : xsurface_->width,
            s ? s->current.height : xsurface_->height};
}

void XwaylandWindow::for_each_surface(const SurfaceVisitor& visit) const {
    if (!xsurface_->surface) return;
    visit_surface_tree(xsurface_->surface, warp::Vec2::Zero(),
                       [&](wlr_surface* s, const warp::Vec2& at) { visit(s, at.x(), at.y()); });
}

wlr_surface* XwaylandWindow::surface_at(double x, double y, double& sx, double& sy) const {
    return xsurface_->surface ? wlr_surface_surface_at(xsurface_->surface, x, y, &sx, &sy)
                              : nullptr;
}

std::vector<PopupTree> XwaylandWindow::popups() const {
    // The X client placed its menus itself, relative to one another (a submenu beside its
    // menu): they are one tree, hanging from the first one's corner where the bubble shows it.
    PopupTree tree;
    bool first = true;
    const wlr_box geo = geometry();
    for (const auto& w : shell_.windows) {
        if (w->owner != this || !w->mapped() || !w->surface()) continue;
        const warp::Vec2 corner(w->xsurface()->x - xsurface_->x, w->xsurface()->y - xsurface_->y);
        if (first) tree.anchor = warp::Rect::from_size(geo.width, geo.height).clamp(corner);
        first = false;
        visit_surface_tree(w->surface(), corner, [&](wlr_surface* s, const warp::Vec2& at) {
            tree.surfaces.emplace_back(s, at);
        });
    }
    if (tree.surfaces.empty()) return {};
    return {std::move(tree)};
}

void XwaylandWindow::set_activated(bool activated) {
    wlr_xwayland_surface_activate(xsurface_, activated);
    if (handle_) handle_->set_activated(activated);
    if (activated) {
        wlr_xwayland_surface_restack(xsurface_, nullptr, XCB_STACK_MODE_ABOVE);
        shell_.last_focused = this;
    }
}

void XwaylandWindow::close() {
    wlr_xwayland_surface_close(xsurface_);
}

void XwaylandWindow::configure(int width, int height) {
    if (width > 0 && height > 0)
        wlr_xwayland_surface_configure(xsurface_, xsurface_->x, xsurface_->y,
                                       static_cast<uint16_t>(width), static_cast<uint16_t>(height));
}

void XwaylandWindow::set_window_state(bool fullscreen, bool maximized) {
    wlr_xwayland_surface_set_fullscreen(xsurface_, fullscreen);
    wlr_xwayland_surface_set_maximized(xsurface_, maximized);
    if (handle_) handle_->set_state(fullscreen, maximized);
}

void XwaylandWindow::set_on_output(wlr_output* output, bool on) const {
    if (handle_) handle_->set_on_output(output, on);
}

void XwaylandWindow::apply_requested_state() {
    Bubble* b = shell_.server.bubble_of(*this);
    if (!b) return;
    // X has no single "maximised": a window maximised both ways is.
    const bool maximized = xsurface_->maximized_horz && xsurface_->maximized_vert;
    shell_.server.operations.fill(b->id(), xsurface_->fullscreen ? WindowFill::output
                                           : maximized           ? WindowFill::table
                                                                 : WindowFill::none);
}

void XwaylandWindow::handle_map() {
    if (mapped_) return;
    mapped_ = true;
    Server& server = shell_.server;
    tracker_ =
        std::make_unique<SurfaceTracker>(xsurface_->surface, [this, &server](wlr_surface* s) {
            const Content* target = owner ? static_cast<Content*>(owner) : this;
            server.content_committed(*target, s);
        });
    if (override_redirect()) {
        // Drawn inside the bubble of its parent window, or of the window last focused.
        for (wlr_xwayland_surface* p = xsurface_->parent; p && !owner; p = p->parent)
            for (const auto& w : shell_.windows)
                if (w->xsurface() == p && !w->override_redirect() && w->mapped()) owner = w.get();
        if (!owner) owner = shell_.last_focused;
        if (owner) server.popups_changed(*owner);
        return;
    }
    handle_ = std::make_unique<ToplevelHandle>(server, *this);
    Bubble* bubble = server.add_bubble(*this);
    if (!bubble) return; // restored into the cut buffer
    // The window sits on the X root where its bubble sits on the table, so that X's idea of
    // which windows overlap matches the table's, near enough for its own stacking.
    const warp::Vec2 at = bubble->pose().translation;
    wlr_xwayland_surface_configure(xsurface_, static_cast<int16_t>(at.x()),
                                   static_cast<int16_t>(at.y()), xsurface_->width,
                                   xsurface_->height);
    server.seat->focus(bubble);
    if (xsurface_->fullscreen || (xsurface_->maximized_horz && xsurface_->maximized_vert))
        apply_requested_state();
}

void XwaylandWindow::handle_unmap() {
    if (!mapped_) return;
    mapped_ = false;
    tracker_.reset();
    Server& server = shell_.server;
    if (shell_.last_focused == this) shell_.last_focused = nullptr;
    if (override_redirect()) {
        if (owner) server.popups_changed(*owner);
        owner = nullptr;
        return;
    }
    for (const auto& w : shell_.windows)
        if (w->owner == this) w->owner = nullptr;
    server.remove_bubbles_of(*this);
    handle_.reset();
}

XwaylandShell::XwaylandShell(Server& srv)
    : server(srv)
    , xwayland_(wlr_xwayland_create(srv.display, srv.compositor, true)) {
    if (!xwayland_) {
        wlr_log(WLR_ERROR, "Xwayland is not available; X11 applications will not start");
        return;
    }
    setenv("DISPLAY", xwayland_->display_name, 1);
    ready_.connect(&xwayland_->events.ready, [this](void*) {
        wlr_xwayland_set_seat(xwayland_, server.seat->wlr);
        ready_seen_ = true;
        give_default_cursor();
    });
    new_surface_.connect(&xwayland_->events.new_surface, [this](void* data) {
        auto* xs = static_cast<wlr_xwayland_surface*>(data);
        windows.add(std::make_unique<XwaylandWindow>(*this, xs), &xs->events.destroy);
    });
}

void XwaylandShell::give_default_cursor() {
    // Without its window manager (before X is ready, or while a lazy X server is down)
    // wlroots would keep the pixels' pointer rather than a copy: the theme's image may be gone
    // by the time X starts again, which sends ready, and this, again.
    if (!xwayland_ || !ready_seen_ || !xwayland_->xwm) return;
    const wlr_xcursor_image* image = server.seat->theme_image("left_ptr");
    if (!image) {
        wlr_log(WLR_ERROR, "the cursor theme has no left_ptr; X windows keep X's cursor");
        return;
    }
    wlr_xwayland_set_cursor(xwayland_, image->buffer, image->width * 4, image->width, image->height,
                            static_cast<int32_t>(image->hotspot_x),
                            static_cast<int32_t>(image->hotspot_y));
}

XwaylandShell::~XwaylandShell() {
    windows.clear();
    new_surface_.disconnect();
    ready_.disconnect();
    if (xwayland_) wlr_xwayland_destroy(xwayland_);
}

} // namespace bubbles
