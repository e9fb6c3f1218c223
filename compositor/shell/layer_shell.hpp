// wlr-layer-shell: panels, docks and backgrounds anchored to an output edge. They are not
// bubbles and are drawn unwarped, below the bubbles (background, bottom) or above them
// (top, overlay). Their popups (a panel's menus) are drawn above everything, whatever the
// layer of their panel, as sway does.
#pragma once

#include "compositor/shell/surface_tracker.hpp"
#include "compositor/util/listener.hpp"
#include "compositor/wlr.hpp"
#include "warp/geometry.hpp"

#include <list>
#include <memory>

namespace bubbles {

class Server;
class Output;

class LayerShell {
public:
    enum class Band { below, above };

    explicit LayerShell(Server& server);
    ~LayerShell();

    void render(Output& output, Band band, const pixman_region32_t& damage);
    void frame_done(Output& output, const timespec& when);
    // The layer surface under a table point in a band, topmost first.
    wlr_surface* surface_at(const warp::Vec2& table, Band band, double& sx, double& sy) const;
    // The table box less the exclusive zones of panels anchored to its edges: where new
    // bubbles are placed.
    warp::Rect usable_area(warp::Rect table) const;
    // A layer surface that wants the keyboard (exclusive interactivity), if any.
    wlr_surface* exclusive_keyboard() const;
    // An output goes (unplugged) or leaves the table (disabled): the layer surfaces on it
    // are closed, as the protocol says, and those on outputs off the table too.
    void close_on(wlr_output* output);

private:
    struct Layer {
        wlr_layer_surface_v1* surface;
        wlr_box box{}; // table coordinates
        // wlroots still counts a surface as mapped while it tells of its unmap: this says
        // it is going, so that it is not given the keyboard back.
        bool going = false;
        Listener map, unmap, destroy, commit, new_popup;
    };
    // A popup of a layer surface (a panel's menu) or of another such popup: followed so
    // that its commits damage the table where it shows.
    struct Popup;
    void add_popup(wlr_layer_surface_v1* root, wlr_xdg_popup* popup);
    void damage_popup(const Popup& popup);
    const Layer* layer_of(const wlr_layer_surface_v1* surface) const;
    void arrange(wlr_output* output);
    static Band band_of(const Layer& layer);

    Server& server_;
    wlr_layer_shell_v1* shell_;
    std::list<std::unique_ptr<Layer>> layers_;
    std::list<std::unique_ptr<Popup>> popups_;
    Listener new_surface_;
};

} // namespace bubbles
