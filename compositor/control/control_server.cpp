#include "control_server.hpp"

#include "compositor/input/input_method_relay.hpp"

#include "bubble_report.hpp"
#include "commands.hpp"

#include "compositor/layout/table_layout.hpp"

#include "bubbles-control-unstable-v1-protocol.h"
#include "compositor/input/seat.hpp"
#include "compositor/output/output.hpp"
#include "compositor/security/session_lock.hpp"
#include "compositor/sensing/sensing_feed.hpp"
#include "compositor/server.hpp"

#include <nlohmann/json.hpp>

namespace bubbles {

namespace {

using nlohmann::json;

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

std::string ControlServer::list_json() const {
    json out = json::array();
    for (const auto& b : server_.bubbles()) out.push_back(bubble_json(server_, *b));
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
                           {"power", o->powered_off() ? "off" : "on"},
                           {"frames", st.frames},
                           {"last_ms", st.last_ms},
                           {"mean_ms", st.total_ms / n},
                           {"last_cpu_ms", st.last_cpu_ms},
                           {"mean_cpu_ms", st.total_cpu_ms / n}});
    }
    json layout = nullptr;
    if (const TableLayout* t = server_.table_layout.get())
        layout = {{"enabled", t->enabled()}, {"running", t->running()}, {"steps", t->steps()}};
    const Server::SaveStatus& saving = server_.save_status();
    const json state_file = {{"path", server_.layout_path()},
                             {"saves", saving.saves},
                             {"failures", saving.failures},
                             {"error", saving.error.empty() ? json(nullptr) : json(saving.error)}};
    // What the pointer holds and which modifiers are down: a test waits on these rather
    // than on time.
    json modifiers = json::array();
    const uint32_t mods = server_.seat->modifiers();
    const std::pair<uint32_t, const char*> names[] = {{WLR_MODIFIER_SHIFT, "shift"},
                                                      {WLR_MODIFIER_CTRL, "ctrl"},
                                                      {WLR_MODIFIER_ALT, "alt"},
                                                      {WLR_MODIFIER_LOGO, "logo"}};
    for (const auto& [bit, name] : names)
        if (mods & bit) modifiers.push_back(name);
    const char* grab = server_.seat->grab_name();
    const char* pen = server_.seat->pen_path();
    // The text cursor of the window an input method composes for, and where its candidate
    // windows go on the table.
    json composing = nullptr;
    if (const auto cursor = server_.seat->input_method().text_cursor()) {
        const auto at = server_.seat->input_method().popup_origin();
        composing = {{"cursor", {cursor->x, cursor->y, cursor->width, cursor->height}},
                     {"popup_at", at ? json{at->x(), at->y()} : json(nullptr)},
                     {"grabs_keyboard", server_.seat->input_method().grabs_keyboard()}};
    }
    const json seat = {{"modifiers", modifiers},
                       {"grab", grab ? json(grab) : json(nullptr)},
                       {"pen", pen ? json(pen) : json(nullptr)},
                       {"edge_scroll", server_.seat->edge_scroll_state()},
                       {"input_method", composing}};
    const SessionLock& lock = *server_.session_lock;
    const json session_lock = {
        {"locked", lock.locked()}, {"abandoned", lock.abandoned()}, {"surfaces", lock.surfaces()}};
    return json{{"painter", server_.painter->name()},
                {"bubbles", server_.bubbles().size()},
                {"commits", server_.commits_handled()},
                {"outputs", outputs},
                {"layout", layout},
                {"state_file", state_file},
                {"seat", seat},
                {"session_lock", session_lock}}
        .dump();
}

void ControlServer::repaint(unsigned frames) {
    for (const auto& o : server_.outputs) o->repaint_full(frames);
}

bool ControlServer::run_json(const std::string& request, std::string& out, uint32_t& code) {
    const json doc = json::parse(request, nullptr, false);
    CommandResult r;
    if (doc.is_discarded()) {
        r.status = CommandResult::Status::invalid_argument;
        r.error = "an operation is a JSON object with an \"op\"";
    } else {
        r = run_command(server_, doc);
    }
    switch (r.status) {
    case CommandResult::Status::done:
        out = r.answer.dump();
        return true;
    case CommandResult::Status::invalid_argument:
        code = ZBUBBLES_CONTROL_RESULT_V1_ERROR_INVALID_ARGUMENT;
        break;
    case CommandResult::Status::unknown_bubble:
        code = ZBUBBLES_CONTROL_RESULT_V1_ERROR_UNKNOWN_BUBBLE;
        break;
    case CommandResult::Status::failed:
        code = ZBUBBLES_CONTROL_RESULT_V1_ERROR_FAILED;
        break;
    }
    out = std::move(r.error);
    return false;
}

} // namespace bubbles
