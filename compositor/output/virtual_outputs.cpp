#include "virtual_outputs.hpp"

#include "compositor/output/output.hpp"
#include "compositor/server.hpp"

namespace bubbles {

namespace {

wlr_backend* headless_backend(wlr_backend* backend) {
    if (wlr_backend_is_headless(backend)) return backend;
    if (!wlr_backend_is_multi(backend)) return nullptr;
    wlr_backend* found = nullptr;
    wlr_multi_for_each_backend(
        backend,
        [](wlr_backend* b, void* data) {
            if (wlr_backend_is_headless(b)) *static_cast<wlr_backend**>(data) = b;
        },
        &found);
    return found;
}

} // namespace

std::optional<std::string> create_virtual_output(Server& server, std::string& name) {
    wlr_backend* headless = headless_backend(server.backend);
    if (!headless) {
        // A session on real screens has none yet: one joins the others, as in sway.
        if (!wlr_backend_is_multi(server.backend))
            return "this backend cannot be given a headless output";
        headless = wlr_headless_backend_create(server.display);
        if (!headless) return "no headless backend could be made";
        if (!wlr_multi_backend_add(server.backend, headless)) {
            wlr_backend_destroy(headless);
            return "the headless backend could not join the session's";
        }
        if (!wlr_backend_start(headless)) return "the headless backend does not start";
    }
    const size_t before = server.outputs.size();
    wlr_output* out =
        wlr_headless_add_output(headless, static_cast<unsigned>(server.config.headless_width),
                                static_cast<unsigned>(server.config.headless_height));
    // The backend announces it at once, and the server takes it (or says why not).
    if (!out || server.outputs.size() == before) return "the output does not start";
    name = out->name;
    return std::nullopt;
}

std::optional<std::string> unplug_virtual_output(Server& server, const std::string& name) {
    for (const auto& o : server.outputs) {
        if (name != o->wlr->name) continue;
        if (!wlr_output_is_headless(o->wlr))
            return "only an output of the compositor's own making (headless) can be unplugged";
        wlr_output_destroy(o->wlr);
        return std::nullopt;
    }
    return "there is no output '" + name + "'";
}

} // namespace bubbles
