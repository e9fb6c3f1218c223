// Control-protocol operation documents through ControlServer::run_json (parsed, then run by
// control/commands, where the key bindings' documents go too), on a real compositor
// (headless, pixman, a small output so that repaints stay cheap under the sanitizers) made
// once in this process. An input is one document a line. A bubble is named by its place:
// "id" (and each of "ids") n stands for the n-th bubble on the table, so that inputs keep
// reaching bubbles while ids grow. Every document is answered, with the bubble's JSON or an
// error, and the compositor keeps a sound table.
//
// Each input starts from the same table: two lights and a window of the target's own
// (test_window.hpp), made again after every input as clones of bubbles kept off the table,
// whose warps are solved once. So an input costs what its operations cost, not the table's
// set-up, and one input's findings replay alone. The layout engine is off: its steps follow
// the wall clock, so that a slow input would be followed by a slower one (the engine has its
// own tests, and the layout-state target reads what it saves). Every bubble solves a field
// of 40×30 nodes (warp-field), not 100×75: the same solver and tracer at a sixth of the work,
// which an operation that reshapes pays each time.
//
// Operations that start programs, read files named in the document, end the session or
// change the outputs for good are not sent (exec, exit, reload, vnc connect, laser play,
// touch play, tablet play, sensing calibrate, obstacles load, output create, output unplug):
// what they parse is checked by their own tests.
#include "fuzz_target.hpp"
#include "test_window.hpp"

#include "compositor/bubble/bubble.hpp"
#include "compositor/bubble/light.hpp"
#include "compositor/control/control_server.hpp"
#include "compositor/server.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace {

using bubbles::Bubble;
using bubbles::Server;
using nlohmann::json;

// A light the target keeps: put out, it leaves the table, and the next input finds it lit.
class KeptLight final : public bubbles::Light {
public:
    KeptLight(Server& server, uint32_t number, uint32_t rgb)
        : Light(number, rgb, 1.0, {})
        , server_(server) {}
    void close() override { server_.remove_bubbles_of(*this); }

private:
    Server& server_;
};

constexpr int window_width = 200, window_height = 150;

struct Fixture {
    Server* server = nullptr;
    std::unique_ptr<KeptLight> warm, cold;
    std::unique_ptr<bubbles::fuzz::TestWindow> window;
    // The table each input starts from: bubbles never put on the table, cloned onto it.
    std::vector<std::unique_ptr<Bubble>> originals;
};

std::unique_ptr<Bubble> original(const Server& server, bubbles::Content& content, double x,
                                 double y) {
    bubbles::warp::WarpParams params;
    params.V_delta = server.config.V_delta;
    params.field_M = server.config.field_columns;
    params.field_N = server.config.field_rows;
    auto b = std::make_unique<Bubble>(0, content, server.config.focus_shape, params);
    const wlr_box geo = content.geometry();
    bubbles::fuzz::require(b->update_size(geo.width, geo.height) && b->has_warp(),
                           "the starting bubbles have warps");
    b->set_pose({0.5, 0, {x, y}});
    return b;
}

Fixture& fixture() {
    static bubbles::fuzz::InputFile home(".state");
    // Never destroyed: wlroots leaves its globals' deferred destruction to the event loop,
    // which a process that exits does not run, and the leak checker would blame the input
    // that happened to be last.
    static Fixture* const made = [] {
        setenv("WLR_BACKENDS", "headless", 1);
        setenv("WLR_RENDERER", "pixman", 1);
        setenv("WLR_LIBINPUT_NO_DEVICES", "1", 1);
        setenv("XDG_STATE_HOME", home.dir().c_str(), 1);
        if (!std::getenv("XDG_RUNTIME_DIR")) setenv("XDG_RUNTIME_DIR", home.dir().c_str(), 1);
        wlr_log_init(WLR_ERROR, nullptr);
        bubbles::Config config = bubbles::Config::parse(
            "xwayland off\nheadless-size 320x240\nlayout off\nwarp-field 40 30\n", "fuzz");
        auto* f = new Fixture;
        f->server = new Server(std::move(config));
        std::string error;
        bubbles::fuzz::require(f->server->start(error), "the compositor starts headless");
        f->warm = std::make_unique<KeptLight>(*f->server, 1, 0xffcc66);
        f->cold = std::make_unique<KeptLight>(*f->server, 2, 0x66ccff);
        f->window =
            std::make_unique<bubbles::fuzz::TestWindow>(*f->server, window_width, window_height);
        f->originals.push_back(original(*f->server, *f->warm, 20, 20));
        f->originals.push_back(original(*f->server, *f->cold, 200, 20));
        f->originals.push_back(original(*f->server, *f->window, 90, 130));
        return f;
    }();
    return *made;
}

