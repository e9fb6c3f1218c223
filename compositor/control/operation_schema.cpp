#include "operation_schema.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace bubbles {

namespace {

using nlohmann::json;
using K = ArgKind;
using T = BindTarget;

const std::vector<OperationSpec>& table() {
    static const std::vector<OperationSpec> ops = {
        {"edit",
         "edit ID X0 Y0 X1 Y1",
         "one freeform drag of S from (X0, Y0) to (X1, Y1), table coordinates",
         {{"id", K::id},
          {"x0", K::number},
          {"y0", K::number},
          {"x1", K::number},
          {"y1", K::number}}},
        {"shape",
         "shape ID FILE.json",
         "a new focus shape: [[x, y], ...] in content coordinates",
         {{"id", K::id}, {"points", K::points_file}}},
        {"align",
         "align ID [--dx N] [--dy N] [--zoom N] [--angle DEG]",
         "rectangle alignment: R moved, zoomed and turned around S",
         {{"id", K::id}},
         {"dx", "dy", "zoom", "angle"},
         T::focused_bubble},
        {"focus",
         "focus ID DX DY",
         "focus change: the content slides under S by (DX, DY)",
         {{"id", K::id}, {"dx", K::number}, {"dy", K::number}},
         {},
         T::focused_bubble},
        {"vdelta",
         "vdelta ID V",
         "V_delta of the potential mode (equation 3)",
         {{"id", K::id}, {"value", K::number}},
         {},
         T::focused_bubble},
        {"ddelta",
         "ddelta ID D",
         "D_delta of the distance mode (equation 4)",
         {{"id", K::id}, {"value", K::number}},
         {},
         T::focused_bubble},
        {"mode",
         "mode ID potential|distance|convex",
         "how the context is compressed",
         {{"id", K::id}, {"mode", K::word, "potential|distance|convex"}},
         {},
         T::focused_bubble},
        {"move",
         "move ID X Y",
         "the centre of S to table point (X, Y)",
         {{"id", K::id}, {"x", K::number}, {"y", K::number}},
         {},
         T::focused_bubble},
        {"rotate",
         "rotate ID DEG",
         "turn the bubble around the centre of S",
         {{"id", K::id}, {"degrees", K::number}},
         {},
         T::focused_bubble},
        {"scale",
         "scale ID F",
         "scale the bubble around the centre of S",
         {{"id", K::id}, {"factor", K::number}},
         {},
         T::focused_bubble},
        {"aspect",
         "aspect ID RATIO",
         "a window of that width / height (the same area): the bubble follows",
         {{"id", K::id}, {"ratio", K::number}},
         {},
         T::focused_bubble},
        {"push",
         "push ID VX VY",
         "hand the bubble a velocity of (VX, VY) table pixels a second",
         {{"id", K::id}, {"vx", K::number}, {"vy", K::number}},
         {},
         T::focused_bubble},
        {"group", "group ID ID...", "bind bubbles together with elastic bonds", {{"ids", K::ids}}},
        {"ungroup",
         "ungroup ID",
         "free the bubble from its group",
         {{"id", K::id}},
         {},
         T::focused_bubble},
        {"pin",
         "pin ID on|off",
         "keep the bubble where it is, or let it move again",
         {{"id", K::id}, {"state", K::word, "on|off"}},
         {},
         T::focused_bubble},
        {"obstacles load",
         "obstacles load FILE.png",
         "where bubbles may not be: an image over the whole table, white on obstacles",
         {{"path", K::path}}},
        {"obstacles clear", "obstacles clear", "no obstacles on the table any more", {}},
        {"light new",
         "light new [X Y] [--colour RRGGBB-as-number] [--intensity I]",
         "a bubble of light (white and full by default), its S centred at (X, Y)",
         {{"x", K::optional_number}, {"y", K::optional_number}},
         {"colour", "intensity"}},
        {"light set",
         "light set ID [--colour RRGGBB-as-number] [--intensity I]",
         "another colour or intensity (0 to 1) for the light bubble ID shows",
         {{"id", K::id}},
         {"colour", "intensity"}},
        {"vnc connect",
         "vnc connect HOST[:PORT] [PASSWORD-FILE]",
         "a remote desktop in a bubble of its own (bubble-vnc), the password read from the file "
         "if the server wants one",
         {{"address", K::word}, {"password_file", K::optional_path}}},
        {"sensing calibrate",
         "sensing calibrate FILE",
         "show the Gray-code patterns, decode the camera's pictures into FILE and use it",
         {{"path", K::optional_path}}},
        {"sensing status",
         "sensing status",
         "the camera, its frame rate and the age of the newest obstacle mask",
         {}},
        {"interaction status",
         "interaction status",
         "every pointer's interaction mode, and its pie menu when one is open",
         {}},
        {"laser status",
         "laser status",
         "every laser pointer: where it points, its button, and the latency from a camera frame "
         "to its pointer event",
         {}},
        {"laser play",
         "laser play FILE.csv",
         "inject a scripted laser path (rows t_ms,laser,x,y,button) through the lasers' pointer "
         "devices, the camera bypassed",
         {{"path", K::path}}},
        {"laser calibrate",
         "laser calibrate red|green",
         "measure what the laser the camera sees (held on the table for a second) looks like as "
         "that colour, and keep it",
         {{"colour", K::word, "red|green"}}},
        {"touch play",
         "touch play FILE.csv",
         "inject scripted touch points (rows t_ms,touch,x,y,down, table coordinates) through a "
         "touch screen of the compositor's making",
         {{"path", K::path}}},
        {"tablet play",
         "tablet play FILE.csv",
         "move a scripted pen (rows t_ms,x,y,near,tip,pressure, table coordinates) over a "
         "drawing tablet of the compositor's making",
         {{"path", K::path}}},
        {"gesture swipe",
         "gesture swipe FINGERS DX DY",
         "a swipe on a touchpad of the compositor's making, to the window under the pointer",
         {{"fingers", K::number}, {"dx", K::number}, {"dy", K::number}}},
        {"gesture pinch",
         "gesture pinch FINGERS SCALE [DEGREES]",
         "a pinch to SCALE, turning by DEGREES, on that touchpad",
         {{"fingers", K::number}, {"scale", K::number}, {"degrees", K::optional_number}}},
        {"gesture hold",
         "gesture hold FINGERS",
         "fingers resting on that touchpad",
         {{"fingers", K::number}}},
        {"raise", "raise ID", "to the front", {{"id", K::id}}, {}, T::focused_bubble},
        {"lower", "lower ID", "to the back", {{"id", K::id}}, {}, T::focused_bubble},
        {"mesh",
         "mesh ID",
         "the warping grid: each vertex's content point and table point",
         {{"id", K::id}}},
        {"clone",
         "clone ID [X Y]",
         "a second bubble of the same content, its S centred at (X, Y)",
         {{"id", K::id}, {"x", K::optional_number}, {"y", K::optional_number}},
         {},
         T::focused_bubble},
        {"delete",
         "delete ID...",
         "delete bubbles (a client's last bubble asks it to close)",
         {{"ids", K::ids}},
         {},
         T::focused_bubbles},
        {"cut",
         "cut ID...",
         "take bubbles off the table into the cut buffer, their clients hidden",
         {{"ids", K::ids}},
         {},
         T::focused_bubbles},
        {"paste",
         "paste [X Y]",
         "the cut bubbles back on the table, the first one's S centred at (X, Y)",
         {{"x", K::optional_number}, {"y", K::optional_number}},
         {},
         T::pointer},
        {"instantiate",
         "instantiate FILE.json",
         "a bubble from a closed curve traced on the table: [[x, y], ...], showing an unassigned "
         "content, or a light",
         {{"points", K::points_file}}},
        {"cycle",
         "cycle ID",
         "the bubble shows the next content on the table",
         {{"id", K::id}},
         {},
         T::focused_bubble},
        {"swap", "swap ID ID", "two bubbles exchange their contents", {{"ids", K::ids}}},
        {"undo",
         "undo ID",
         "undo the bubble's last operation",
         {{"id", K::id}},
         {},
         T::focused_bubble},
        {"annotate",
         "annotate ID FILE.json [--width W] [--colour RRGGBB-as-number]",
         "a stroke drawn on the bubble: [[x, y], ...] in table coordinates",
         {{"id", K::id}, {"points", K::points_file}},
         {"width", "colour"}},
        {"clear-annotations",
         "clear-annotations ID",
         "remove the strokes of the bubble's content",
         {{"id", K::id}},
         {},
         T::focused_bubble},
        {"plain",
         "plain ID",
         "the bubble as its whole window, unwarped, on top; again to warp it back",
         {{"id", K::id}},
         {},
         T::focused_bubble},
        {"fullscreen",
         "fullscreen ID on|off",
         "the window over its whole output, unwarped (as its own request does)",
         {{"id", K::id}, {"state", K::word, "on|off"}},
         {},
         T::focused_bubble},
        {"maximize",
         "maximize ID on|off",
         "the window over the table less the panels, unwarped",
         {{"id", K::id}, {"state", K::word, "on|off"}},
         {},
         T::focused_bubble},
        {"menu",
         "menu [X Y]",
         "the pie menu at table point (X, Y), or at the pointer",
         {{"x", K::optional_number}, {"y", K::optional_number}},
         {},
         T::pointer},
        {"exec",
         "exec COMMAND...",
         "start a program in the session (through /bin/sh)",
         {{"command", K::rest}},
         {},
         T::session},
        {"keyboard-focus",
         "focus next|prev|ID",
         "the keyboard to the next or previous bubble, or to bubble ID (it comes to the front)",
         {{"target", K::word}},
         {},
         T::session},
        {"close",
         "close [ID]",
         "ask the window of bubble ID (the focused one) to close",
         {{"id", K::optional_id}},
         {},
         T::session},
        {"reload", "reload", "read the configuration again (as SIGHUP does)", {}, {}, T::session},
        {"exit", "exit", "end the session", {}, {}, T::session},
        {"output create",
         "output create",
         "a headless output of the configured size beside the others (sway's create_output)",
         {}},
        {"output unplug",
         "output unplug NAME",
         "take a headless output away as if it were unplugged: its panels close, its bubbles "
         "come to the other outputs",
         {{"name", K::word}}},
        {"output power",
         "output power NAME|* on|off",
         "blank an output or light it again (DPMS), keeping its panels and bubbles",
         {{"name", K::word}, {"state", K::word, "on|off"}}},
    };
    return ops;
}

bool parse_number(const std::string& s, double& out) {
    char* end = nullptr;
    out = std::strtod(s.c_str(), &end);
    return end && *end == '\0' && end != s.c_str() && std::isfinite(out);
}

bool parse_id(const std::string& s, uint32_t& out) {
    char* end = nullptr;
    const unsigned long v = std::strtoul(s.c_str(), &end, 10);
    if (!end || *end || end == s.c_str() || v > 0xffffffffUL || s[0] == '-') return false;
    out = static_cast<uint32_t>(v);
    return true;
}

bool is_id_kind(ArgKind kind) {
    return kind == K::id || kind == K::optional_id;
}

} // namespace

