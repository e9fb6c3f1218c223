// Control-protocol operation documents through ControlServer::run_json (parsed, then run by
// control/commands, where the key bindings' documents go too), on a real compositor
// (headless, pixman, a small output so that repaints stay cheap under the sanitizers) in
// this process with lights for bubbles. An input is one document a
// line. A bubble is named by its place: "id" (and each of "ids") n stands for the n-th
// bubble on the table, so that inputs keep reaching bubbles while ids grow. Every document
// is answered, with the bubble's JSON or an error, and the compositor keeps a sound table.
// Operations that start programs, read files named in the document or end the session are
// not sent (exec, exit, reload, vnc connect, laser play, touch play, sensing calibrate,
// obstacles load): what they parse is checked by their own tests.
#include "fuzz_target.hpp"

#include "compositor/bubble/bubble.hpp"
#include "compositor/control/control_server.hpp"
#include "compositor/server.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <set>
#include <string>

namespace {

using bubbles::Server;
using nlohmann::json;

Server& compositor() {
    static bubbles::fuzz::InputFile home(".state");
    // Never destroyed: wlroots leaves its globals' deferred destruction to the event loop,
    // which a process that exits does not run, and the leak checker would blame the input
    // that happened to be last.
    static Server* const server = [] {
        setenv("WLR_BACKENDS", "headless", 1);
        setenv("WLR_RENDERER", "pixman", 1);
        setenv("WLR_LIBINPUT_NO_DEVICES", "1", 1);
        setenv("XDG_STATE_HOME", home.dir().c_str(), 1);
        if (!std::getenv("XDG_RUNTIME_DIR")) setenv("XDG_RUNTIME_DIR", home.dir().c_str(), 1);
        wlr_log_init(WLR_ERROR, nullptr);
        bubbles::Config config =
            bubbles::Config::parse("xwayland off\nheadless-size 320x240\n", "fuzz");
        auto* made = new Server(std::move(config));
        std::string error;
        bubbles::fuzz::require(made->start(error), "the compositor starts headless");
        return made;
    }();
    return *server;
}

// Left out: what starts programs, ends or reloads the session, reads files, or (outputs)
// changes the one compositor every later input runs on for good.
bool sent(const std::string& op) {
    static const std::set<std::string> not_sent = {
        "exec",          "output create", "output unplug",
        "exit",          "reload",        "vnc connect",
        "laser play",    "touch play",    "sensing calibrate",
        "obstacles load"};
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
    Server& server = compositor();
    const auto run = [&](const json& doc) {
        std::string out;
        uint32_t code = 0;
        return server.control->run_json(doc.dump(), out, code);
    };
    // Each input starts from two to four bubbles, none cut: what earlier inputs made is
    // cleared away, so that one input's cost does not grow with the ones before it.
    if (!server.cut_buffer().empty()) run({{"op", "paste"}, {"x", 400}, {"y", 300}});
    while (server.bubbles().size() > 4)
        bubbles::fuzz::require(
            run({{"op", "delete"}, {"ids", json::array({server.bubbles().back()->id()})}}),
            "a bubble can be deleted");
    while (server.bubbles().size() < 2)
        bubbles::fuzz::require(run({{"op", "light new"}, {"colour", 0xffffff}}),
                               "a light can be made");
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
        // What the operations scheduled (layout steps, saves, repaints) runs as it would.
        wl_event_loop_dispatch(server.loop, 0);
        wl_display_flush_clients(server.display);
        check_table(server);
    }
    return 0;
}
