// wlr-layer-shell: panels, docks and backgrounds anchored to an output edge. They are not
// bubbles and are drawn unwarped, below the bubbles (background, bottom) or above them
// (top, overlay).
#pragma once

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

private:
    struct Layer {
        wlr_layer_surface_v1* surface;
        wlr_box box{}; // table coordinates
        // wlroots still counts a surface as mapped while it tells of its unmap: this says
        // it is going, so that it is not given the keyboard back.
        bool going = false;
        Listener map, unmap, destroy, commit;
    };
    void arrange(wlr_output* output);
    static Band band_of(const Layer& layer);

    Server& server_;
    wlr_layer_shell_v1* shell_;
    std::list<std::unique_ptr<Layer>> layers_;
    Listener new_surface_;
};

} // namespace bubbles