bool is_optional(ArgKind kind) {
    return kind == K::optional_id || kind == K::optional_number || kind == K::optional_path;
}

bool is_choice(const char* choices, const std::string& word) {
    if (!choices) return true;
    const std::string_view all(choices);
    for (size_t at = 0; at <= all.size();) {
        const size_t bar = std::min(all.find('|', at), all.size());
        if (all.substr(at, bar - at) == word) return true;
        at = bar + 1;
    }
    return false;
}

namespace {

// "a|b|c" as people say it: "a, b or c".
std::string spoken(const char* choices) {
    std::string out = choices;
    const size_t last = out.rfind('|');
    if (last != std::string::npos) out.replace(last, 1, " or ");
    for (size_t at; (at = out.find('|')) != std::string::npos;) out.replace(at, 1, ", ");
    return out;
}

std::string choice_error(const OperationSpec& op, const OperationArg& a, const std::string& word) {
    // Appended piece by piece: GCC 12 sees an overlap in the chain of + that is not there.
    std::string out = "'";
    out.append(op.name).append("' wants ").append(spoken(a.choices));
    out.append(", not '").append(word).append("'");
    return out;
}

} // namespace

std::string check_choices(const OperationSpec& op, const json& doc) {
    for (const auto& a : op.positional) {
        if (a.kind != K::word || !a.choices) continue;
        const auto it = doc.find(a.key);
        if (it == doc.end() || !it->is_string()) continue; // the handler says what is missing
        if (!is_choice(a.choices, it->get<std::string>()))
            return choice_error(op, a, it->get<std::string>());
    }
    return {};
}

