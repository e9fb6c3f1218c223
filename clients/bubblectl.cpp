// bubblectl: the control client of bubbles. A thin layer over the control protocol: it
// sends one request, collects the JSON answer, and prints it (as it is with --json, or as
// a short table for people).
#include "bubbles-control-unstable-v1-client-protocol.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>
#include <wayland-client.h>

namespace {

struct Answer {
    std::string text;
    bool finished = false;
    bool failed = false;
    uint32_t code = 0;
};

void on_data(void* data, zbubbles_control_result_v1*, const char* chunk) {
    static_cast<Answer*>(data)->text += chunk;
}
void on_done(void* data, zbubbles_control_result_v1*) {
    static_cast<Answer*>(data)->finished = true;
}
void on_failed(void* data, zbubbles_control_result_v1*, uint32_t code, const char* message) {
    auto* a = static_cast<Answer*>(data);
    a->finished = a->failed = true;
    a->code = code;
    a->text = message;
}
const zbubbles_control_result_v1_listener result_listener = {on_data, on_done, on_failed};

struct Globals {
    zbubbles_control_v1* control = nullptr;
};

void on_global(void* data, wl_registry* registry, uint32_t name, const char* interface, uint32_t) {
    if (std::strcmp(interface, zbubbles_control_v1_interface.name) == 0)
        static_cast<Globals*>(data)->control = static_cast<zbubbles_control_v1*>(
            wl_registry_bind(registry, name, &zbubbles_control_v1_interface, 1));
}
void on_global_remove(void*, wl_registry*, uint32_t) {}
const wl_registry_listener registry_listener = {on_global, on_global_remove};

void usage(FILE* out) {
    std::fprintf(out,
                 "Usage: bubblectl [--json] COMMAND\n"
                 "  list                every bubble, back to front\n"
                 "  map ID X Y          the surface point under table point (X, Y) of bubble ID\n");
}

bool parse_double(const char* s, double& out) {
    char* end = nullptr;
    out = std::strtod(s, &end);
    return end && *end == '\0' && end != s;
}

void print_human(const std::string& command, const nlohmann::json& doc) {
    if (command == "list") {
        for (const auto& b : doc) {
            std::printf("%3u  %-10s %-20s %-30s at (%.0f, %.0f)\n", b["id"].get<unsigned>(),
                        b["kind"].get<std::string>().c_str(),
                        b["app_id"].get<std::string>().c_str(),
                        b["title"].get<std::string>().substr(0, 30).c_str(),
                        b["pose"]["x"].get<double>(), b["pose"]["y"].get<double>());
        }
    } else if (command == "map-surface") {
        if (doc.is_null())
            std::printf("outside the content\n");
        else
            std::printf("%s: table (%.2f, %.2f)\n", doc["region"].get<std::string>().c_str(),
                        doc["x"].get<double>(), doc["y"].get<double>());
    } else if (command == "map") {
        if (doc.is_null())
            std::printf("off the bubble\n");
        else
            std::printf("%s: surface (%.2f, %.2f)\n", doc["region"].get<std::string>().c_str(),
                        doc["x"].get<double>(), doc["y"].get<double>());
    }
}

} // namespace

int main(int argc, char** argv) {
    bool json_out = false;
    std::vector<std::string> args;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--json" || a == "-j")
            json_out = true;
        else if (a == "--help" || a == "-h") {
            usage(stdout);
            return 0;
        } else
            args.push_back(a);
    }
    if (args.empty()) {
        usage(stderr);
        return 2;
    }
    const std::string& command = args[0];
    const bool mapping = command == "map" || command == "map-surface";
    if (!(command == "list" && args.size() == 1) && !(mapping && args.size() == 4)) {
        std::fprintf(stderr, "bubblectl: unknown command or wrong arguments: %s\n",
                     command.c_str());
        usage(stderr);
        return 2;
    }
    unsigned long id = 0;
    double x = 0, y = 0;
    if (mapping) {
        char* end = nullptr;
        id = std::strtoul(args[1].c_str(), &end, 10);
        if (!end || *end || !parse_double(args[2].c_str(), x) ||
            !parse_double(args[3].c_str(), y)) {
            std::fprintf(stderr, "bubblectl: map wants a bubble id and two numbers\n");
            return 2;
        }
    }

    wl_display* display = wl_display_connect(nullptr);
    if (!display) {
        std::fprintf(
            stderr, "bubblectl: cannot connect to the Wayland display (is WAYLAND_DISPLAY set?)\n");
        return 1;
    }
    Globals globals;
    wl_registry* registry = wl_display_get_registry(display);
    wl_registry_add_listener(registry, &registry_listener, &globals);
    wl_display_roundtrip(display);
    if (!globals.control) {
        std::fprintf(stderr,
                     "bubblectl: this compositor does not offer the bubbles control protocol\n");
        return 1;
    }

    Answer answer;
    zbubbles_control_result_v1* result = nullptr;
    if (command == "list")
        result = zbubbles_control_v1_list(globals.control);
    else if (command == "map")
        result = zbubbles_control_v1_map_point(globals.control, static_cast<uint32_t>(id),
                                               wl_fixed_from_double(x), wl_fixed_from_double(y));
    else
        result =
            zbubbles_control_v1_map_surface_point(globals.control, static_cast<uint32_t>(id),
                                                  wl_fixed_from_double(x), wl_fixed_from_double(y));
    zbubbles_control_result_v1_add_listener(result, &result_listener, &answer);
    while (!answer.finished)
        if (wl_display_dispatch(display) < 0) {
            std::fprintf(stderr, "bubblectl: the compositor went away\n");
            return 1;
        }
    zbubbles_control_result_v1_destroy(result);
    zbubbles_control_v1_destroy(globals.control);
    wl_registry_destroy(registry);
    wl_display_disconnect(display);

    if (answer.failed) {
        std::fprintf(stderr, "bubblectl: %s\n", answer.text.c_str());
        return 1;
    }
    if (json_out) {
        std::printf("%s\n", answer.text.c_str());
        return 0;
    }
    const auto doc = nlohmann::json::parse(answer.text, nullptr, false);
    if (doc.is_discarded()) {
        std::fprintf(stderr, "bubblectl: the answer is not JSON\n");
        return 1;
    }
    print_human(command, doc);
    return 0;
}
