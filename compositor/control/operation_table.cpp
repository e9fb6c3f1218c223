#include "operation_table.hpp"

#include "bubble_report.hpp"

#include "compositor/bubble/bubble.hpp"
#include "compositor/input/laser_pointers.hpp"
#include "compositor/input/seat.hpp"
#include "compositor/input/tablet_script.hpp"
#include "compositor/input/touch_script.hpp"
#include "compositor/input/touchpad_script.hpp"
#include "compositor/interact/interaction.hpp"
#include "compositor/layout/table_layout.hpp"
#include "compositor/output/output_power.hpp"
#include "compositor/output/virtual_outputs.hpp"
#include "compositor/sensing/sensing_feed.hpp"
#include "compositor/server.hpp"

#include <cmath>
#include <unordered_map>

namespace bubbles {

namespace {

using nlohmann::json;

constexpr double degrees = 3.14159265358979323846 / 180;

// A colour sent as a JSON number: 0xRRGGBB.
bool whole_colour(double c) {
    return c >= 0 && c <= double(0xffffff) && c == std::floor(c);
}
constexpr const char* colour_error = "a colour is 0xRRGGBB as a whole number, at most 16777215";

// "x" and "y" when the document has either (both are then needed).
std::optional<warp::Vec2> optional_place(OpCall& c) {
    if (!c.doc.contains("x") && !c.doc.contains("y")) return std::nullopt;
    return warp::Vec2(c.args.number("x"), c.args.number("y"));
}

// The names of the one number some operations take besides the bubble id.
constexpr char value[] = "value", degrees_key[] = "degrees", factor[] = "factor", ratio[] = "ratio";

// The operations that take a bubble id and one number.
template <const char* key, OpError (Operations::*set)(uint32_t, double)>
void id_and_number(OpCall& c) {
    c.id = c.args.id();
    const double v = c.args.number(key);
    c.run([&] { return (c.server.operations.*set)(c.id, v); });
}

// The names of the two numbers some operations take as a vector besides the bubble id.
constexpr char dx[] = "dx", dy[] = "dy", x[] = "x", y[] = "y", vx[] = "vx", vy[] = "vy";

// The operations that take a bubble id and one vector.
template <const char* x_key, const char* y_key,
          OpError (Operations::*set)(uint32_t, const warp::Vec2&)>
void id_and_vector(OpCall& c) {
    c.id = c.args.id();
    const warp::Vec2 v(c.args.number(x_key), c.args.number(y_key));
    c.run([&] { return (c.server.operations.*set)(c.id, v); });
}

// The operations that take nothing but a bubble id.
template <OpError (Operations::*act)(uint32_t)> void id_only(OpCall& c) {
    c.id = c.args.id();
    c.run([&] { return (c.server.operations.*act)(c.id); });
}

void edit(OpCall& c) {
    c.id = c.args.id();
    const warp::Vec2 L0(c.args.number("x0"), c.args.number("y0"));
    const warp::Vec2 Lt(c.args.number("x1"), c.args.number("y1"));
    c.run([&] { return c.server.operations.edit(c.id, L0, Lt); });
}

void shape(OpCall& c) {
    c.id = c.args.id();
    const warp::Polygon pts = c.args.points("points");
    c.run([&] { return c.server.operations.set_shape(c.id, pts); });
}

void align(OpCall& c) {
    c.id = c.args.id();
    const warp::Alignment al{c.args.number("dx", 0), c.args.number("dy", 0),
                             c.args.number("zoom", 1), c.args.number("angle", 0) * degrees};
    c.run([&] { return c.server.operations.align(c.id, al); });
}

void mode(OpCall& c) {
    c.id = c.args.id();
    const std::string m = c.args.word("mode");
    c.run([&] { return c.server.operations.set_mode(c.id, m); });
}

void group(OpCall& c) {
    const std::vector<uint32_t> members = c.args.ids("ids");
    c.run([&] { return c.server.operations.group(members); });
    if (!c.error && !members.empty()) c.id = members[0];
}

void pin(OpCall& c) {
    c.id = c.args.id();
    const std::string state = c.args.word("state");
    if (c.args.error().empty() && state != "on" && state != "off") {
        c.refused = "pin wants on or off, not '" + state + "'";
        return;
    }
    c.run([&] { return c.server.operations.pin(c.id, state == "on"); });
}

// Loading and clearing answer with the mask the layout engine now has.
void answer_obstacles(OpCall& c) {
    if (c.error) return;
    const auto& mask = c.server.table_layout->obstacles();
    c.answer = json{
        {"obstacles", !mask.empty()}, {"width", mask.pixels.cols}, {"height", mask.pixels.rows}};
}

void obstacles_load(OpCall& c) {
    const std::string path = c.args.word("path");
    c.run([&] { return c.server.operations.load_obstacles(path); });
    answer_obstacles(c);
}

void obstacles_clear(OpCall& c) {
    c.run([&] { return c.server.operations.clear_obstacles(); });
    answer_obstacles(c);
}

void light_new(OpCall& c) {
    const std::optional<warp::Vec2> at = optional_place(c);
    const double colour = c.args.number("colour", double(0xffffff));
    const double intensity = c.args.number("intensity", 1.0);
    if (c.args.error().empty() && !whole_colour(colour)) {
        c.refused = colour_error;
        return;
    }
    uint32_t made = 0;
    c.run([&] {
        return c.server.operations.light_new(static_cast<uint32_t>(colour), intensity, at, made);
    });
    if (!c.error) c.id = made;
}

void light_set(OpCall& c) {
    c.id = c.args.id();
    std::optional<uint32_t> rgb;
    std::optional<double> intensity;
    if (c.doc.contains("colour")) {
        const double colour = c.args.number("colour");
        if (c.args.error().empty() && !whole_colour(colour)) {
            c.refused = colour_error;
            return;
        }
        rgb = static_cast<uint32_t>(colour);
    }
    if (c.doc.contains("intensity")) intensity = c.args.number("intensity");
    c.run([&] { return c.server.operations.light_set(c.id, rgb, intensity); });
}

void vnc_connect(OpCall& c) {
    const std::string address = c.args.word("address");
    const std::string password_file =
        c.doc.contains("password_file") ? c.args.word("password_file") : "";
    c.run([&] { return c.server.operations.vnc_connect(address, password_file); });
    if (!c.error) c.answer = json{{"vnc", address}, {"started", true}};
}

void sensing_calibrate(OpCall& c) {
    const std::string path = c.doc.contains("path") ? c.args.word("path") : "";
    c.run([&] { return c.server.operations.sensing_calibrate(path); });
    if (!c.error) c.answer = c.server.sensing->status();
}

void sensing_status(OpCall& c) {
    c.answer = c.server.sensing ? c.server.sensing->status() : json{{"enabled", false}};
}

void interaction_status(OpCall& c) {
    c.answer = c.server.interaction->status();
}

void laser_status(OpCall& c) {
    c.answer = c.server.lasers->status();
}

void laser_play(OpCall& c) {
    const std::string path = c.args.word("path");
    c.run([&]() -> OpError {
        if (std::string e = c.server.lasers->play(path); !e.empty()) return e;
        return std::nullopt;
    });
    if (c.error) return;
    const nlohmann::json s = c.server.lasers->status();
    c.answer = json{{"playing", path}, {"rows", s["script_rows"]}, {"ms", s["script_ms"]}};
}

void laser_calibrate(OpCall& c) {
    const std::string name = c.doc.contains("colour") ? c.args.word("colour") : "";
    c.run([&]() -> OpError {
        const auto colour = sensing::colour_named(name);
        if (!colour) return "laser calibrate wants red or green, not '" + name + "'";
        if (!c.server.sensing) return "sensing is off: there is no camera to see the laser";
        if (std::string e = c.server.sensing->calibrate_laser(*colour); !e.empty()) return e;
        return std::nullopt;
    });
    if (!c.error) c.answer = json{{"calibrating", name}};
}

void clone(OpCall& c) {
    c.id = c.args.id();
    const std::optional<warp::Vec2> at = optional_place(c);
    uint32_t copy = 0;
    c.run([&] { return c.server.operations.clone(c.id, at, copy); });
    if (!c.error) c.id = copy;
}

void annotate(OpCall& c) {
    c.id = c.args.id();
    const warp::Polygon stroke = c.args.points("points");
    const double width = c.args.number("width", 4.0);
    const double colour = c.args.number("colour", double(0xff2020));
    c.run([&] {
        return c.server.operations.annotate(c.id, stroke, static_cast<uint32_t>(colour), width);
    });
}

void mesh(OpCall& c) {
    c.id = c.args.id();
    if (!c.args.error().empty()) {
        c.refused = c.args.error();
        return;
    }
    const Bubble* b = c.server.find_bubble(c.id);
    if (!b || !b->has_warp()) {
        c.refused = "no bubble " + std::to_string(c.id);
        c.unknown_bubble = true;
        return;
    }
    // The warping grid as drawn: each vertex's content point and its place on the table.
    const warp::WarpMesh& m = b->warp().mesh;
    const warp::Similarity to_table = b->content_to_table();
    warp::Polygon table;
    for (const auto& w : m.warped()) table.push_back(to_table.apply(w));
    c.answer = json{{"bubble", c.id},
                    {"width", m.width()},
                    {"height", m.height()},
                    {"content", points_json(m.content_points())},
                    {"table", points_json(table)},
                    {"flipped_triangles", m.flipped_triangles()}};
}

void instantiate(OpCall& c) {
    const warp::Polygon curve = c.args.points("points");
    uint32_t made = 0;
    c.run([&] { return c.server.operations.instantiate(curve, made); });
    if (!c.error) c.id = made;
}

void swap(OpCall& c) {
    const std::vector<uint32_t> pair = c.args.ids("ids");
    if (c.args.error().empty() && pair.size() != 2) {
        c.refused = "swap wants two bubble ids";
        return;
    }
    c.run([&] { return c.server.operations.swap(pair[0], pair[1]); });
    if (!c.error) c.id = pair[0];
}

// Delete and cut answer with the ids they took off the table.
template <bool cut> void take_off(OpCall& c) {
    const std::vector<uint32_t> ids = c.args.ids("ids");
    c.run([&] { return cut ? c.server.operations.cut(ids) : c.server.operations.remove(ids); });
    if (!c.error) c.answer = json{{cut ? "cut" : "deleted", ids}};
}

void paste(OpCall& c) {
    const std::optional<warp::Vec2> at = optional_place(c);
    std::vector<uint32_t> made;
    c.run([&] { return c.server.operations.paste(at, made); });
    if (c.error) return;
    json bubbles = json::array();
    for (uint32_t m : made)
        if (const Bubble* b = c.server.find_bubble(m)) bubbles.push_back(bubble_json(c.server, *b));
    c.answer = json{{"pasted", bubbles}};
}

void touch_play(OpCall& c) {
    const std::string path = c.args.word("path");
    c.run([&]() -> OpError {
        if (!c.server.touch_script) c.server.touch_script = std::make_unique<TouchScript>(c.server);
        if (std::string e = c.server.touch_script->play(path); !e.empty()) return e;
        return std::nullopt;
    });
    if (!c.error)
        c.answer = json{{"rows", c.server.touch_script->rows()},
                        {"ms", c.server.touch_script->duration_ms()}};
}

void tablet_play(OpCall& c) {
    const std::string path = c.args.word("path");
    c.run([&]() -> OpError {
        if (!c.server.tablet_script)
            c.server.tablet_script = std::make_unique<TabletScript>(c.server);
        if (std::string e = c.server.tablet_script->play(path); !e.empty()) return e;
        return std::nullopt;
    });
    if (!c.error)
        c.answer = json{{"rows", c.server.tablet_script->rows()},
                        {"ms", c.server.tablet_script->duration_ms()}};
}

// A gesture's fingers: one to five, as touchpads report.
OpError check_fingers(double fingers) {
    if (fingers < 1 || fingers > 5 || fingers != std::floor(fingers))
        return "a gesture has 1 to 5 fingers";
    return std::nullopt;
}

TouchpadScript& touchpad(Server& server) {
    if (!server.touchpad_script) server.touchpad_script = std::make_unique<TouchpadScript>(server);
    return *server.touchpad_script;
}

void gesture_swipe(OpCall& c) {
    const double fingers = c.args.number("fingers");
    const warp::Vec2 by{c.args.number("dx"), c.args.number("dy")};
    c.run([&]() -> OpError {
        if (OpError e = check_fingers(fingers)) return e;
        touchpad(c.server).swipe(uint32_t(fingers), by);
        return std::nullopt;
    });
    if (!c.error) c.answer = json{{"gesture", "swipe"}};
}

void gesture_pinch(OpCall& c) {
    const double fingers = c.args.number("fingers"), scale = c.args.number("scale"),
                 turn = c.args.number("degrees", 0.0);
    c.run([&]() -> OpError {
        if (OpError e = check_fingers(fingers)) return e;
        if (!(scale > 0)) return "a pinch's scale is more than 0";
        touchpad(c.server).pinch(uint32_t(fingers), scale, turn);
        return std::nullopt;
    });
    if (!c.error) c.answer = json{{"gesture", "pinch"}};
}

void gesture_hold(OpCall& c) {
    const double fingers = c.args.number("fingers");
    c.run([&]() -> OpError {
        if (OpError e = check_fingers(fingers)) return e;
        touchpad(c.server).hold(uint32_t(fingers));
        return std::nullopt;
    });
    if (!c.error) c.answer = json{{"gesture", "hold"}};
}

// Fullscreen or maximised on and off, as the window's own request does.
template <WindowFill how> void fill(OpCall& c) {
    c.id = c.args.id();
    const std::string state = c.args.word("state");
    c.run([&]() -> OpError {
        if (state != "on" && state != "off") return "the state is on or off, not '" + state + "'";
        return c.server.operations.fill(c.id, state == "on" ? how : WindowFill::none);
    });
}

// The session's commands (bubblectl exec, focus, close, reload, exit), which the key
// bindings run too (input/key_bindings).
void exec(OpCall& c) {
    const std::string command = c.args.word("command");
    c.run([&]() -> OpError {
        if (command.empty()) return "exec wants a command";
        c.server.spawn(command);
        return std::nullopt;
    });
    if (!c.error) c.answer = json{{"exec", command}};
}

// The bubble after (or before) the focused one in stacking order, wrapping round; it comes
// to the front, so that `next` goes through every bubble in turn.
Bubble* neighbour(Server& server, bool next) {
    const auto& all = server.bubbles();
    if (all.empty()) return nullptr;
    const Bubble* focused = server.seat->focused();
    size_t at = all.size() - 1;
    for (size_t i = 0; i < all.size(); ++i)
        if (all[i].get() == focused) at = i;
    const size_t to = next ? (at + 1) % all.size() : (at + all.size() - 1) % all.size();
    return all[to].get();
}

void keyboard_focus(OpCall& c) {
    const std::string target = c.args.word("target");
    c.run([&]() -> OpError {
        Bubble* b = nullptr;
        if (target == "next" || target == "prev") {
            b = neighbour(c.server, target == "next");
            if (!b) return "there is no bubble to focus";
        } else {
            char* end = nullptr;
            const unsigned long id = std::strtoul(target.c_str(), &end, 10);
            b = end && !*end && !target.empty() ? c.server.find_bubble(uint32_t(id)) : nullptr;
            if (!b) return "focus wants next, prev or a bubble id, not '" + target + "'";
        }
        c.server.raise(*b);
        c.server.seat->focus(b);
        return std::nullopt;
    });
    if (!c.error && c.server.seat->focused()) c.id = c.server.seat->focused()->id();
}

void menu(OpCall& c) {
    const std::optional<warp::Vec2> at = optional_place(c);
    const warp::Vec2 where =
        at.value_or(warp::Vec2(c.server.seat->cursor->x, c.server.seat->cursor->y));
    c.run([&]() -> OpError {
        c.server.interaction->open_menu(nullptr, where);
        return std::nullopt;
    });
    if (!c.error) c.answer = json{{"menu", {where.x(), where.y()}}};
}

void close(OpCall& c) {
    uint32_t closing = 0;
    Bubble* b = c.doc.contains("id") ? c.server.find_bubble(c.args.id()) : c.server.seat->focused();
    c.run([&]() -> OpError {
        if (!b)
            return c.doc.contains("id") ? "no bubble " + std::to_string(c.args.id())
                                        : std::string("no bubble is focused");
        // A light goes at once, its bubble with it: nothing of either is read after this.
        closing = b->id();
        b->content().close();
        return std::nullopt;
    });
    if (!c.error) c.answer = json{{"closing", closing}};
}

void reload(OpCall& c) {
    c.server.reload_config();
    json problems = json::array();
    for (const auto& p : c.server.config.problems) problems.push_back(p.text());
    c.answer = json{{"config", c.server.config.source}, {"problems", problems}};
}

void exit_session(OpCall& c) {
    // After this answer has gone out: the loop flushes clients before it runs idle work.
    wl_event_loop_add_idle(
        c.server.loop, [](void* server) { static_cast<Server*>(server)->terminate(); }, &c.server);
    c.answer = json{{"exit", true}};
}

void output_create(OpCall& c) {
    std::string name;
    c.run([&]() -> OpError { return create_virtual_output(c.server, name); });
    if (!c.error) c.answer = json{{"output", name}};
}

void output_unplug(OpCall& c) {
    const std::string name = c.args.word("name");
    c.run([&]() -> OpError {
        if (name.empty()) return "output unplug wants the name of an output";
        return unplug_virtual_output(c.server, name);
    });
    if (!c.error) c.answer = json{{"unplugged", name}};
}

void output_power(OpCall& c) {
    const std::string name = c.args.word("name"), state = c.args.word("state");
    c.run([&]() -> OpError {
        if (name.empty()) return "output power wants the name of an output (or *)";
        if (state != "on" && state != "off") return "output power wants on or off";
        return set_output_power(c.server, name, state == "on");
    });
    if (!c.error) c.answer = json{{"output", name}, {"power", state}};
}

} // namespace

OpHandler find_operation(std::string_view name) {
    static const std::unordered_map<std::string_view, OpHandler> table = {
        {"edit", edit},
        {"shape", shape},
        {"align", align},
        {"focus", id_and_vector<dx, dy, &Operations::focus>},
        {"vdelta", id_and_number<value, &Operations::set_vdelta>},
        {"ddelta", id_and_number<value, &Operations::set_ddelta>},
        {"mode", mode},
        {"move", id_and_vector<x, y, &Operations::move>},
        {"rotate", id_and_number<degrees_key, &Operations::rotate>},
        {"scale", id_and_number<factor, &Operations::scale>},
        {"aspect", id_and_number<ratio, &Operations::aspect>},
        {"push", id_and_vector<vx, vy, &Operations::push>},
        {"group", group},
        {"ungroup", id_only<&Operations::ungroup>},
        {"pin", pin},
        {"obstacles load", obstacles_load},
        {"obstacles clear", obstacles_clear},
        {"light new", light_new},
        {"light set", light_set},
        {"vnc connect", vnc_connect},
        {"sensing calibrate", sensing_calibrate},
        {"sensing status", sensing_status},
        {"laser status", laser_status},
        {"interaction status", interaction_status},
        {"laser play", laser_play},
        {"laser calibrate", laser_calibrate},
        {"touch play", touch_play},
        {"tablet play", tablet_play},
        {"gesture swipe", gesture_swipe},
        {"gesture pinch", gesture_pinch},
        {"gesture hold", gesture_hold},
        {"raise", id_only<&Operations::raise>},
        {"lower", id_only<&Operations::lower>},
        {"clone", clone},
        {"annotate", annotate},
        {"clear-annotations", id_only<&Operations::clear_annotations>},
        {"mesh", mesh},
        {"instantiate", instantiate},
        {"cycle", id_only<&Operations::cycle>},
        {"undo", id_only<&Operations::undo>},
        {"swap", swap},
        {"delete", take_off<false>},
        {"cut", take_off<true>},
        {"paste", paste},
        {"plain", id_only<&Operations::plain>},
        {"fullscreen", fill<WindowFill::output>},
        {"maximize", fill<WindowFill::table>},
        {"menu", menu},
        {"exec", exec},
        {"keyboard-focus", keyboard_focus},
        {"close", close},
        {"reload", reload},
        {"exit", exit_session},
        {"output create", output_create},
        {"output unplug", output_unplug},
        {"output power", output_power},
    };
    const auto it = table.find(name);
    return it == table.end() ? nullptr : it->second;
}

} // namespace bubbles