bool OperationSpec::takes(std::string_view key) const {
    for (const auto& a : positional)
        if (key == a.key) return true;
    for (const char* n : named)
        if (key == n) return true;
    return false;
}

std::vector<OperationArg> OperationSpec::binding_args() const {
    std::vector<OperationArg> out;
    for (const auto& a : positional) {
        const std::string_view key = a.key;
        if (bind == T::focused_bubble && is_id_kind(a.kind) && key == "id") continue;
        if (bind == T::focused_bubbles && a.kind == K::ids) continue;
        if (bind == T::pointer && (key == "x" || key == "y")) continue;
        out.push_back(a);
    }
    for (const char* n : named) out.push_back({n, K::optional_number});
    return out;
}

size_t OperationSpec::required_binding_args() const {
    size_t n = 0;
    for (const auto& a : binding_args())
        if (!is_optional(a.kind)) ++n;
    return n;
}

const std::vector<OperationSpec>& operation_schema() {
    return table();
}

const OperationSpec* find_operation_spec(std::string_view name) {
    for (const auto& op : table())
        if (name == op.name) return &op;
    return nullptr;
}

bool document_from_words(const OperationSpec& op, const std::vector<std::string>& words, json& doc,
                         std::string& error) {
    const auto usage = [&] {
        error = std::string("usage: bubblectl ") + op.synopsis;
        return false;
    };
    doc = {{"op", op.name}};
    size_t next = 0;
    for (const auto& [key, kind, choices] : op.positional) {
        // Optional from here on; --named options may follow instead.
        if (is_optional(kind) && (next >= words.size() || words[next].rfind("--", 0) == 0)) break;
        if (next >= words.size()) return usage();
        if (kind == K::ids) {
            json ids = json::array();
            for (; next < words.size(); ++next) {
                uint32_t id = 0;
                if (!parse_id(words[next], id))
                    return error = "'" + words[next] + "' is not a bubble id", false;
                ids.push_back(id);
            }
            doc[key] = ids;
            break;
        }
        if (kind == K::rest) {
            std::string rest;
            for (; next < words.size(); ++next) rest += (rest.empty() ? "" : " ") + words[next];
            doc[key] = rest;
            break;
        }
        const std::string& w = words[next++];
        switch (kind) {
        case K::id:
        case K::optional_id: {
            uint32_t id = 0;
            if (!parse_id(w, id)) return error = "'" + w + "' is not a bubble id", false;
            doc[key] = id;
            break;
        }
        case K::number:
        case K::optional_number: {
            double v = 0;
            if (!parse_number(w, v)) return error = "'" + w + "' is not a number", false;
            doc[key] = v;
            break;
        }
        case K::word:
            doc[key] = w;
            break;
        case K::path:
        case K::optional_path: {
            std::error_code ec;
            const auto path = std::filesystem::absolute(w, ec);
            if (ec) return error = "'" + w + "' is not a path", false;
            doc[key] = path.string();
            break;
        }
        case K::points_file: {
            std::ifstream in(w);
            if (!in) return error = "cannot read " + w, false;
            const json file = json::parse(in, nullptr, false);
            if (file.is_discarded()) return error = w + " is not JSON", false;
            const json& points =
                file.is_object() && file.contains("points") ? file["points"] : file;
            // The compositor refuses it too; refusing it here spares sending megabytes.
            if (points.is_array() && points.size() > max_file_points)
                return error = "a shape has at most " + std::to_string(max_file_points) +
                               " points, not " + std::to_string(points.size()),
                       false;
            doc[key] = points;
            break;
        }
        case K::ids:
        case K::rest:
            break;
        }
    }
    while (next < words.size()) {
        const std::string& w = words[next];
        bool known = false;
        for (const char* option : op.named)
            if (w == std::string("--") + option) known = true;
        double v = 0;
        if (!known || next + 1 >= words.size() || !parse_number(words[next + 1], v)) return usage();
        doc[w.substr(2)] = v;
        next += 2;
    }
    error = check_choices(op, doc);
    return error.empty();
}

