#include "popup_placement.hpp"

#include <algorithm>
#include <cmath>

namespace bubbles {

std::optional<warp::Vec2> popup_offset(const Bubble& host, const warp::Vec2& anchor) {
    if (!host.has_warp()) return std::nullopt;
    const warp::BubbleGeometry& g = host.geometry();
    // R is in the mesh's frame, the anchor in the client's: the focus offset lies between.
    constexpr double inside = 1e-3;
    const warp::Rect r{g.R.x0 + inside, g.R.y0 + inside, g.R.x1 - inside, g.R.y1 - inside};
    const warp::Vec2 on_r = r.clamp(anchor + g.focus_offset) - g.focus_offset;
    const std::optional<warp::Vec2> shown = host.table_point(on_r);
    if (!shown) return std::nullopt;
    // Whole table pixels: the popup's pixels are copied, not filtered.
    const warp::Vec2 d = *shown - anchor;
    return warp::Vec2(std::round(d.x()), std::round(d.y()));
}

namespace {

// Slides [lo, hi] into [area_lo, area_hi] (to its start when it is the longer).
double slide_into(double lo, double hi, double area_lo, double area_hi) {
    if (hi > area_hi) return std::max(area_hi - hi, area_lo - lo);
    if (lo < area_lo) return area_lo - lo;
    return 0;
}

} // namespace

std::vector<PlacedPopup> place_popups(const Bubble& host, const std::vector<PopupTree>& trees,
                                      const AreaAt& area_at) {
    std::vector<PlacedPopup> placed;
    for (const PopupTree& tree : trees) {
        const std::optional<warp::Vec2> offset = popup_offset(host, tree.anchor);
        if (!offset) continue;
        const size_t first = placed.size();
        for (const auto& [surface, corner] : tree.surfaces) {
            const warp::Vec2 at = corner + *offset;
            placed.push_back({surface,
                              {at.x(), at.y(), at.x() + surface->current.width,
                               at.y() + surface->current.height}});
        }
        if (placed.size() == first || !area_at) continue;
        warp::Rect box = placed[first].table;
        for (size_t i = first + 1; i < placed.size(); ++i) box = box.united(placed[i].table);
        // An xdg popup was already unconstrained to this area by its positioner (flipped or
        // slid as it allows); an X menu places itself, so it is slid here.
        const warp::Rect area = area_at(tree.anchor + *offset);
        const warp::Vec2 slide{slide_into(box.x0, box.x1, area.x0, area.x1),
                               slide_into(box.y0, box.y1, area.y0, area.y1)};
        for (size_t i = first; i < placed.size(); ++i) {
            warp::Rect& r = placed[i].table;
            r = {r.x0 + slide.x(), r.y0 + slide.y(), r.x1 + slide.x(), r.y1 + slide.y()};
        }
    }
    return placed;
}

const PlacedPopup* popup_at(const std::vector<PlacedPopup>& placed, const warp::Vec2& table,
                            double& sx, double& sy) {
    for (auto it = placed.rbegin(); it != placed.rend(); ++it) {
        const warp::Rect& r = it->table;
        if (table.x() < r.x0 || table.y() < r.y0 || table.x() >= r.x1 || table.y() >= r.y1)
            continue;
        const double x = table.x() - it->table.x0, y = table.y() - it->table.y0;
        if (!wlr_surface_point_accepts_input(it->surface, x, y)) continue;
        sx = x;
        sy = y;
        return &*it;
    }
    return nullptr;
}

warp::Rect extent_of(const std::vector<PlacedPopup>& placed) {
    if (placed.empty()) return {};
    warp::Rect e = placed.front().table;
    for (const PlacedPopup& p : placed) e = e.united(p.table);
    return e;
}

} // namespace bubbles
