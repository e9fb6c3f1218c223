#include "control_server.hpp"

#include "compositor/layout/table_layout.hpp"

#include "bubbles-control-unstable-v1-protocol.h"
#include "compositor/input/seat.hpp"
#include "compositor/output/output.hpp"
#include "compositor/sensing/sensing_feed.hpp"
#include "compositor/server.hpp"

#include <nlohmann/json.hpp>

namespace bubbles {

namespace {

using nlohmann::json;

json points_json(const warp::Polygon& points) {
    json out = json::array();
    for (const auto& p : points) out.push_back({p.x(), p.y()});
    return out;
}

// A Wayland message holds at most 4096 bytes; answers go out in pieces well below that.
constexpr size_t chunk_size = 2048;

void answer(wl_client* client, uint32_t version, uint32_t id, const std::string* text,
            uint32_t error_code, const std::string& message) {
    wl_resource* result = wl_resource_create(client, &zbubbles_control_result_v1_interface,
                                             static_cast<int>(version), id);
    if (!result) {
        wl_client_post_no_memory(client);
        return;
    }
    if (text) {
        for (size_t at = 0; at < text->size(); at += chunk_size)
            zbubbles_control_result_v1_send_data(result, text->substr(at, chunk_size).c_str());
        zbubbles_control_result_v1_send_done(result);
    } else {
        zbubbles_control_result_v1_send_failed(result, error_code, message.c_str());
    }
    wl_resource_destroy(result);
}

// What one bound control object holds: the server, and the operation being sent in chunks.
struct ControlClient {
    ControlServer* server;
    std::string pending;
};

ControlClient* client_of(wl_resource* resource) {
    return static_cast<ControlClient*>(wl_resource_get_user_data(resource));
}

ControlServer* control_of(wl_resource* resource) {
    return client_of(resource)->server;
}

// An operation document is at most this long (a shape of max_shape_points points fits).
constexpr size_t max_operation_size = 4 << 20;

// Both directions of point mapping answer the same way: JSON, or an unknown bubble.
template <bool (ControlServer::*query)(uint32_t, double, double, std::string&) const>
void map_request(wl_client* client, wl_resource* resource, uint32_t id, uint32_t bubble,
                 wl_fixed_t x, wl_fixed_t y) {
    std::string text;
    const uint32_t version = static_cast<uint32_t>(wl_resource_get_version(resource));
    if ((control_of(resource)->*query)(bubble, wl_fixed_to_double(x), wl_fixed_to_double(y), text))
        answer(client, version, id, &text, 0, "");
    else
        answer(client, version, id, nullptr, ZBUBBLES_CONTROL_RESULT_V1_ERROR_UNKNOWN_BUBBLE, text);
}

const struct zbubbles_control_v1_interface control_impl = {
    .destroy = [](wl_client*, wl_resource* resource) { wl_resource_destroy(resource); },
    .list =
        [](wl_client* client, wl_resource* resource, uint32_t id) {
            const std::string text = control_of(resource)->list_json();
            answer(client, static_cast<uint32_t>(wl_resource_get_version(resource)), id, &text, 0,
                   "");
        },
    .map_point = map_request<&ControlServer::map_json>,
    .stats =
        [](wl_client* client, wl_resource* resource, uint32_t id) {
            const std::string text = control_of(resource)->stats_json();
            answer(client, static_cast<uint32_t>(wl_resource_get_version(resource)), id, &text, 0,
                   "");
        },
    .repaint =
        [](wl_client* client, wl_resource* resource, uint32_t id, uint32_t frames) {
            control_of(resource)->repaint(frames);
            const std::string text = "null";
            answer(client, static_cast<uint32_t>(wl_resource_get_version(resource)), id, &text, 0,
                   "");
        },
    .add_chunk =
        [](wl_client*, wl_resource* resource, const char* chunk) {
            ControlClient* c = client_of(resource);
            // An oversized operation is refused when it runs; what comes beyond the limit is
            // dropped here so that a runaway client cannot grow it without end.
            if (c->pending.size() <= max_operation_size) c->pending += chunk;
        },
    .run =
        [](wl_client* client, wl_resource* resource, uint32_t id) {
            ControlClient* c = client_of(resource);
            std::string request = std::move(c->pending);
            c->pending.clear();
            std::string text;
            uint32_t code = 0;
            const uint32_t version = static_cast<uint32_t>(wl_resource_get_version(resource));
            if (request.size() > max_operation_size)
                answer(client, version, id, nullptr,
                       ZBUBBLES_CONTROL_RESULT_V1_ERROR_INVALID_ARGUMENT,
                       "the operation is longer than " + std::to_string(max_operation_size) +
                           " bytes");
            else if (c->server->run_json(request, text, code))
                answer(client, version, id, &text, 0, "");
            else
                answer(client, version, id, nullptr, code, text);
        },
    .map_surface_point = map_request<&ControlServer::map_surface_json>,
};

} // namespace

ControlServer::ControlServer(Server& server)
    : server_(server)
    , global_(wl_global_create(server.display, &zbubbles_control_v1_interface, 1, this,
                               &ControlServer::bind)) {}

ControlServer::~ControlServer() {
    wl_global_destroy(global_);
}

void ControlServer::bind(wl_client* client, void* data, uint32_t version, uint32_t id) {
    wl_resource* resource =
        wl_resource_create(client, &zbubbles_control_v1_interface, static_cast<int>(version), id);
    if (!resource) {
        wl_client_post_no_memory(client);
        return;
    }
    auto* state = new ControlClient{static_cast<ControlServer*>(data), {}};
    wl_resource_set_implementation(resource, &control_impl, state,
                                   [](wl_resource* r) { delete client_of(r); });
}

json ControlServer::bubble_json(const Bubble& b) const {
    const Content& c = b.content();
    json entry = {
        {"id", b.id()},
        {"kind", c.kind()},
        {"app_id", c.app_id()},
        {"title", c.title()},
        {"focused", server_.seat->focused() == &b},
        {"pinned", server_.table_layout && server_.table_layout->pinned(b.id())},
        {"group",
         server_.table_layout ? server_.table_layout->group_of(b.id()) : std::vector<uint32_t>{}},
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
        surfaces.push_back(
            {{"x", x}, {"y", y}, {"width", s->current.width}, {"height", s->current.height}});
    });
    entry["surfaces"] = std::move(surfaces);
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
        entry["outline"] = points_json(b.outline_table());
        const Annotations* notes = server_.find_annotations(b.content());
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

std::string ControlServer::list_json() const {
    json out = json::array();
    for (const auto& b : server_.bubbles()) out.push_back(bubble_json(*b));
    return out.dump();
}

bool ControlServer::map_json(uint32_t id, double x, double y, std::string& out) const {
    const Bubble* b = server_.find_bubble(id);
    if (!b) {
        out = "no bubble " + std::to_string(id);
        return false;
    }
    const ContentHit hit = b->hit({x, y});
    if (hit.region == BubbleRegion::none) {
        out = "null";
        return true;
    }
    const wlr_box geo = b->content().geometry();
    const warp::Vec2& surface = hit.surface;
    out = json{{"bubble", id},
               {"region", region_name(hit.region)},
               {"x", surface.x() + geo.x},
               {"y", surface.y() + geo.y},
               {"content_x", hit.content.x()},
               {"content_y", hit.content.y()}}
              .dump();
    return true;
}

bool ControlServer::map_surface_json(uint32_t id, double x, double y, std::string& out) const {
    const Bubble* b = server_.find_bubble(id);
    if (!b) {
        out = "no bubble " + std::to_string(id);
        return false;
    }
    const wlr_box geo = b->content().geometry();
    const auto table = b->table_point({x - geo.x, y - geo.y});
    if (!table) {
        out = "null";
        return true;
    }
    out = json{{"bubble", id},
               {"region", region_name(b->region_of_content({x - geo.x, y - geo.y}))},
               {"x", table->x()},
               {"y", table->y()}}
              .dump();
    return true;
}

std::string ControlServer::stats_json() const {
    json outputs = json::array();
    for (const auto& o : server_.outputs) {
        const FrameStats& st = o->stats();
        const double n = st.frames > 0 ? double(st.frames) : 1.0;
        outputs.push_back({{"name", o->wlr->name},
                           {"width", o->wlr->width},
                           {"height", o->wlr->height},
                           {"frames", st.frames},
                           {"last_ms", st.last_ms},
                           {"mean_ms", st.total_ms / n},
                           {"last_cpu_ms", st.last_cpu_ms},
                           {"mean_cpu_ms", st.total_cpu_ms / n}});
    }
    json layout = nullptr;
    if (const TableLayout* t = server_.table_layout.get())
        layout = {{"enabled", t->enabled()}, {"running", t->running()}, {"steps", t->steps()}};
    return json{{"painter", server_.painter->name()},
                {"bubbles", server_.bubbles().size()},
                {"outputs", outputs},
                {"layout", layout}}
        .dump();
}

void ControlServer::repaint(unsigned frames) {
    for (const auto& o : server_.outputs) o->repaint_full(frames);
}

namespace {

// Arguments of an operation document, checked as they are read.
class OpArgs {
public:
    explicit OpArgs(const json& doc)
        : doc_(doc) {}
    uint32_t id() {
        const auto it = doc_.find("id");
        if (it == doc_.end() || !it->is_number_unsigned() || it->get<uint64_t>() > 0xffffffffu) {
            fail("'id' must be a bubble id");
            return 0;
        }
        return it->get<uint32_t>();
    }
    double number(const char* key, std::optional<double> fallback = std::nullopt) {
        const auto it = doc_.find(key);
        if (it == doc_.end()) {
            if (!fallback) fail(std::string("'") + key + "' is missing");
            return fallback.value_or(0);
        }
        if (!it->is_number()) {
            fail(std::string("'") + key + "' must be a number");
            return 0;
        }
        return it->get<double>();
    }
    std::string word(const char* key) {
        const auto it = doc_.find(key);
        if (it == doc_.end() || !it->is_string()) {
            fail(std::string("'") + key + "' must be a string");
            return {};
        }
        return it->get<std::string>();
    }
    warp::Polygon points(const char* key) {
        warp::Polygon out;
        const auto it = doc_.find(key);
        if (it == doc_.end() || !it->is_array()) {
            fail(std::string("'") + key + "' must be an array of [x, y] points");
            return out;
        }
        if (it->size() > max_shape_points) {
            fail("a shape has at most " + std::to_string(max_shape_points) + " points, not " +
                 std::to_string(it->size()));
            return out;
        }
        for (const auto& p : *it) {
            if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) {
                fail(std::string("'") + key + "' must be an array of [x, y] points");
                return {};
            }
            out.push_back({p[0].get<double>(), p[1].get<double>()});
        }
        return out;
    }
    std::vector<uint32_t> ids(const char* key) {
        std::vector<uint32_t> out;
        const auto it = doc_.find(key);
        if (it == doc_.end() || !it->is_array()) {
            fail(std::string("'") + key + "' must be an array of bubble ids");
            return out;
        }
        for (const auto& v : *it) {
            if (!v.is_number_unsigned() || v.get<uint64_t>() > 0xffffffffu) {
                fail(std::string("'") + key + "' must be an array of bubble ids");
                return {};
            }
            out.push_back(v.get<uint32_t>());
        }
        return out;
    }
    const std::string& error() const { return error_; }

private:
    void fail(std::string message) {
        if (error_.empty()) error_ = std::move(message);
    }
    const json& doc_;
    std::string error_;
};

constexpr double degrees = 3.14159265358979323846 / 180;

// A colour sent as a JSON number: 0xRRGGBB.
bool whole_colour(double c) {
    return c >= 0 && c <= double(0xffffff) && c == std::floor(c);
}
constexpr const char* colour_error = "a colour is 0xRRGGBB as a whole number, at most 16777215";

} // namespace

