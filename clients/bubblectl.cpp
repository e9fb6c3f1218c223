// bubblectl: the control client of bubbles. A thin layer over the control protocol: it
// sends one request, collects the JSON answer, and prints it (as it is with --json, or as
// a short text for people).
#include "bubbles-control-unstable-v1-client-protocol.h"
#include "compositor/control/operation_schema.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <string>
#include <vector>
#include <wayland-client.h>

namespace {

using nlohmann::json;

struct Answer {
    std::string text;
    bool finished = false;
    bool failed = false;
    uint32_t code = 0;
};

const char* error_name(uint32_t code) {
    switch (code) {
    case ZBUBBLES_CONTROL_RESULT_V1_ERROR_UNKNOWN_BUBBLE:
        return "unknown_bubble";
    case ZBUBBLES_CONTROL_RESULT_V1_ERROR_INVALID_ARGUMENT:
        return "invalid_argument";
    case ZBUBBLES_CONTROL_RESULT_V1_ERROR_FAILED:
        return "failed";
    }
    return "unknown";
}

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

void on_global(void* data, wl_registry* registry, uint32_t name, const char* interface, uint32_t) {
    if (std::strcmp(interface, zbubbles_control_v1_interface.name) == 0)
        *static_cast<zbubbles_control_v1**>(data) = static_cast<zbubbles_control_v1*>(
            wl_registry_bind(registry, name, &zbubbles_control_v1_interface, 1));
}
void on_global_remove(void*, wl_registry*, uint32_t) {}
const wl_registry_listener registry_listener = {on_global, on_global_remove};

// The arguments of a query, already checked, or an operation's document.
struct Args {
    uint32_t id = 0;
    double x = 0, y = 0;
    uint32_t count = 1;
    std::string operation; // an operation's JSON document
};

using Request = std::function<zbubbles_control_result_v1*(zbubbles_control_v1*, const Args&)>;
using Printer = std::function<void(const json&)>;

// The protocol's own requests: the bubble operations are the schema's (operation_schema).
struct Query {
    const char* name;
    const char* synopsis;
    const char* summary;
    enum class Shape { none, point, optional_count } shape;
    Request request;
    Printer print;
};

void print_list(const json& doc) {
    for (const auto& b : doc)
        std::printf("%3u  %-9s %-24s %-30s at (%.0f, %.0f)\n", b["id"].get<unsigned>(),
                    b["kind"].get<std::string>().c_str(), b["app_id"].get<std::string>().c_str(),
                    b["title"].get<std::string>().substr(0, 30).c_str(),
                    b["pose"]["x"].get<double>(), b["pose"]["y"].get<double>());
}

void print_point(const json& doc, const char* frame, const char* off) {
    if (doc.is_null())
        std::printf("%s\n", off);
    else
        std::printf("%s: %s (%.2f, %.2f)\n", doc["region"].get<std::string>().c_str(), frame,
                    doc["x"].get<double>(), doc["y"].get<double>());
}

void print_stats(const json& doc) {
    std::printf("painter %s, %zu bubbles\n", doc["painter"].get<std::string>().c_str(),
                doc["bubbles"].get<size_t>());
    for (const auto& o : doc["outputs"])
        std::printf("%s %dx%d: %ld frames, %.2f ms (%.2f ms CPU) a frame\n",
                    o["name"].get<std::string>().c_str(), o["width"].get<int>(),
                    o["height"].get<int>(), o["frames"].get<long>(), o["mean_ms"].get<double>(),
                    o["mean_cpu_ms"].get<double>());
}

void print_bubble(const json& b) {
    std::printf("bubble %u: done\n", b["id"].get<unsigned>());
}

// "deleted 3 4", "cut 5": the ids the answer lists under its one key.
Printer print_ids(const char* key) {
    return [key](const json& b) {
        std::printf("%s", key);
        for (const auto& id : b[key]) std::printf(" %u", id.get<unsigned>());
        std::printf("\n");
    };
}

void print_pasted(const json& b) {
    std::printf("pasted");
    for (const auto& p : b["pasted"]) std::printf(" %u", p["id"].get<unsigned>());
    std::printf("\n");
}

void print_mesh(const json& b) {
    std::printf("bubble %u: a %dx%d grid, %d flipped triangles\n", b["bubble"].get<unsigned>(),
                b["width"].get<int>(), b["height"].get<int>(), b["flipped_triangles"].get<int>());
}

// The answer of a gesture: it has been played.
void print_gesture(const json& b) {
    std::printf("%s played\n", b["gesture"].get<std::string>().c_str());
}

// The answer of laser, touch and tablet play.
void print_playing(const json& b) {
    std::printf("playing %llu rows over %.0f ms\n", b["rows"].get<unsigned long long>(),
                b["ms"].get<double>());
}

void print_obstacles(const json& b) {
    if (b["obstacles"].get<bool>())
        std::printf("obstacles: a %dx%d mask over the table\n", b["width"].get<int>(),
                    b["height"].get<int>());
    else
        std::printf("no obstacles\n");
}

void print_sensing(const json& s) {
    if (!s.value("enabled", false)) {
        if (s.contains("problem"))
            std::printf("sensing off: %s\n", s["problem"].get<std::string>().c_str());
        else
            std::printf("sensing off (no sensing-camera in the configuration)\n");
        return;
    }
    std::printf("%s: %s, %llu frames, %.1f a second, scan %.2f ms, newest mask %.2f s old\n",
                s["source"].get<std::string>().c_str(),
                s["running"].get<bool>()
                    ? "running"
                    : ("not running: " + s["problem"].get<std::string>()).c_str(),
                s["frames"].get<unsigned long long>(), s["fps"].get<double>(),
                s["last_scan_ms"].get<double>(), s["last_mask_age"].get<double>());
    if (s.contains("laser_colours")) {
        const json& c = s["laser_colours"];
        const json &red = c["red"], &green = c["green"];
        const std::string state = c["calibration"].get<std::string>();
        std::printf("laser colours: red (%.2f, %.2f, %.2f), green (%.2f, %.2f, %.2f)%s%s\n",
                    red[0].get<double>(), red[1].get<double>(), red[2].get<double>(),
                    green[0].get<double>(), green[1].get<double>(), green[2].get<double>(),
                    state.empty() ? "" : "; ", state.c_str());
    }
}

void print_lasers(const json& s) {
    std::printf("lasers (%s seats): %llu events, %llu presses, latency median %.2f ms, 95th "
                "percentile %.2f ms over %llu frames%s\n",
                s["seats"].get<std::string>().c_str(), s["events"].get<unsigned long long>(),
                s["presses"].get<unsigned long long>(), s["latency_ms"]["median"].get<double>(),
                s["latency_ms"]["p95"].get<double>(),
                s["latency_ms"]["samples"].get<unsigned long long>(),
                s["playing"].get<bool>() ? ", playing a script" : "");
    for (const auto& l : s["lasers"])
        std::printf("  laser %d (%s track %d): %s at (%.1f, %.1f), button %s\n",
                    l["laser"].get<int>(), l["source"].get<std::string>().c_str(),
                    l["track"].get<int>(), l["present"].get<bool>() ? "on the table" : "gone",
                    l["x"].get<double>(), l["y"].get<double>(),
                    l["button"].get<bool>() ? "held" : "up");
}

void print_vnc(const json& b) {
    std::printf("bubble-vnc started for %s\n", b["vnc"].get<std::string>().c_str());
}

// An operation: its document is sent in chunks, then run.
zbubbles_control_result_v1* send_operation(zbubbles_control_v1* c, const Args& a) {
    // Well under a Wayland message; the document is ASCII JSON, so a cut never falls inside
    // a character.
    constexpr size_t chunk = 2000;
    for (size_t at = 0; at < a.operation.size(); at += chunk)
        zbubbles_control_v1_add_chunk(c, a.operation.substr(at, chunk).c_str());
    return zbubbles_control_v1_run(c);
}

const std::vector<Query>& queries() {
    static const std::vector<Query> table = {
        {"list", "list", "every bubble, back to front", Query::Shape::none,
         [](zbubbles_control_v1* c, const Args&) { return zbubbles_control_v1_list(c); },
         print_list},
        {"map", "map ID X Y", "the surface point under table point (X, Y) of bubble ID",
         Query::Shape::point,
         [](zbubbles_control_v1* c, const Args& a) {
             return zbubbles_control_v1_map_point(c, a.id, wl_fixed_from_double(a.x),
                                                  wl_fixed_from_double(a.y));
         },
         [](const json& d) { print_point(d, "surface", "off the bubble"); }},
        {"map-surface", "map-surface ID X Y",
         "the table point where surface point (X, Y) of bubble ID shows", Query::Shape::point,
         [](zbubbles_control_v1* c, const Args& a) {
             return zbubbles_control_v1_map_surface_point(c, a.id, wl_fixed_from_double(a.x),
                                                          wl_fixed_from_double(a.y));
         },
         [](const json& d) { print_point(d, "table", "outside the content"); }},
        {"unmap", "unmap ID X Y", "the same as map-surface", Query::Shape::point,
         [](zbubbles_control_v1* c, const Args& a) {
             return zbubbles_control_v1_map_surface_point(c, a.id, wl_fixed_from_double(a.x),
                                                          wl_fixed_from_double(a.y));
         },
         [](const json& d) { print_point(d, "table", "outside the content"); }},
        {"stats", "stats", "frame statistics of every output", Query::Shape::none,
         [](zbubbles_control_v1* c, const Args&) { return zbubbles_control_v1_stats(c); },
         print_stats},
        {"repaint", "repaint [N]", "repaint every output in full for N frames (1)",
         Query::Shape::optional_count,
         [](zbubbles_control_v1* c, const Args& a) {
             return zbubbles_control_v1_repaint(c, a.count);
         },
         [](const json&) {}},
    };
    return table;
}

// How an operation's answer is told to people (the bubble it acted on, by default).
Printer printer_of(const std::string& op) {
    static const std::map<std::string, Printer> printers = {
        {"obstacles load", print_obstacles},
        {"obstacles clear", print_obstacles},
        {"vnc connect", print_vnc},
        {"sensing calibrate",
         [](const json&) {
             std::printf("calibrating: the patterns are shown in turn; `bubblectl sensing "
                         "status` says when it is done\n");
         }},
        {"sensing status", print_sensing},
        {"interaction status",
         [](const json& s) {
             for (const auto& p : s["pointers"]) {
                 std::printf("%s: %s", p["pointer"].get<std::string>().c_str(),
                             p["mode"].get<std::string>().c_str());
                 if (p.contains("menu"))
                     std::printf(", menu %s at (%.0f, %.0f)",
                                 p["menu"]["shown"].get<bool>() ? "shown" : "pending",
                                 p["menu"]["x"].get<double>(), p["menu"]["y"].get<double>());
                 std::printf("\n");
             }
         }},
        {"laser status", print_lasers},
        {"laser play", print_playing},
        {"laser calibrate",
         [](const json& a) {
             std::printf("measuring %s: hold the laser on the table for a second; `bubblectl "
                         "sensing status` says when it is done\n",
                         a["calibrating"].get<std::string>().c_str());
         }},
        {"touch play", print_playing},
        {"tablet play", print_playing},
        {"gesture swipe", print_gesture},
        {"gesture pinch", print_gesture},
        {"gesture hold", print_gesture},
        {"mesh", print_mesh},
        {"delete", print_ids("deleted")},
        {"cut", print_ids("cut")},
        {"paste", print_pasted},
        {"menu",
         [](const json& d) {
             std::printf("menu at (%.0f, %.0f)\n", d["menu"][0].get<double>(),
                         d["menu"][1].get<double>());
         }},
        {"exec",
         [](const json& d) { std::printf("started %s\n", d["exec"].get<std::string>().c_str()); }},
        {"close",
         [](const json& d) {
             std::printf("asked bubble %u to close\n", d["closing"].get<uint32_t>());
         }},
        {"reload",
         [](const json& d) {
             std::printf("read %s\n", d["config"].get<std::string>().c_str());
             for (const auto& p : d["problems"])
                 std::printf("  %s (line skipped)\n", p.get<std::string>().c_str());
         }},
        {"exit", [](const json&) {}},
        {"output create",
         [](const json& d) { std::printf("%s\n", d["output"].get<std::string>().c_str()); }},
        {"output unplug", [](const json&) {}},
        {"output power", [](const json&) {}},
    };
    const auto it = printers.find(op);
    return it == printers.end() ? Printer(print_bubble) : it->second;
}

void usage_line(FILE* out, const char* synopsis, const char* summary) {
    if (std::strlen(synopsis) < 20)
        std::fprintf(out, "  %-20s%s\n", synopsis, summary);
    else
        std::fprintf(out, "  %s\n  %-20s%s\n", synopsis, "", summary);
}

void usage(FILE* out) {
    std::fprintf(out, "Usage: bubblectl [--json] COMMAND\n");
    for (const auto& q : queries()) usage_line(out, q.synopsis, q.summary);
    for (const auto& op : bubbles::operation_schema()) usage_line(out, op.synopsis, op.summary);
}

bool parse_double(const std::string& s, double& out) {
    char* end = nullptr;
    out = std::strtod(s.c_str(), &end);
    return end && *end == '\0' && end != s.c_str() && std::isfinite(out);
}

bool parse_uint(const std::string& s, unsigned long max, uint32_t& out) {
    char* end = nullptr;
    const unsigned long v = std::strtoul(s.c_str(), &end, 10);
    if (!end || *end || end == s.c_str() || v > max || s[0] == '-') return false;
    out = static_cast<uint32_t>(v);
    return true;
}

// The command's arguments, or a message saying what is wrong with them.
bool parse_args(const Query& c, const std::vector<std::string>& words, Args& a,
                std::string& error) {
    const size_t n = words.size() - 1;
    switch (c.shape) {
    case Query::Shape::none:
        if (n != 0) return error = std::string(c.name) + " takes no arguments", false;
        return true;
    case Query::Shape::point:
        if (n != 3 || !parse_uint(words[1], 0xffffffffUL, a.id) || !parse_double(words[2], a.x) ||
            !parse_double(words[3], a.y))
            return error = std::string(c.name) + " wants a bubble id and two numbers", false;
        return true;
    case Query::Shape::optional_count:
        if (n > 1 || (n == 1 && (!parse_uint(words[1], 100000, a.count) || a.count == 0)))
            return error = std::string(c.name) + " wants a number of frames from 1 to 100000",
                   false;
        return true;
    }
    return false;
}

} // namespace

