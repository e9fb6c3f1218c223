#include "xdg_shell.hpp"

#include "compositor/bubble/popup_placement.hpp"
#include "compositor/input/seat.hpp"
#include "compositor/server.hpp"
#include "compositor/shell/surface_tree.hpp"

#include <algorithm>
#include <cmath>

namespace bubbles {

// A popup (menu, tooltip) of a toplevel, or of another popup: its commits damage the
// bubble, and its own popups are followed too.
struct XdgToplevel::Popup {
    Popup(XdgToplevel& owner, wlr_xdg_surface* xdg)
        : tracker(xdg->surface,
                  [&owner](wlr_surface* s) { owner.server_.content_committed(owner, s); }) {
        new_popup.connect(&xdg->events.new_popup, [&owner](void* data) {
            owner.add_popup(static_cast<wlr_xdg_popup*>(data));
        });
        destroy.connect(&xdg->events.destroy, [&owner, this](void*) {
            owner.server_.popups_changed(owner);
            owner.popups_.remove_if([this](const auto& p) { return p.get() == this; });
        });
        // Map and unmap show or hide it: the whole bubble is redrawn.
        map.connect(&xdg->events.map, [&owner](void*) { owner.server_.popups_changed(owner); });
        unmap.connect(&xdg->events.unmap, [&owner](void*) { owner.server_.popups_changed(owner); });
    }
    SurfaceTracker tracker;
    Listener new_popup, destroy, map, unmap;
};

XdgToplevel::XdgToplevel(Server& server, wlr_xdg_surface* xdg)
    : server_(server)
    , xdg_(xdg) {
    map_.connect(&xdg->events.map, [this](void*) { handle_map(); });
    unmap_.connect(&xdg->events.unmap, [this](void*) { handle_unmap(); });
    new_popup_.connect(&xdg->events.new_popup,
                       [this](void* data) { add_popup(static_cast<wlr_xdg_popup*>(data)); });
    set_title_.connect(&xdg->toplevel->events.set_title, [this](void*) {
        if (handle_) handle_->set_title(title());
    });
    set_app_id_.connect(&xdg->toplevel->events.set_app_id, [this](void*) {
        if (handle_) handle_->set_app_id(app_id());
    });
    // Fullscreen and maximised are honoured once the window is a bubble (asked before it
    // maps, they apply as it maps); the protocol wants an answer either way.
    const auto requested = [this](void*) {
        if (mapped_)
            apply_requested_state();
        else if (xdg_->added)
            wlr_xdg_surface_schedule_configure(xdg_);
    };
    request_maximize_.connect(&xdg->toplevel->events.request_maximize, requested);
    request_fullscreen_.connect(&xdg->toplevel->events.request_fullscreen, requested);
    request_minimize_.connect(&xdg->toplevel->events.request_minimize, [](void*) {});
    // Client-side decorations: its title bar or border was pressed. The seat holds the
    // bubble while that button is down (a request from any other moment is ignored).
    request_move_.connect(&xdg->toplevel->events.request_move, [this](void* data) {
        auto* ev = static_cast<wlr_xdg_toplevel_move_event*>(data);
        if (mapped_) server_.seat->request_move(*this, ev->serial);
    });
    request_resize_.connect(&xdg->toplevel->events.request_resize, [this](void* data) {
        auto* ev = static_cast<wlr_xdg_toplevel_resize_event*>(data);
        if (mapped_) server_.seat->request_resize(*this, ev->serial, ev->edges);
    });
    tracker_ = std::make_unique<SurfaceTracker>(xdg->surface, [this](wlr_surface* s) {
        if (mapped_) server_.content_committed(*this, s);
    });
}

XdgToplevel::~XdgToplevel() {
    handle_unmap();
}

std::string XdgToplevel::app_id() const {
    return xdg_->toplevel && xdg_->toplevel->app_id ? xdg_->toplevel->app_id : "";
}

std::string XdgToplevel::title() const {
    return xdg_->toplevel && xdg_->toplevel->title ? xdg_->toplevel->title : "";
}

wlr_box XdgToplevel::geometry() const {
    wlr_box box{};
    wlr_xdg_surface_get_geometry(xdg_, &box);
    return box;
}

namespace {

// The point of [lo, lo + len] nearest [plo, plo + plen]: the middle of their overlap, or the
// end that faces it.
double nearest_on(double lo, double len, double plo, double plen) {
    const double a = std::max(lo, plo), b = std::min(lo + len, plo + plen);
    if (a <= b) return (a + b) / 2;
    return plo > lo ? lo + len : lo;
}

} // namespace

void XdgToplevel::for_each_surface(const SurfaceVisitor& visit) const {
    // The window and its subsurfaces: its popups are drawn unwarped (popups()).
    const wlr_box geo = geometry();
    visit_surface_tree(xdg_->surface, warp::Vec2(-geo.x, -geo.y),
                       [&](wlr_surface* s, const warp::Vec2& at) { visit(s, at.x(), at.y()); });
}

wlr_surface* XdgToplevel::surface_at(double x, double y, double& sx, double& sy) const {
    const wlr_box geo = geometry();
    return wlr_surface_surface_at(xdg_->surface, x + geo.x, y + geo.y, &sx, &sy);
}

warp::Vec2 XdgToplevel::anchor_of(const wlr_xdg_popup& root) const {
    // The positioner placed the popup beside its anchor rectangle (both relative to the
    // window geometry, which is the content's frame); it hangs from the rectangle's point
    // nearest to it, so that a flipped menu still touches its button.
    const wlr_box& a = root.positioner.anchor_rect;
    const wlr_box& p = root.geometry;
    return {nearest_on(a.x, a.width, p.x, p.width), nearest_on(a.y, a.height, p.y, p.height)};
}

std::vector<PopupTree> XdgToplevel::popups() const {
    std::vector<PopupTree> trees;
    const wlr_box geo = geometry();
    wlr_xdg_popup* popup;
    wl_list_for_each(popup, &xdg_->popups, link) {
        if (!popup->base->mapped) continue;
        PopupTree tree;
        tree.anchor = anchor_of(*popup);
        double px = 0, py = 0;
        wlr_xdg_popup_get_position(popup, &px, &py);
        struct Context {
            PopupTree* tree;
            warp::Vec2 origin;
        } ctx{&tree, warp::Vec2(px - geo.x, py - geo.y)};
        // The popup, its subsurfaces and the popups it opened, in drawing order.
        wlr_xdg_surface_for_each_surface(
            popup->base,
            [](wlr_surface* s, int sx, int sy, void* data) {
                auto* c = static_cast<Context*>(data);
                c->tree->surfaces.emplace_back(s, c->origin + warp::Vec2(sx, sy));
            },
            &ctx);
        trees.push_back(std::move(tree));
    }
    return trees;
}

void XdgToplevel::set_activated(bool activated) {
    wlr_xdg_toplevel_set_activated(xdg_, activated);
    if (handle_) handle_->set_activated(activated);
}

void XdgToplevel::close() {
    wlr_xdg_toplevel_send_close(xdg_);
}

void XdgToplevel::configure(int width, int height) {
    wlr_xdg_toplevel_set_size(xdg_, width, height);
}

void XdgToplevel::set_window_state(bool fullscreen, bool maximized) {
    wlr_xdg_toplevel_set_fullscreen(xdg_, fullscreen);
    wlr_xdg_toplevel_set_maximized(xdg_, maximized);
    if (handle_) handle_->set_state(fullscreen, maximized);
}

void XdgToplevel::set_resizing(bool resizing) {
    wlr_xdg_toplevel_set_resizing(xdg_, resizing);
}

void XdgToplevel::set_on_output(wlr_output* output, bool on) const {
    if (handle_) handle_->set_on_output(output, on);
}

void XdgToplevel::apply_requested_state() {
    Bubble* b = server_.bubble_of(*this);
    if (!b) return;
    const auto& want = xdg_->toplevel->requested;
    const WindowFill fill = want.fullscreen  ? WindowFill::output
                            : want.maximized ? WindowFill::table
                                             : WindowFill::none;
    if (server_.operations.fill(b->id(), fill)) wlr_xdg_surface_schedule_configure(xdg_);
}

// new_popup hands over the wlr_xdg_popup; its base is the popup's xdg surface.
void XdgToplevel::add_popup(wlr_xdg_popup* popup) {
    // The tree hangs from its root's anchor; it is kept on the output there, in the content
    // coordinates that placement gives the table (table = content + offset).
    const wlr_box geo = geometry();
    wlr_box box{geo.x, geo.y, geo.width, geo.height};
    const wlr_xdg_popup* root = popup;
    while (root->parent && wlr_surface_is_xdg_surface(root->parent)) {
        const wlr_xdg_surface* parent = wlr_xdg_surface_from_wlr_surface(root->parent);
        if (parent->role != WLR_XDG_SURFACE_ROLE_POPUP) break;
        root = parent->popup;
    }
    if (const Bubble* host = server_.popup_host(*this)) {
        const warp::Vec2 anchor = anchor_of(*root);
        if (const auto offset = popup_offset(*host, anchor)) {
            const warp::Rect area = server_.output_box_at(anchor + *offset);
            box = {static_cast<int>(std::lround(area.x0 - offset->x())) + geo.x,
                   static_cast<int>(std::lround(area.y0 - offset->y())) + geo.y,
                   static_cast<int>(std::lround(area.width())),
                   static_cast<int>(std::lround(area.height()))};
        }
    }
    wlr_xdg_popup_unconstrain_from_box(popup, &box);
    popups_.push_back(std::make_unique<Popup>(*this, popup->base));
}

void XdgToplevel::handle_map() {
    if (mapped_) return;
    mapped_ = true;
    handle_ = std::make_unique<ToplevelHandle>(server_, *this);
    if (Bubble* bubble = server_.add_bubble(*this)) {
        server_.seat->focus(bubble);
        if (xdg_->toplevel->requested.fullscreen || xdg_->toplevel->requested.maximized)
            apply_requested_state();
    }
}

void XdgToplevel::handle_unmap() {
    if (!mapped_) return;
    mapped_ = false;
    server_.remove_bubbles_of(*this);
    handle_.reset();
}

XdgShell::XdgShell(Server& server)
    : server_(server)
    , shell_(wlr_xdg_shell_create(server.display))
    , decorations_(wlr_xdg_decoration_manager_v1_create(server.display)) {
    new_surface_.connect(&shell_->events.new_surface, [this](void* data) {
        auto* xdg = static_cast<wlr_xdg_surface*>(data);
        if (xdg->role != WLR_XDG_SURFACE_ROLE_TOPLEVEL) return; // popups follow their parent
        toplevels_.add(std::make_unique<XdgToplevel>(server_, xdg), &xdg->events.destroy);
    });
    new_decoration_.connect(&decorations_->events.new_toplevel_decoration, [this](void* data) {
        auto* deco = static_cast<wlr_xdg_toplevel_decoration_v1*>(data);
        auto entry = std::make_unique<Decoration>();
        Decoration* d = entry.get();
        decoration_listeners_.push_back(std::move(entry));
        const auto server_side = [deco](void*) {
            wlr_xdg_toplevel_decoration_v1_set_mode(
                deco, WLR_XDG_TOPLEVEL_DECORATION_V1_MODE_SERVER_SIDE);
        };
        d->request_mode.connect(&deco->events.request_mode, server_side);
        d->destroy.connect(&deco->events.destroy, [this, d](void*) {
            decoration_listeners_.remove_if([d](const auto& x) { return x.get() == d; });
        });
        server_side(nullptr);
    });
}

XdgShell::~XdgShell() {
    toplevels_.clear();
    decoration_listeners_.clear();
}

} // namespace bubbles
