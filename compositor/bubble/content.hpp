// What a bubble shows: an xdg toplevel, an Xwayland window or a light (later also remote
// desktops). The bubble code talks to every kind of content through this interface,
// so moving, drawing and input are written once.
#pragma once

#include "compositor/wlr.hpp"
#include "warp/geometry.hpp"

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace bubbles {

// One popup tree of a window: a menu and the submenus it opened, or a tooltip. Popups are
// not warped: the tree is drawn upright, one surface pixel to a table pixel, hanging from the
// table point where the bubble shows its anchor (see bubble/popup_placement.hpp).
struct PopupTree {
    warp::Vec2 anchor = warp::Vec2::Zero(); // content coordinates
    // Every surface of the tree back to front, with the content coordinates of its corner.
    std::vector<std::pair<wlr_surface*, warp::Vec2>> surfaces;
};

class Content {
public:
    virtual ~Content() = default;

    virtual const char* kind() const = 0;
    virtual std::string app_id() const = 0;
    virtual std::string title() const = 0;
    // The main surface; null once the client is gone.
    virtual wlr_surface* surface() const = 0;
    // The window geometry in the main surface's coordinates: the content rectangle R₀ that
    // the bubble warps (client-side shadows lie outside it).
    virtual wlr_box geometry() const = 0;

    // Every surface of the window that the bubble warps (main and subsurfaces; not its
    // popups) back to front, with the content coordinates of its top-left corner.
    using SurfaceVisitor = std::function<void(wlr_surface*, double x, double y)>;
    virtual void for_each_surface(const SurfaceVisitor& visit) const = 0;
    // The surface of those under a content point and the point in that surface's coordinates.
    virtual wlr_surface* surface_at(double x, double y, double& sx, double& sy) const = 0;
    // The window's mapped popups, back to front (menus of an X client too).
    virtual std::vector<PopupTree> popups() const { return {}; }
    // Every surface of the window: those it warps, then its popups' (frame callbacks and
    // presentation feedback go to all of them).
    void for_each_any_surface(const std::function<void(wlr_surface*)>& visit) const {
        for_each_surface([&](wlr_surface* s, double, double) { visit(s); });
        for (const PopupTree& tree : popups())
            for (const auto& entry : tree.surfaces) visit(entry.first);
    }

    // The main surface of the window this one belongs to (a dialog's parent), or null.
    virtual wlr_surface* parent_surface() const { return nullptr; }
    virtual void set_activated(bool activated) = 0;
    // Asks the client to close the window.
    virtual void close() = 0;
    // Tells the client the size the bubble gives it (0 lets it choose).
    virtual void configure(int width, int height) = 0;
    // Tells the client it is shown fullscreen or maximised (it may draw no shadows, no
    // rounded corners); nothing for content that has no such states.
    virtual void set_window_state(bool /*fullscreen*/, bool /*maximized*/) {}
    // Tells the client the user is resizing it now (it may draw only what it must).
    virtual void set_resizing(bool /*resizing*/) {}
    // Whether one of its bubbles shows on the output (taskbars list windows per output).
    virtual void set_on_output(wlr_output* /*output*/, bool /*on*/) const {}
    // Content drawn from its own pixels rather than from client surfaces (a light), made in
    // prepare(), which runs before each frame is rendered; null for clients' windows.
    virtual wlr_texture* own_texture() const { return nullptr; }
    virtual bool opaque() const { return false; }
    virtual void prepare(wlr_renderer*) {}
    // Whether the content is worth keeping, hidden, without a bubble (a client is: it holds
    // its user's work; a light is not).
    virtual bool keeps_without_bubble() const { return true; }
    // The client whose surfaces these are, to match seat requests.
    wl_client* client() const {
        wlr_surface* s = surface();
        return s ? wl_resource_get_client(s->resource) : nullptr;
    }
};

} // namespace bubbles