std::string check_binding_words(const OperationSpec& op, const std::vector<std::string>& words) {
    const std::vector<OperationArg> args = op.binding_args();
    const size_t least = op.required_binding_args(), most = args.size();
    const std::string name = op.name;
    if (words.size() < least || words.size() > most) {
        const std::string count = least == most
                                      ? std::to_string(least)
                                      : std::to_string(least) + " to " + std::to_string(most);
        return "'" + name + "' takes " + count + " argument" + (most == 1 ? "" : "s") +
               (op.bind == T::session || op.bind == T::pointer ? "" : " after the bubble") +
               ", not " + std::to_string(words.size());
    }
    // A place is two numbers: x without y is no place.
    for (size_t i = 0; i < words.size(); ++i)
        if (std::string_view(args[i].key) == "x" &&
            (i + 1 >= words.size() || std::string_view(args[i + 1].key) != "y"))
            return "'" + name + "' takes x and y together";
    for (size_t i = 0; i < words.size(); ++i) {
        const OperationArg& a = args[i];
        double v = 0;
        uint32_t id = 0;
        switch (a.kind) {
        case K::number:
        case K::optional_number:
            if (!parse_number(words[i], v))
                return "'" + name + "' wants numbers, not '" + words[i] + "'";
            break;
        case K::id:
        case K::optional_id:
            if (!parse_id(words[i], id)) return "'" + words[i] + "' is not a bubble id";
            break;
        case K::word:
            if (!is_choice(a.choices, words[i])) return choice_error(op, a, words[i]);
            break;
        case K::rest:
            break;
        case K::ids:
        case K::points_file:
        case K::path:
        case K::optional_path:
            return "'" + name + "' cannot be bound to a key (it reads a file)";
        }
    }
    return {};
}

json document_from_binding(const OperationSpec& op, const std::vector<std::string>& words) {
    json doc = {{"op", op.name}};
    const std::vector<OperationArg> args = op.binding_args();
    for (size_t i = 0; i < words.size() && i < args.size(); ++i) {
        const OperationArg& a = args[i];
        double v = 0;
        uint32_t id = 0;
        if ((a.kind == K::number || a.kind == K::optional_number) && parse_number(words[i], v))
            doc[a.key] = v;
        else if ((a.kind == K::id || a.kind == K::optional_id) && parse_id(words[i], id))
            doc[a.key] = id;
        else
            doc[a.key] = words[i];
    }
    return doc;
}

} // namespace bubbles