bool ControlServer::run_json(const std::string& request, std::string& out, uint32_t& code) {
    code = ZBUBBLES_CONTROL_RESULT_V1_ERROR_INVALID_ARGUMENT;
    const json doc = json::parse(request, nullptr, false);
    if (doc.is_discarded() || !doc.is_object() || !doc.contains("op") || !doc["op"].is_string()) {
        out = "an operation is a JSON object with an \"op\"";
        return false;
    }
    const std::string op = doc["op"].get<std::string>();
    OpArgs a(doc);
    Operations& ops = server_.operations;
    OpError error;
    uint32_t id = 0;
    // Arguments are all read before the operation runs, so that a bad one changes nothing.
    const auto run = [&](auto&& operation) {
        if (!a.error().empty()) {
            error = a.error();
            return;
        }
        error = operation();
    };
    if (op == "edit") {
        id = a.id();
        const warp::Vec2 L0(a.number("x0"), a.number("y0")), Lt(a.number("x1"), a.number("y1"));
        run([&] { return ops.edit(id, L0, Lt); });
    } else if (op == "shape") {
        id = a.id();
        const warp::Polygon pts = a.points("points");
        run([&] { return ops.set_shape(id, pts); });
    } else if (op == "align") {
        id = a.id();
        const warp::Alignment al{a.number("dx", 0), a.number("dy", 0), a.number("zoom", 1),
                                 a.number("angle", 0) * degrees};
        run([&] { return ops.align(id, al); });
    } else if (op == "focus") {
        id = a.id();
        const warp::Vec2 d(a.number("dx"), a.number("dy"));
        run([&] { return ops.focus(id, d); });
    } else if (op == "vdelta") {
        id = a.id();
        const double v = a.number("value");
        run([&] { return ops.set_vdelta(id, v); });
    } else if (op == "ddelta") {
        id = a.id();
        const double v = a.number("value");
        run([&] { return ops.set_ddelta(id, v); });
    } else if (op == "mode") {
        id = a.id();
        const std::string m = a.word("mode");
        run([&] { return ops.set_mode(id, m); });
    } else if (op == "move") {
        id = a.id();
        const warp::Vec2 to(a.number("x"), a.number("y"));
        run([&] { return ops.move(id, to); });
    } else if (op == "rotate") {
        id = a.id();
        const double deg = a.number("degrees");
        run([&] { return ops.rotate(id, deg); });
    } else if (op == "scale") {
        id = a.id();
        const double f = a.number("factor");
        run([&] { return ops.scale(id, f); });
    } else if (op == "aspect") {
        id = a.id();
        const double ratio = a.number("ratio");
        run([&] { return ops.aspect(id, ratio); });
    } else if (op == "push") {
        id = a.id();
        const warp::Vec2 v(a.number("vx"), a.number("vy"));
        run([&] { return ops.push(id, v); });
    } else if (op == "group") {
        const std::vector<uint32_t> members = a.ids("ids");
        run([&] { return ops.group(members); });
        if (!error && !members.empty()) id = members[0];
    } else if (op == "ungroup") {
        id = a.id();
        run([&] { return ops.ungroup(id); });
    } else if (op == "pin") {
        id = a.id();
        const std::string state = a.word("state");
        if (a.error().empty() && state != "on" && state != "off") {
            out = "pin wants on or off, not '" + state + "'";
            return false;
        }
        run([&] { return ops.pin(id, state == "on"); });
    } else if (op == "obstacles") {
        const std::string what = a.word("action");
        if (a.error().empty() && what == "load") {
            const std::string path = a.word("path");
            run([&] { return ops.load_obstacles(path); });
        } else if (a.error().empty() && what == "clear") {
            run([&] { return ops.clear_obstacles(); });
        } else if (a.error().empty()) {
            out = "obstacles wants load or clear, not '" + what + "'";
            return false;
        } else {
            out = a.error();
            return false;
        }
        if (!error) {
            const auto& mask = server_.table_layout->obstacles();
            out = json{{"obstacles", !mask.empty()},
                       {"width", mask.pixels.cols},
                       {"height", mask.pixels.rows}}
                      .dump();
            return true;
        }
    } else if (op == "light new") {
        std::optional<warp::Vec2> at;
        if (doc.contains("x") || doc.contains("y")) at = warp::Vec2(a.number("x"), a.number("y"));
        const double colour = a.number("colour", double(0xffffff));
        const double intensity = a.number("intensity", 1.0);
        if (a.error().empty() && !whole_colour(colour)) {
            out = colour_error;
            return false;
        }
        uint32_t made = 0;
        run([&] { return ops.light_new(static_cast<uint32_t>(colour), intensity, at, made); });
        if (!error) id = made;
    } else if (op == "light set") {
        id = a.id();
        std::optional<uint32_t> rgb;
        std::optional<double> intensity;
        if (doc.contains("colour")) {
            const double colour = a.number("colour");
            if (a.error().empty() && !whole_colour(colour)) {
                out = colour_error;
                return false;
            }
            rgb = static_cast<uint32_t>(colour);
        }
        if (doc.contains("intensity")) intensity = a.number("intensity");
        run([&] { return ops.light_set(id, rgb, intensity); });
    } else if (op == "vnc connect") {
        const std::string address = a.word("address");
        const std::string password_file =
            doc.contains("password_file") ? a.word("password_file") : "";
        run([&] { return ops.vnc_connect(address, password_file); });
        if (!error) {
            out = json{{"vnc", address}, {"started", true}}.dump();
            return true;
        }
    } else if (op == "sensing calibrate") {
        const std::string path = doc.contains("path") ? a.word("path") : "";
        run([&] { return ops.sensing_calibrate(path); });
        if (!error) {
            out = server_.sensing->status().dump();
            return true;
        }
    } else if (op == "sensing status") {
        out = server_.sensing ? server_.sensing->status().dump() : json{{"enabled", false}}.dump();
        return true;
    } else if (op == "raise") {
        id = a.id();
        run([&] { return ops.raise(id); });
    } else if (op == "lower") {
        id = a.id();
        run([&] { return ops.lower(id); });
    } else if (op == "clone") {
        id = a.id();
        std::optional<warp::Vec2> at;
        if (doc.contains("x") || doc.contains("y")) at = warp::Vec2(a.number("x"), a.number("y"));
        uint32_t copy = 0;
        run([&] { return ops.clone(id, at, copy); });
        if (!error) id = copy;
    } else if (op == "annotate") {
        id = a.id();
        const warp::Polygon stroke = a.points("points");
        const double width = a.number("width", 4.0);
        const double colour = a.number("colour", double(0xff2020));
        run([&] { return ops.annotate(id, stroke, static_cast<uint32_t>(colour), width); });
    } else if (op == "clear-annotations") {
        id = a.id();
        run([&] { return ops.clear_annotations(id); });
    } else if (op == "mesh") {
        id = a.id();
        if (!a.error().empty()) {
            out = a.error();
            return false;
        }
        const Bubble* b = server_.find_bubble(id);
        if (!b || !b->has_warp()) {
            out = "no bubble " + std::to_string(id);
            code = ZBUBBLES_CONTROL_RESULT_V1_ERROR_UNKNOWN_BUBBLE;
            return false;
        }
        // The warping grid as drawn: each vertex's content point and its place on the table.
        const warp::WarpMesh& mesh = b->warp().mesh;
        const warp::Similarity m = b->content_to_table();
        warp::Polygon content = mesh.content_points(), table;
        for (const auto& w : mesh.warped()) table.push_back(m.apply(w));
        out = json{{"bubble", id},
                   {"width", mesh.width()},
                   {"height", mesh.height()},
                   {"content", points_json(content)},
                   {"table", points_json(table)},
                   {"flipped_triangles", mesh.flipped_triangles()}}
                  .dump();
        return true;
    } else if (op == "instantiate") {
        const warp::Polygon curve = a.points("points");
        uint32_t made = 0;
        run([&] { return ops.instantiate(curve, made); });
        if (!error) id = made;
    } else if (op == "cycle") {
        id = a.id();
        run([&] { return ops.cycle(id); });
    } else if (op == "undo") {
        id = a.id();
        run([&] { return ops.undo(id); });
    } else if (op == "swap") {
        const std::vector<uint32_t> pair = a.ids("ids");
        if (a.error().empty() && pair.size() != 2) {
            out = "swap wants two bubble ids";
            return false;
        }
        run([&] { return ops.swap(pair[0], pair[1]); });
        if (!error) id = pair[0];
    } else if (op == "delete" || op == "cut") {
        const std::vector<uint32_t> ids = a.ids("ids");
        run([&] { return op == "cut" ? ops.cut(ids) : ops.remove(ids); });
        if (!error) {
            out = json{{op == "cut" ? "cut" : "deleted", ids}}.dump();
            return true;
        }
    } else if (op == "paste") {
        std::optional<warp::Vec2> at;
        if (doc.contains("x") || doc.contains("y")) at = warp::Vec2(a.number("x"), a.number("y"));
        std::vector<uint32_t> made;
        run([&] { return ops.paste(at, made); });
        if (!error) {
            json bubbles = json::array();
            for (uint32_t m : made)
                if (const Bubble* b = server_.find_bubble(m)) bubbles.push_back(bubble_json(*b));
            out = json{{"pasted", bubbles}}.dump();
            return true;
        }
    } else {
        out = "unknown operation '" + op + "'";
        return false;
    }
    if (error) {
        out = *error;
        if (error->rfind("no bubble", 0) == 0)
            code = ZBUBBLES_CONTROL_RESULT_V1_ERROR_UNKNOWN_BUBBLE;
        return false;
    }
    const Bubble* b = server_.find_bubble(id);
    out = b ? bubble_json(*b).dump() : "null";
    return true;
}

} // namespace bubbles
