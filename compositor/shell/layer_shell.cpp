#include "layer_shell.hpp"

#include "compositor/input/seat.hpp"
#include "compositor/output/output.hpp"
#include "compositor/render/surface_blit.hpp"
#include "compositor/server.hpp"

#include <algorithm>

namespace bubbles {

struct LayerShell::Popup {
    Popup(LayerShell& shell, wlr_layer_surface_v1* panel, wlr_xdg_popup* popup)
        : root(panel)
        , xdg(popup->base)
        , tracker(popup->base->surface,
                  [&shell, this](wlr_surface*) { shell.damage_popup(*this); }) {
        // Where the popup may show: the output of its panel, in the panel's coordinates.
        if (const Layer* l = shell.layer_of(panel); l && panel->output) {
            wlr_box out{};
            if (const wlr_box* b =
                    wlr_output_layout_get_box(shell.server_.output_layout, panel->output))
                out = *b;
            wlr_box box{out.x - l->box.x, out.y - l->box.y, out.width, out.height};
            wlr_xdg_popup_unconstrain_from_box(popup, &box);
        }
        new_popup.connect(&xdg->events.new_popup, [&shell, this](void* data) {
            shell.add_popup(this->root, static_cast<wlr_xdg_popup*>(data));
        });
        map.connect(&xdg->events.map, [&shell](void*) { shell.server_.damage_whole(); });
        unmap.connect(&xdg->events.unmap, [&shell](void*) { shell.server_.damage_whole(); });
        destroy.connect(&xdg->events.destroy, [&shell, this](void*) {
            LayerShell& self = shell; // this handler lives in the popup, which goes now
            Popup* gone = this;
            self.popups_.remove_if([gone](const auto& p) { return p.get() == gone; });
            self.server_.damage_whole();
        });
    }
    wlr_layer_surface_v1* root; // the panel whose popup (or popup's popup) this is
    wlr_xdg_surface* xdg;
    SurfaceTracker tracker;
    Listener new_popup, map, unmap, destroy;
};

LayerShell::LayerShell(Server& server)
    : server_(server)
    , shell_(wlr_layer_shell_v1_create(server.display)) {
    new_surface_.connect(&shell_->events.new_surface, [this](void* data) {
        auto* surface = static_cast<wlr_layer_surface_v1*>(data);
        if (!surface->output) {
            // The client leaves it to the compositor: the output under the pointer, as sway
            // gives it the focused one, or the first.
            wlr_output* under = wlr_output_layout_output_at(
                server_.output_layout, server_.seat->cursor->x, server_.seat->cursor->y);
            if (!under && !server_.outputs.empty()) under = server_.outputs.front()->wlr;
            if (!under) {
                wlr_layer_surface_v1_destroy(surface);
                return;
            }
            surface->output = under;
        }
        auto layer = std::make_unique<Layer>();
        Layer* l = layer.get();
        l->surface = surface;
        layers_.push_back(std::move(layer));
        l->commit.connect(&surface->surface->events.commit, [this, l](void*) {
            arrange(l->surface->output);
            server_.damage_table({double(l->box.x), double(l->box.y),
                                  double(l->box.x + l->box.width),
                                  double(l->box.y + l->box.height)});
        });
        l->new_popup.connect(&surface->events.new_popup, [this, l](void* popup) {
            add_popup(l->surface, static_cast<wlr_xdg_popup*>(popup));
        });
        l->map.connect(&surface->events.map, [this, l](void*) {
            l->going = false;
            if (l->surface->output) wlr_surface_send_enter(l->surface->surface, l->surface->output);
            server_.damage_whole();
            // A launcher or a lock screen asks for the keyboard: it gets it as it shows.
            if (l->surface->current.keyboard_interactive !=
                ZWLR_LAYER_SURFACE_V1_KEYBOARD_INTERACTIVITY_NONE)
                server_.seat->focus_layer(l->surface->surface);
        });
        l->unmap.connect(&surface->events.unmap, [this, l](void*) {
            l->going = true;
            server_.damage_whole();
            if (server_.seat && server_.seat->layer_focus() == l->surface->surface)
                server_.seat->focus_layer(nullptr);
        });
        l->destroy.connect(&surface->events.destroy, [this, l](void*) {
            // This handler lives in l, which the removal destroys: nothing captured after it.
            LayerShell* self = this;
            l->going = true;
            if (self->server_.seat && self->server_.seat->layer_focus() == l->surface->surface)
                self->server_.seat->focus_layer(nullptr);
            wlr_output* out = l->surface->output;
            self->layers_.remove_if([l](const auto& x) { return x.get() == l; });
            self->server_.damage_whole();
            if (out) self->arrange(out);
        });
    });
}

LayerShell::~LayerShell() {
    popups_.clear();
    layers_.clear();
}

void LayerShell::add_popup(wlr_layer_surface_v1* root, wlr_xdg_popup* popup) {
    popups_.push_back(std::make_unique<Popup>(*this, root, popup));
}

const LayerShell::Layer* LayerShell::layer_of(const wlr_layer_surface_v1* surface) const {
    for (const auto& l : layers_)
        if (l->surface == surface) return l.get();
    return nullptr;
}

void LayerShell::damage_popup(const Popup& popup) {
    const Layer* layer = layer_of(popup.root);
    if (!layer || popup.xdg->role != WLR_XDG_SURFACE_ROLE_POPUP) {
        server_.damage_whole();
        return;
    }
    // The popup's surface tree, from its place in the panel's coordinates.
    int x = 0, y = 0;
    wlr_xdg_popup_get_toplevel_coords(popup.xdg->popup, popup.xdg->popup->geometry.x,
                                      popup.xdg->popup->geometry.y, &x, &y);
    x -= popup.xdg->current.geometry.x;
    y -= popup.xdg->current.geometry.y;
    struct Extent {
        int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    } e;
    wlr_xdg_surface_for_each_surface(
        popup.xdg,
        [](wlr_surface* s, int sx, int sy, void* data) {
            auto* ext = static_cast<Extent*>(data);
            ext->x0 = std::min(ext->x0, sx);
            ext->y0 = std::min(ext->y0, sy);
            ext->x1 = std::max(ext->x1, sx + s->current.width);
            ext->y1 = std::max(ext->y1, sy + s->current.height);
        },
        &e);
    const double ox = layer->box.x + x, oy = layer->box.y + y;
    server_.damage_table({ox + e.x0, oy + e.y0, ox + e.x1, oy + e.y1});
}

void LayerShell::close_on(wlr_output* output) {
    std::vector<wlr_layer_surface_v1*> closing;
    for (const auto& l : layers_)
        if (l->surface->output &&
            (l->surface->output == output ||
             !wlr_output_layout_get(server_.output_layout, l->surface->output)))
            closing.push_back(l->surface);
    for (wlr_layer_surface_v1* surface : closing) {
        // Its output is no place to arrange it in any more.
        surface->output = nullptr;
        wlr_layer_surface_v1_destroy(surface);
    }
}

LayerShell::Band LayerShell::band_of(const Layer& layer) {
    const auto kind = layer.surface->current.layer;
    return kind == ZWLR_LAYER_SHELL_V1_LAYER_TOP || kind == ZWLR_LAYER_SHELL_V1_LAYER_OVERLAY
               ? Band::above
               : Band::below;
}

// Places each layer surface of an output by its anchors, size and margins.
void LayerShell::arrange(wlr_output* output) {
    wlr_box out{};
    if (const wlr_box* b_ = wlr_output_layout_get_box(server_.output_layout, output)) out = *b_;
    for (const auto& l : layers_) {
        if (l->surface->output != output) continue;
        const auto& s = l->surface->current;
        const bool left = s.anchor & ZWLR_LAYER_SURFACE_V1_ANCHOR_LEFT;
        const bool right = s.anchor & ZWLR_LAYER_SURFACE_V1_ANCHOR_RIGHT;
        const bool top = s.anchor & ZWLR_LAYER_SURFACE_V1_ANCHOR_TOP;
        const bool bottom = s.anchor & ZWLR_LAYER_SURFACE_V1_ANCHOR_BOTTOM;
        const auto place = [](bool lo, bool hi, int extent, uint32_t desired, int m_lo, int m_hi,
                              int& pos, int& size) {
            size = desired ? static_cast<int>(desired) : extent - m_lo - m_hi;
            if (lo && !hi)
                pos = m_lo;
            else if (hi && !lo)
                pos = extent - size - m_hi;
            else
                pos = (extent - size) / 2;
        };
        wlr_box box{};
        place(left, right, out.width, s.desired_width, static_cast<int>(s.margin.left),
              static_cast<int>(s.margin.right), box.x, box.width);
        place(top, bottom, out.height, s.desired_height, static_cast<int>(s.margin.top),
              static_cast<int>(s.margin.bottom), box.y, box.height);
        box.x += out.x;
        box.y += out.y;
        l->box = box;
        if (l->surface->added &&
            (s.actual_width != uint32_t(box.width) || s.actual_height != uint32_t(box.height)))
            wlr_layer_surface_v1_configure(l->surface, static_cast<uint32_t>(box.width),
                                           static_cast<uint32_t>(box.height));
    }
}

void LayerShell::render(Output& output, Band band, const pixman_region32_t& damage) {
    const warp::Similarity to_output = output.table_to_output();
    const wlr_surface_iterator_func_t draw = &render::SurfaceBlit::draw;
    const auto context = [&](const Layer& l) {
        return render::SurfaceBlit{server_.renderer, output.wlr,
                                   to_output.apply({double(l.box.x), double(l.box.y)}),
                                   to_output.scale, &damage};
    };
    // Background first, then bottom (or top, then overlay): the layer order of the protocol.
    for (int pass = 0; pass < 2; ++pass) {
        for (const auto& l : layers_) {
            if (l->surface->output != output.wlr || !l->surface->mapped || band_of(*l) != band)
                continue;
            const auto kind = l->surface->current.layer;
            const bool first = kind == ZWLR_LAYER_SHELL_V1_LAYER_BACKGROUND ||
                               kind == ZWLR_LAYER_SHELL_V1_LAYER_TOP;
            if (first != (pass == 0)) continue;
            render::SurfaceBlit blit = context(*l);
            wlr_surface_for_each_surface(l->surface->surface, draw, &blit);
        }
    }
    if (band != Band::above) return;
    // Every panel's popups last: a menu is never under a bubble.
    for (const auto& l : layers_) {
        if (l->surface->output != output.wlr || !l->surface->mapped) continue;
        render::SurfaceBlit blit = context(*l);
        wlr_layer_surface_v1_for_each_popup_surface(l->surface, draw, &blit);
    }
}

void LayerShell::frame_done(Output& output, const timespec& when) {
    for (const auto& l : layers_) {
        if (l->surface->output != output.wlr || !l->surface->mapped) continue;
        wlr_layer_surface_v1_for_each_surface(
            l->surface,
            [](wlr_surface* s, int, int, void* data) {
                wlr_surface_send_frame_done(s, static_cast<const timespec*>(data));
            },
            const_cast<timespec*>(&when));
    }
}

wlr_surface* LayerShell::surface_at(const warp::Vec2& table, Band band, double& sx,
                                    double& sy) const {
    // Popups are on top of everything, so they are found first.
    if (band == Band::above)
        for (auto it = layers_.rbegin(); it != layers_.rend(); ++it) {
            const Layer& l = **it;
            if (!l.surface->mapped) continue;
            if (wlr_surface* s = wlr_layer_surface_v1_popup_surface_at(
                    l.surface, table.x() - l.box.x, table.y() - l.box.y, &sx, &sy))
                return s;
        }
    for (auto it = layers_.rbegin(); it != layers_.rend(); ++it) {
        const Layer& l = **it;
        if (!l.surface->mapped || band_of(l) != band) continue;
        if (wlr_surface* s = wlr_surface_surface_at(l.surface->surface, table.x() - l.box.x,
                                                    table.y() - l.box.y, &sx, &sy))
            return s;
    }
    return nullptr;
}

warp::Rect LayerShell::usable_area(warp::Rect table) const {
    for (const auto& l : layers_) {
        const auto& st = l->surface->current;
        if (!l->surface->mapped || st.exclusive_zone <= 0) continue;
        const double zone = st.exclusive_zone;
        const uint32_t a = st.anchor;
        const bool top = a & ZWLR_LAYER_SURFACE_V1_ANCHOR_TOP,
                   bottom = a & ZWLR_LAYER_SURFACE_V1_ANCHOR_BOTTOM;
        const bool left = a & ZWLR_LAYER_SURFACE_V1_ANCHOR_LEFT,
                   right = a & ZWLR_LAYER_SURFACE_V1_ANCHOR_RIGHT;
        // A zone belongs to the one edge the surface is anchored to (alone or with both
        // neighbouring edges), as in the protocol.
        if (top && !bottom && (left == right))
            table.y0 = std::max(table.y0, double(l->box.y) + zone);
        else if (bottom && !top && (left == right))
            table.y1 = std::min(table.y1, double(l->box.y + l->box.height) - zone);
        else if (left && !right && (top == bottom))
            table.x0 = std::max(table.x0, double(l->box.x) + zone);
        else if (right && !left && (top == bottom))
            table.x1 = std::min(table.x1, double(l->box.x + l->box.width) - zone);
    }
    return table;
}

wlr_surface* LayerShell::exclusive_keyboard() const {
    for (const auto& l : layers_)
        if (l->surface->mapped && !l->going && band_of(*l) == Band::above &&
            l->surface->current.keyboard_interactive ==
                ZWLR_LAYER_SURFACE_V1_KEYBOARD_INTERACTIVITY_EXCLUSIVE)
            return l->surface->surface;
    return nullptr;
}

} // namespace bubbles
