// A surface and its subsurfaces, back to front, each with the content coordinates of its
// corner: the walk xdg and X windows share (wlroots' iterator hands out integer offsets
// relative to the root and a void pointer).
#pragma once

#include "compositor/wlr.hpp"
#include "warp/geometry.hpp"

#include <functional>

namespace bubbles {

using TreeVisitor = std::function<void(wlr_surface*, const warp::Vec2&)>;

// Each surface of the tree rooted at `root`, whose corner lies at `origin`.
inline void visit_surface_tree(wlr_surface* root, const warp::Vec2& origin,
                               const TreeVisitor& visit) {
    struct Context {
        const TreeVisitor* visit;
        warp::Vec2 origin;
    } ctx{&visit, origin};
    wlr_surface_for_each_surface(
        root,
        [](wlr_surface* s, int sx, int sy, void* data) {
            auto* c = static_cast<Context*>(data);
            (*c->visit)(s, c->origin + warp::Vec2(sx, sy));
        },
        &ctx);
}

} // namespace bubbles