int main(int argc, char** argv) {
    bool json_out = false, help = false;
    std::vector<std::string> words;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--json" || a == "-j") {
            json_out = true;
        } else if (a == "--help" || a == "-h") {
            help = true;
        } else {
            words.push_back(a);
        }
    }
    // Commands of two words ("light new"): the two become one.
    if (words.size() >= 2) {
        const std::string two = words[0] + " " + words[1];
        bool known = bubbles::find_operation_spec(two);
        for (const auto& q : queries()) known = known || two == q.name;
        if (known) {
            words[0] = two;
            words.erase(words.begin() + 1);
        }
    }
    if (help) {
        // bubblectl COMMAND --help: that command alone; otherwise every command.
        if (!words.empty()) {
            for (const auto& q : queries())
                if (words[0] == q.name) {
                    std::printf("Usage: bubblectl [--json] %s\n  %s\n", q.synopsis, q.summary);
                    return 0;
                }
            if (const auto* op = bubbles::find_operation_spec(words[0])) {
                std::printf("Usage: bubblectl [--json] %s\n  %s\n", op->synopsis, op->summary);
                return 0;
            }
        }
        usage(stdout);
        return 0;
    }
    if (words.empty()) {
        usage(stderr);
        return 1;
    }
    // focus ID DX DY slides the content; focus next|prev|ID moves the keyboard.
    if (words.size() == 2 && words[0] == "focus") words[0] = "keyboard-focus";
    const Query* query = nullptr;
    for (const auto& q : queries())
        if (words[0] == q.name) query = &q;
    const bubbles::OperationSpec* op = bubbles::find_operation_spec(words[0]);
    if (!query && !op) {
        std::fprintf(stderr, "bubblectl: unknown command '%s' (bubblectl --help lists them)\n",
                     words[0].c_str());
        return 1;
    }
    Args args;
    std::string error;
    bool parsed = false;
    if (query) {
        parsed = parse_args(*query, words, args, error);
    } else {
        json doc;
        parsed = bubbles::document_from_words(
            *op, std::vector<std::string>(words.begin() + 1, words.end()), doc, error);
        args.operation = doc.dump();
    }
    if (!parsed) {
        std::fprintf(stderr, "bubblectl: %s\n", error.c_str());
        return 1;
    }
    const Request request = query ? query->request : Request(send_operation);
    const Printer print = query ? query->print : printer_of(op->name);

    wl_display* display = wl_display_connect(nullptr);
    if (!display) {
        std::fprintf(
            stderr, "bubblectl: cannot connect to the Wayland display (is WAYLAND_DISPLAY set?)\n");
        return 1;
    }
    zbubbles_control_v1* control = nullptr;
    wl_registry* registry = wl_display_get_registry(display);
    wl_registry_add_listener(registry, &registry_listener, &control);
    wl_display_roundtrip(display);
    if (!control) {
        std::fprintf(stderr,
                     "bubblectl: this compositor does not offer the bubbles control protocol\n");
        return 1;
    }

    Answer answer;
    zbubbles_control_result_v1* result = request(control, args);
    zbubbles_control_result_v1_add_listener(result, &result_listener, &answer);
    while (!answer.finished)
        if (wl_display_dispatch(display) < 0) {
            std::fprintf(stderr, "bubblectl: the compositor went away\n");
            return 1;
        }
    zbubbles_control_result_v1_destroy(result);
    zbubbles_control_v1_destroy(control);
    wl_registry_destroy(registry);
    wl_display_disconnect(display);

    if (answer.failed) {
        std::fprintf(stderr, "bubblectl: %s\n", answer.text.c_str());
        // Scripts tell a call they got wrong from one the compositor could not carry out.
        if (json_out)
            std::printf(
                "%s\n",
                json{{"error", answer.text}, {"code", error_name(answer.code)}}.dump().c_str());
        return 1;
    }
    if (json_out) {
        std::printf("%s\n", answer.text.c_str());
        return 0;
    }
    const json doc = json::parse(answer.text, nullptr, false);
    if (doc.is_discarded()) {
        std::fprintf(stderr, "bubblectl: the answer is not JSON\n");
        return 1;
    }
    print(doc);
    return 0;
}
