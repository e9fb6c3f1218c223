// Client surfaces drawn unwarped, 1:1 at the output's scale (panels and their popups, a
// drag icon), within the frame's damage. Used as a wlroots surface iterator: the surface
// tree is walked with `draw` and this as its data.
#pragma once

#include "compositor/wlr.hpp"
#include "warp/geometry.hpp"

namespace bubbles::render {

struct SurfaceBlit {
    wlr_renderer* renderer;
    wlr_output* output;
    warp::Vec2 origin;               // the tree's root in output pixels
    double scale;                    // output pixels per surface pixel
    const pixman_region32_t* damage; // buffer pixels

    static void draw(wlr_surface* surface, int sx, int sy, void* blit);
};

} // namespace bubbles::render
