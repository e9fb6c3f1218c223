#include "bubble_report.hpp"

#include "compositor/input/seat.hpp"
#include "compositor/layout/table_layout.hpp"
#include "compositor/server.hpp"

namespace bubbles {

using nlohmann::json;

nlohmann::json points_json(const warp::Polygon& points) {
    json out = json::array();
    for (const auto& p : points) out.push_back({p.x(), p.y()});
    return out;
}

json bubble_json(const Server& server, const Bubble& b) {
    const Content& c = b.content();
    json entry = {
        {"id", b.id()},
        {"kind", c.kind()},
        {"app_id", c.app_id()},
        {"title", c.title()},
        {"focused", server.seat->focused() == &b},
        {"pinned", server.table_layout && server.table_layout->pinned(b.id())},
        {"plain", b.is_plain()},
        {"fill", b.fill() == WindowFill::output  ? "fullscreen"
                 : b.fill() == WindowFill::table ? "maximized"
                                                 : "none"},
        {"group",
         server.table_layout ? server.table_layout->group_of(b.id()) : std::vector<uint32_t>{}},
        {"pose",
         {{"x", b.pose().translation.x()},
          {"y", b.pose().translation.y()},
          {"rotation", b.pose().angle},
          {"scale", b.pose().scale}}},
    };
    const wlr_box geo = c.geometry();
    entry["geometry"] = {{"x", geo.x}, {"y", geo.y}, {"width", geo.width}, {"height", geo.height}};
    json surfaces = json::array();
    c.for_each_surface([&](wlr_surface* s, double x, double y) {
        surfaces.push_back({{"x", x},
                            {"y", y},
                            {"width", s->current.width},
                            {"height", s->current.height},
                            {"scale", s->current.scale}});
    });
    entry["surfaces"] = std::move(surfaces);
    // Its popups where they show: upright, 1:1, table coordinates.
    json popups = json::array();
    for (const PlacedPopup& p : server.popups_of(b))
        popups.push_back({{"x", p.table.x0},
                          {"y", p.table.y0},
                          {"width", p.table.width()},
                          {"height", p.table.height()}});
    entry["popups"] = std::move(popups);
    if (b.has_warp()) {
        const warp::BubbleGeometry& g = b.geometry();
        entry["content"] = {{"width", g.content_w}, {"height", g.content_h}};
        entry["rect"] = {
            {"x", g.R.x0}, {"y", g.R.y0}, {"width", g.R.width()}, {"height", g.R.height()}};
        entry["shape"] = points_json(g.S.points());
        {
            warp::Polygon on_table;
            const warp::Similarity m = b.content_to_table();
            for (const auto& p : g.S.points()) on_table.push_back(m.apply(p));
            entry["shape_table"] = points_json(on_table);
        }
        entry["focus"] = {g.focus_offset.x(), g.focus_offset.y()};
        entry["vdelta"] = b.params().V_delta;
        entry["ddelta"] = b.params().D_delta;
        entry["mode"] = warp::context_mode_name(b.params().mode);
        // The warping grid shown: a freeform drag's preview uses a reduced one.
        entry["grid"] = {b.warp().mesh.width(), b.warp().mesh.height()};
        entry["previewing"] = b.previewing();
        entry["outline"] = points_json(b.outline_table());
        const Annotations* notes = server.find_annotations(b.content());
        entry["annotations"] = notes ? notes->size() : 0;
        const warp::Rect t = b.table_bounds();
        entry["bounds"] = {{"x", t.x0}, {"y", t.y0}, {"width", t.width()}, {"height", t.height()}};
    } else {
        entry["rect"] = nullptr;
        entry["shape"] = nullptr;
        entry["outline"] = nullptr;
    }
    return entry;
}

} // namespace bubbles