// Whatever the last input left goes (the cut buffer too), and the starting table is put back.
void reset(Fixture& f) {
    Server& server = *f.server;
    std::vector<uint32_t> ids;
    if (!server.cut_buffer().empty()) server.operations.paste(std::nullopt, ids);
    ids.clear();
    for (const auto& b : server.bubbles()) ids.push_back(b->id());
    if (!ids.empty())
        bubbles::fuzz::require(!server.operations.remove(ids), "every bubble can be deleted");
    while (server.take_hidden_content()) {
    }
    bubbles::fuzz::require(server.bubbles().empty() && server.cut_buffer().empty(),
                           "the table is empty");
    f.window->reset(window_width, window_height);
    f.warm->set(0xffcc66, 1.0);
    f.cold->set(0x66ccff, 1.0);
    for (const auto& o : f.originals) {
        Bubble* b = server.clone_bubble(*o);
        server.operations.clear_annotations(b->id());
    }
}

// Left out: what starts programs, ends or reloads the session, reads files, or (outputs)
// changes the one compositor every later input runs on for good.
bool sent(const std::string& op) {
    static const std::set<std::string> not_sent = {
        "exec",        "output create",     "output unplug", "exit",
        "reload",      "vnc connect",       "laser play",    "touch play",
        "tablet play", "sensing calibrate", "obstacles load"};
    return !not_sent.count(op);
}

// "id": n (and each of "ids") as the n-th bubble on the table.
void name_bubbles(json& doc, const Server& server) {
    const auto& table = server.bubbles();
    if (table.empty()) return;
    const auto nth = [&](json& v) {
        if (v.is_number_unsigned()) v = table[v.get<uint64_t>() % table.size()]->id();
    };
    if (const auto it = doc.find("id"); it != doc.end()) nth(*it);
    if (const auto it = doc.find("ids"); it != doc.end() && it->is_array())
        for (auto& v : *it) nth(v);
}

void check_table(const Server& server) {
    for (const auto& b : server.bubbles()) {
        const auto& pose = b->pose();
        bubbles::fuzz::require(
            std::isfinite(pose.scale) && pose.scale > 0 && std::isfinite(pose.angle) &&
                std::isfinite(pose.translation.x()) && std::isfinite(pose.translation.y()),
            "every bubble has a finite pose");
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    Fixture& f = fixture();
    Server& server = *f.server;
    reset(f);
    const std::string_view text = bubbles::fuzz::as_text(data, size);
    size_t begin = 0;
    while (begin <= text.size()) {
        size_t end = text.find('\n', begin);
        if (end == std::string_view::npos) end = text.size();
        std::string request(text.substr(begin, end - begin));
        begin = end + 1;
        json doc = json::parse(request, nullptr, false);
        if (doc.is_object()) {
            if (doc.contains("op") && doc["op"].is_string() && !sent(doc["op"].get<std::string>()))
                continue;
            name_bubbles(doc, server);
            request = doc.dump();
        }
        std::string out;
        uint32_t code = 0;
        const bool ok = server.control->run_json(request, out, code);
        bubbles::fuzz::require(!out.empty(), "every document is answered");
        if (ok)
            bubbles::fuzz::require(!json::parse(out, nullptr, false).is_discarded(),
                                   "an answer is JSON");
        // The window takes the size it was given, and what the operations scheduled (saves,
        // repaints) runs as it would.
        f.window->commit();
        wl_event_loop_dispatch(server.loop, 0);
        wl_display_flush_clients(server.display);
        check_table(server);
    }
    return 0;
}
