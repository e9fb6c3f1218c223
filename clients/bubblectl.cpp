// bubblectl: the control client of bubbles. A thin layer over the control protocol: it
// sends one request, collects the JSON answer, and prints it (as it is with --json, or as
// a short text for people).
#include "bubbles-control-unstable-v1-client-protocol.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>
#include <wayland-client.h>

namespace {

using nlohmann::json;

struct Answer {
    std::string text;
    bool finished = false;
    bool failed = false;
};

void on_data(void* data, zbubbles_control_result_v1*, const char* chunk) {
    static_cast<Answer*>(data)->text += chunk;
}
void on_done(void* data, zbubbles_control_result_v1*) {
    static_cast<Answer*>(data)->finished = true;
}
void on_failed(void* data, zbubbles_control_result_v1*, uint32_t, const char* message) {
    auto* a = static_cast<Answer*>(data);
    a->finished = a->failed = true;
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

// The arguments of a command, already checked.
struct Args {
    uint32_t id = 0;
    double x = 0, y = 0;
    uint32_t count = 1;
    std::string operation; // an operation's JSON document
};

using Request = std::function<zbubbles_control_result_v1*(zbubbles_control_v1*, const Args&)>;
using Printer = std::function<void(const json&)>;

struct Command {
    const char* name;
    const char* synopsis;
    const char* summary;
    enum class Shape { none, point, optional_count, operation } shape;
    Request request;
    Printer print;
    // For operations: the positional arguments (name and kind: i an id, I ids to the end,
    // n a number, N an optional one, w a word, f a points file, P an optional path) and the
    // --named ones (numbers).
    std::vector<std::pair<const char*, char>> positional = {};
    std::vector<const char*> named = {};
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

// An operation: arguments become a JSON document sent in chunks, then run.
Command operation(const char* name, const char* synopsis, const char* summary,
                  std::vector<std::pair<const char*, char>> positional,
                  std::vector<const char*> named = {}, Printer print = print_bubble) {
    return {name,
            synopsis,
            summary,
            Command::Shape::operation,
            [](zbubbles_control_v1* c, const Args& a) {
                // Well under a Wayland message; the document is ASCII JSON, so a cut never
                // falls inside a character.
                constexpr size_t chunk = 2000;
                for (size_t at = 0; at < a.operation.size(); at += chunk)
                    zbubbles_control_v1_add_chunk(c, a.operation.substr(at, chunk).c_str());
                return zbubbles_control_v1_run(c);
            },
            std::move(print),
            std::move(positional),
            std::move(named)};
}

const std::vector<Command>& commands() {
    static const std::vector<Command> table = {
        {"list", "list", "every bubble, back to front", Command::Shape::none,
         [](zbubbles_control_v1* c, const Args&) { return zbubbles_control_v1_list(c); },
         print_list},
        {"map", "map ID X Y", "the surface point under table point (X, Y) of bubble ID",
         Command::Shape::point,
         [](zbubbles_control_v1* c, const Args& a) {
             return zbubbles_control_v1_map_point(c, a.id, wl_fixed_from_double(a.x),
                                                  wl_fixed_from_double(a.y));
         },
         [](const json& d) { print_point(d, "surface", "off the bubble"); }},
        {"map-surface", "map-surface ID X Y",
         "the table point where surface point (X, Y) of bubble ID shows", Command::Shape::point,
         [](zbubbles_control_v1* c, const Args& a) {
             return zbubbles_control_v1_map_surface_point(c, a.id, wl_fixed_from_double(a.x),
                                                          wl_fixed_from_double(a.y));
         },
         [](const json& d) { print_point(d, "table", "outside the content"); }},
        {"unmap", "unmap ID X Y", "the same as map-surface", Command::Shape::point,
         [](zbubbles_control_v1* c, const Args& a) {
             return zbubbles_control_v1_map_surface_point(c, a.id, wl_fixed_from_double(a.x),
                                                          wl_fixed_from_double(a.y));
         },
         [](const json& d) { print_point(d, "table", "outside the content"); }},
        {"stats", "stats", "frame statistics of every output", Command::Shape::none,
         [](zbubbles_control_v1* c, const Args&) { return zbubbles_control_v1_stats(c); },
         print_stats},
        {"repaint", "repaint [N]", "repaint every output in full for N frames (1)",
         Command::Shape::optional_count,
         [](zbubbles_control_v1* c, const Args& a) {
             return zbubbles_control_v1_repaint(c, a.count);
         },
         [](const json&) {}},
        operation("edit", "edit ID X0 Y0 X1 Y1",
                  "one freeform drag of S from (X0, Y0) to (X1, Y1), table coordinates",
                  {{"id", 'i'}, {"x0", 'n'}, {"y0", 'n'}, {"x1", 'n'}, {"y1", 'n'}}),
        operation("shape", "shape ID FILE.json",
                  "a new focus shape: [[x, y], ...] in content coordinates",
                  {{"id", 'i'}, {"points", 'f'}}),
        operation("align", "align ID [--dx N] [--dy N] [--zoom N] [--angle DEG]",
                  "rectangle alignment: R moved, zoomed and turned around S", {{"id", 'i'}},
                  {"dx", "dy", "zoom", "angle"}),
        operation("focus", "focus ID DX DY", "focus change: the content slides under S by (DX, DY)",
                  {{"id", 'i'}, {"dx", 'n'}, {"dy", 'n'}}),
        operation("vdelta", "vdelta ID V", "V_delta of the potential mode (equation 3)",
                  {{"id", 'i'}, {"value", 'n'}}),
        operation("ddelta", "ddelta ID D", "D_delta of the distance mode (equation 4)",
                  {{"id", 'i'}, {"value", 'n'}}),
        operation("mode", "mode ID potential|distance|convex", "how the context is compressed",
                  {{"id", 'i'}, {"mode", 'w'}}),
        operation("move", "move ID X Y", "the centre of S to table point (X, Y)",
                  {{"id", 'i'}, {"x", 'n'}, {"y", 'n'}}),
        operation("rotate", "rotate ID DEG", "turn the bubble around the centre of S",
                  {{"id", 'i'}, {"degrees", 'n'}}),
        operation("scale", "scale ID F", "scale the bubble around the centre of S",
                  {{"id", 'i'}, {"factor", 'n'}}),
        operation("aspect", "aspect ID RATIO",
                  "a window of that width / height (the same area): the bubble follows",
                  {{"id", 'i'}, {"ratio", 'n'}}),
        operation("push", "push ID VX VY",
                  "hand the bubble a velocity of (VX, VY) table pixels a second",
                  {{"id", 'i'}, {"vx", 'n'}, {"vy", 'n'}}),
        operation("group", "group ID ID...", "bind bubbles together with elastic bonds",
                  {{"ids", 'I'}}),
        operation("ungroup", "ungroup ID", "free the bubble from its group", {{"id", 'i'}}),
        operation("pin", "pin ID on|off", "keep the bubble where it is, or let it move again",
                  {{"id", 'i'}, {"state", 'w'}}),
        operation("obstacles", "obstacles load FILE.png | obstacles clear",
                  "where bubbles may not be: an image over the whole table, white on obstacles",
                  {{"action", 'w'}, {"path", 'P'}}, {}, print_obstacles),
        operation("light new", "light new [X Y] [--colour RRGGBB-as-number] [--intensity I]",
                  "a bubble of light (white and full by default), its S centred at (X, Y)",
                  {{"x", 'N'}, {"y", 'N'}}, {"colour", "intensity"}),
        operation("light set", "light set ID [--colour RRGGBB-as-number] [--intensity I]",
                  "another colour or intensity (0 to 1) for the light bubble ID shows",
                  {{"id", 'i'}}, {"colour", "intensity"}),
        operation("vnc connect", "vnc connect HOST[:PORT] [PASSWORD-FILE]",
                  "a remote desktop in a bubble of its own (bubble-vnc), the password read from "
                  "the file if the server wants one",
                  {{"address", 'w'}, {"password_file", 'P'}}, {}, print_vnc),
        operation("sensing calibrate", "sensing calibrate FILE",
                  "show the Gray-code patterns, decode the camera's pictures into FILE and use it",
                  {{"path", 'P'}}, {},
                  [](const json&) {
                      std::printf("calibrating: the patterns are shown in turn; `bubblectl "
                                  "sensing status` says when it is done\n");
                  }),
        operation("sensing status", "sensing status",
                  "the camera, its frame rate and the age of the newest obstacle mask", {}, {},
                  print_sensing),
        operation("interaction status", "interaction status",
                  "every pointer's interaction mode, and its pie menu when one is open", {}, {},
                  [](const json& s) {
                      for (const auto& p : s["pointers"]) {
                          std::printf("%s: %s", p["pointer"].get<std::string>().c_str(),
                                      p["mode"].get<std::string>().c_str());
                          if (p.contains("menu"))
                              std::printf(", menu %s at (%.0f, %.0f)",
                                          p["menu"]["shown"].get<bool>() ? "shown" : "pending",
                                          p["menu"]["x"].get<double>(),
                                          p["menu"]["y"].get<double>());
                          std::printf("\n");
                      }
                  }),
        operation("laser status", "laser status",
                  "every laser pointer: where it points, its button, and the latency from a "
                  "camera frame to its pointer event",
                  {}, {}, print_lasers),
        operation("laser play", "laser play FILE.csv",
                  "inject a scripted laser path (rows t_ms,laser,x,y,button) through the lasers' "
                  "pointer devices, the camera bypassed",
                  {{"path", 'P'}}, {}, print_playing),
        operation("laser calibrate", "laser calibrate red|green",
                  "measure what the laser the camera sees (held on the table for a second) "
                  "looks like as that colour, and keep it",
                  {{"colour", 'w'}}, {},
                  [](const json& a) {
                      std::printf("measuring %s: hold the laser on the table for a second; "
                                  "`bubblectl sensing status` says when it is done\n",
                                  a["calibrating"].get<std::string>().c_str());
                  }),
        operation("touch play", "touch play FILE.csv",
                  "inject scripted touch points (rows t_ms,touch,x,y,down, table coordinates) "
                  "through a touch screen of the compositor's making",
                  {{"path", 'P'}}, {}, print_playing),
        operation("tablet play", "tablet play FILE.csv",
                  "move a scripted pen (rows t_ms,x,y,near,tip,pressure, table coordinates) "
                  "over a drawing tablet of the compositor's making",
                  {{"path", 'P'}}, {}, print_playing),
        operation("gesture swipe", "gesture swipe FINGERS DX DY",
                  "a swipe on a touchpad of the compositor's making, to the window under the "
                  "pointer",
                  {{"fingers", 'n'}, {"dx", 'n'}, {"dy", 'n'}}, {}, print_gesture),
        operation("gesture pinch", "gesture pinch FINGERS SCALE [DEGREES]",
                  "a pinch to SCALE, turning by DEGREES, on that touchpad",
                  {{"fingers", 'n'}, {"scale", 'n'}, {"degrees", 'N'}}, {}, print_gesture),
        operation("gesture hold", "gesture hold FINGERS", "fingers resting on that touchpad",
                  {{"fingers", 'n'}}, {}, print_gesture),
        operation("raise", "raise ID", "to the front", {{"id", 'i'}}),
        operation("lower", "lower ID", "to the back", {{"id", 'i'}}),
        operation("mesh", "mesh ID",
                  "the warping grid: each vertex's content point and table point", {{"id", 'i'}},
                  {}, print_mesh),
        operation("clone", "clone ID [X Y]",
                  "a second bubble of the same content, its S centred at (X, Y)",
                  {{"id", 'i'}, {"x", 'N'}, {"y", 'N'}}),
        operation("delete", "delete ID...",
                  "delete bubbles (a client's last bubble asks it to close)", {{"ids", 'I'}}, {},
                  print_ids("deleted")),
        operation("cut", "cut ID...",
                  "take bubbles off the table into the cut buffer, their clients hidden",
                  {{"ids", 'I'}}, {}, print_ids("cut")),
        operation("paste", "paste [X Y]",
                  "the cut bubbles back on the table, the first one's S centred at (X, Y)",
                  {{"x", 'N'}, {"y", 'N'}}, {}, print_pasted),
        operation("instantiate", "instantiate FILE.json",
                  "a bubble from a closed curve traced on the table: [[x, y], ...], showing an "
                  "unassigned content, or a light",
                  {{"points", 'f'}}),
        operation("cycle", "cycle ID", "the bubble shows the next content on the table",
                  {{"id", 'i'}}),
        operation("swap", "swap ID ID", "two bubbles exchange their contents", {{"ids", 'I'}}),
        operation("undo", "undo ID", "undo the bubble's last operation", {{"id", 'i'}}),
        operation("annotate", "annotate ID FILE.json [--width W] [--colour RRGGBB-as-number]",
                  "a stroke drawn on the bubble: [[x, y], ...] in table coordinates",
                  {{"id", 'i'}, {"points", 'f'}}, {"width", "colour"}),
        operation("clear-annotations", "clear-annotations ID",
                  "remove the strokes of the bubble's content", {{"id", 'i'}}),
        operation("plain", "plain ID",
                  "the bubble as its whole window, unwarped, on top; again to warp it back",
                  {{"id", 'i'}}),
        operation("fullscreen", "fullscreen ID on|off",
                  "the window over its whole output, unwarped (as its own request does)",
                  {{"id", 'i'}, {"state", 'w'}}),
        operation("maximize", "maximize ID on|off",
                  "the window over the table less the panels, unwarped",
                  {{"id", 'i'}, {"state", 'w'}}),
        operation("exec", "exec COMMAND...", "start a program in the session (through /bin/sh)",
                  {{"command", 'R'}}, {},
                  [](const json& d) {
                      std::printf("started %s\n", d["exec"].get<std::string>().c_str());
                  }),
        operation("keyboard-focus", "focus next|prev|ID",
                  "the keyboard to the next or previous bubble, or to bubble ID (it comes to "
                  "the front)",
                  {{"target", 'w'}}),
        operation("close", "close [ID]", "ask the window of bubble ID (the focused one) to close",
                  {{"id", 'j'}}, {},
                  [](const json& d) {
                      std::printf("asked bubble %u to close\n", d["closing"].get<uint32_t>());
                  }),
        operation("reload", "reload", "read the configuration again (as SIGHUP does)", {}, {},
                  [](const json& d) {
                      std::printf("read %s\n", d["config"].get<std::string>().c_str());
                      for (const auto& p : d["problems"])
                          std::printf("  %s (line skipped)\n", p.get<std::string>().c_str());
                  }),
        operation("exit", "exit", "end the session", {}, {}, [](const json&) {}),
        operation(
            "output create", "output create",
            "a headless output of the configured size beside the others (sway's "
            "create_output)",
            {}, {},
            [](const json& d) { std::printf("%s\n", d["output"].get<std::string>().c_str()); }),
        operation("output unplug", "output unplug NAME",
                  "take a headless output away as if it were unplugged: its panels close, its "
                  "bubbles come to the other outputs",
                  {{"name", 'w'}}, {}, [](const json&) {}),
        operation("output power", "output power NAME|* on|off",
                  "blank an output or light it again (DPMS), keeping its panels and bubbles",
                  {{"name", 'w'}, {"state", 'w'}}, {}, [](const json&) {}),
    };
    return table;
}

void usage(FILE* out) {
    std::fprintf(out, "Usage: bubblectl [--json] COMMAND\n");
    for (const auto& c : commands()) {
        if (std::strlen(c.synopsis) < 20)
            std::fprintf(out, "  %-20s%s\n", c.synopsis, c.summary);
        else
            std::fprintf(out, "  %s\n  %-20s%s\n", c.synopsis, "", c.summary);
    }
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
bool parse_args(const Command& c, const std::vector<std::string>& words, Args& a,
                std::string& error) {
    const size_t n = words.size() - 1;
    switch (c.shape) {
    case Command::Shape::none:
        if (n != 0) return error = std::string(c.name) + " takes no arguments", false;
        return true;
    case Command::Shape::point:
        if (n != 3 || !parse_uint(words[1], 0xffffffffUL, a.id) || !parse_double(words[2], a.x) ||
            !parse_double(words[3], a.y))
            return error = std::string(c.name) + " wants a bubble id and two numbers", false;
        return true;
    case Command::Shape::operation: {
        json doc = {{"op", c.name}};
        size_t next = 1;
        for (const auto& [key, kind] : c.positional) {
            // Optional from here on; --named options may follow instead.
            if ((kind == 'N' || kind == 'P' || kind == 'j') &&
                (next >= words.size() || words[next].rfind("--", 0) == 0))
                break;
            if (next >= words.size())
                return error = std::string("usage: bubblectl ") + c.synopsis, false;
            if (kind == 'I') { // one or more ids, to the end
                json ids = json::array();
                for (; next < words.size(); ++next) {
                    uint32_t id = 0;
                    if (!parse_uint(words[next], 0xffffffffUL, id))
                        return error = "'" + words[next] + "' is not a bubble id", false;
                    ids.push_back(id);
                }
                doc[key] = ids;
                break;
            }
            if (kind == 'R') { // the rest of the words, as one command line
                std::string rest;
                for (; next < words.size(); ++next) rest += (rest.empty() ? "" : " ") + words[next];
                doc[key] = rest;
                break;
            }
            const std::string& w = words[next++];
            if (kind == 'i' || kind == 'j') {
                uint32_t id = 0;
                if (!parse_uint(w, 0xffffffffUL, id))
                    return error = "'" + w + "' is not a bubble id", false;
                doc[key] = id;
            } else if (kind == 'n' || kind == 'N') {
                double v = 0;
                if (!parse_double(w, v)) return error = "'" + w + "' is not a number", false;
                doc[key] = v;
            } else if (kind == 'w') {
                doc[key] = w;
            } else if (kind == 'P') {
                // The compositor reads the file from its own working directory.
                std::error_code ec;
                const auto path = std::filesystem::absolute(w, ec);
                if (ec) return error = "'" + w + "' is not a path", false;
                doc[key] = path.string();
            } else {
                std::ifstream in(w);
                if (!in) return error = "cannot read " + w, false;
                const json file = json::parse(in, nullptr, false);
                if (file.is_discarded()) return error = w + " is not JSON", false;
                const json& points =
                    file.is_object() && file.contains("points") ? file["points"] : file;
                // The compositor refuses it too; refusing it here spares sending megabytes.
                if (points.is_array() && points.size() > 10000) {
                    return error = "a shape has at most 10000 points, not " +
                                   std::to_string(points.size()),
                           false;
                }
                doc[key] = points;
            }
        }
        while (next < words.size()) {
            const std::string& w = words[next];
            bool known = false;
            for (const char* option : c.named)
                if (w == std::string("--") + option) known = true;
            double v = 0;
            if (!known || next + 1 >= words.size() || !parse_double(words[next + 1], v))
                return error = std::string("usage: bubblectl ") + c.synopsis, false;
            doc[w.substr(2)] = v;
            next += 2;
        }
        a.operation = doc.dump();
        return true;
    }
    case Command::Shape::optional_count:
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
    if (words.size() >= 2)
        for (const auto& c : commands())
            if (c.name == words[0] + " " + words[1]) {
                words[0] = c.name;
                words.erase(words.begin() + 1);
                break;
            }
    if (help) {
        // bubblectl COMMAND --help: that command alone; otherwise every command.
        for (const auto& c : commands())
            if (!words.empty() && words[0] == c.name) {
                std::printf("Usage: bubblectl [--json] %s\n  %s\n", c.synopsis, c.summary);
                return 0;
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
    const Command* command = nullptr;
    for (const auto& c : commands())
        if (words[0] == c.name) command = &c;
    if (!command) {
        std::fprintf(stderr, "bubblectl: unknown command '%s' (bubblectl --help lists them)\n",
                     words[0].c_str());
        return 1;
    }
    Args args;
    std::string error;
    if (!parse_args(*command, words, args, error)) {
        std::fprintf(stderr, "bubblectl: %s\n", error.c_str());
        return 1;
    }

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
    zbubbles_control_result_v1* result = command->request(control, args);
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
    command->print(doc);
    return 0;
}
