#include "interaction.hpp"

#include "compositor/bubble/bubble.hpp"
#include "compositor/input/laser_pointers.hpp"
#include "compositor/input/seat.hpp"
#include "compositor/layout/table_layout.hpp"
#include "compositor/output/output.hpp"
#include "compositor/render/overlay.hpp"
#include "compositor/server.hpp"

#include <cairo.h>
#include <linux/input-event-codes.h>
#include <pango/pangocairo.h>

#include <algorithm>
#include <cmath>

namespace bubbles {

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double mark_segment = 80;    // a mark this long toward a submenu goes into it
constexpr int long_touch_ms = 500;     // a finger held this long at empty table opens the menu
constexpr double long_touch_slop = 12; // table pixels it may move and still be held
constexpr double flick_window = 0.1;   // seconds of motion a push's velocity is taken over
constexpr double max_flick = 4000;     // table pixels a second
constexpr int badge_height = 22;
constexpr uint32_t annotation_rgb = 0xffb000;
constexpr double annotation_width = 4; // content pixels

// The mode's name in a small dark box, beside the pointer.
wlr_texture* make_badge(wlr_renderer* renderer, const char* text) {
    cairo_surface_t* probe = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
    cairo_t* pcr = cairo_create(probe);
    PangoLayout* layout = pango_cairo_create_layout(pcr);
    PangoFontDescription* font = pango_font_description_from_string("DejaVu Sans Bold 11");
    pango_layout_set_font_description(layout, font);
    pango_layout_set_text(layout, text, -1);
    int tw = 0, th = 0;
    pango_layout_get_pixel_size(layout, &tw, &th);
    const int w = tw + 14, h = badge_height;
    cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
    cairo_t* cr = cairo_create(s);
    cairo_set_source_rgba(cr, 0.08, 0.3, 0.6, 0.92);
    cairo_new_path(cr);
    cairo_arc(cr, h / 2.0, h / 2.0, h / 2.0, pi / 2, 3 * pi / 2);
    cairo_arc(cr, w - h / 2.0, h / 2.0, h / 2.0, -pi / 2, pi / 2);
    cairo_close_path(cr);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_move_to(cr, 7, (h - th) / 2.0);
    pango_cairo_update_layout(cr, layout);
    pango_cairo_show_layout(cr, layout);
    wlr_texture* t = render::texture_from_cairo(renderer, s);
    cairo_destroy(cr);
    cairo_surface_destroy(s);
    pango_font_description_free(font);
    g_object_unref(layout);
    cairo_destroy(pcr);
    cairo_surface_destroy(probe);
    return t;
}

// A traced curve as the loop it closes: up to where it first crosses itself (a hand goes on
// past where it began), or the whole curve, closed by the way back to its start.
std::vector<warp::Vec2> closed_loop(const std::vector<warp::Vec2>& curve) {
    for (size_t i = 2; i + 1 < curve.size(); ++i)
        for (size_t j = 0; j + 1 < i; ++j) {
            const warp::Vec2 &a = curve[j], &b = curve[j + 1], &c = curve[i], &d = curve[i + 1];
            if (!warp::segments_intersect(a, b, c, d)) continue;
            // Where they cross, on cd.
            const double den = warp::cross(b - a, d - c);
            const double u = den != 0 ? warp::cross(b - a, a - c) / den : 0;
            std::vector<warp::Vec2> loop = {c + (d - c) * std::clamp(u, 0.0, 1.0)};
            loop.insert(loop.end(), curve.begin() + long(j) + 1, curve.begin() + long(i) + 1);
            return loop;
        }
    return curve;
}

} // namespace

Interaction::Interaction(Server& server)
    : server_(server) {}

Interaction::~Interaction() {
    pointers_.clear();
    for (auto& [mode, t] : badges_)
        if (t) wlr_texture_destroy(t);
}

const void* Interaction::key_of(wlr_input_device* device) const {
    if (device && server_.lasers && server_.lasers->owns(device)) return device;
    return &server_; // the mouse: every other device that moves the main seat's cursor
}

Interaction::Pointer& Interaction::pointer(wlr_input_device* device) {
    const void* key = key_of(device);
    auto [it, fresh] = pointers_.try_emplace(key);
    if (fresh) it->second.label = key == &server_ ? "mouse" : device->name;
    return it->second;
}

double Interaction::up_at(const warp::Vec2& at) const {
    const warp::Rect t = server_.table_box();
    const double left = at.x() - t.x0, right = t.x1 - at.x(), top = at.y() - t.y0,
                 bottom = t.y1 - at.y();
    const double nearest = std::min({left, right, top, bottom});
    // Up points away from the person, who stands at that edge.
    if (nearest == bottom) return -pi / 2;
    if (nearest == top) return pi / 2;
    if (nearest == left) return 0;
    return pi;
}

void Interaction::open(Pointer& p, const warp::Vec2& at, std::optional<uint32_t> held) {
    if (p.menu) server_.damage_table(p.menu->bounds());
    p.menu = std::make_unique<PieMenu>(at, up_at(at));
    p.menu_button = held;
    ++menus_opened_;
    p.menu_shown = !held;
    if (p.menu_shown) {
        ++menus_drawn_;
        server_.damage_table(p.menu->bounds());
        return;
    }
    arm_show(p);
}

void Interaction::arm_show(Pointer& p) {
    // A marking gesture is quicker than this: the menu shows only for a press held still.
    Pointer* self = &p;
    p.show_timer = std::make_unique<Timer>(server_.loop, [this, self] {
        if (!self->menu || self->menu_shown) return;
        self->menu_shown = true;
        ++menus_drawn_;
        server_.damage_table(self->menu->bounds());
    });
    p.show_timer->arm(server_.config.menu_delay_ms);
}

void Interaction::close(Pointer& p) {
    if (p.menu) server_.damage_table(p.menu->bounds());
    p.menu.reset();
    p.pending_trace.reset();
    p.menu_shown = false;
    p.menu_button.reset();
    p.show_timer.reset();
}

void Interaction::choose(Pointer& p, int item) {
    if (!p.menu || item < 0 || item >= int(p.menu->items().size())) return close(p);
    const PieItem& chosen = p.menu->items()[size_t(item)];
    if (chosen.mode) {
        set_mode(p, *chosen.mode);
        close(p);
        return;
    }
    // A submenu opens in place, shown, for the next choice.
    server_.damage_table(p.menu->bounds());
    p.menu->enter(item);
    if (!p.menu_shown) ++menus_drawn_;
    p.menu_shown = true;
    p.menu_button.reset();
    p.show_timer.reset();
    server_.damage_table(p.menu->bounds());
}

void Interaction::open_menu(wlr_input_device* device, const warp::Vec2& at) {
    Pointer& p = pointer(device);
    p.at = at;
    open(p, at, std::nullopt);
}

bool Interaction::button(wlr_input_device* device, const warp::Vec2& at, uint32_t button,
                         bool pressed, uint32_t time_msec) {
    if (server_.seat->inhibited()) return false; // a lock screen has every pointer
    const bool laser = key_of(device) != &server_;
    // A laser has one button, its trigger; a mouse opens the menu with the right one.
    const std::optional<uint32_t> menu_button =
        laser ? std::optional<uint32_t>(BTN_LEFT) : std::optional<uint32_t>(BTN_RIGHT);
    return handle_button(pointer(device), menu_button, !laser, at, button, pressed, time_msec);
}

bool Interaction::handle_button(Pointer& p, std::optional<uint32_t> menu_button, bool is_mouse,
                                const warp::Vec2& at, uint32_t button, bool pressed,
                                uint32_t time_msec) {
    p.at = at;
    const double t = time_msec / 1000.0;
    if (!pressed) {
        p.pending_trace.reset(); // released within the marking radius: the menu's
        if (!p.swallowed.erase(button)) return false;
        if (p.menu && p.menu_button == button) {
            p.menu_button.reset();
            p.show_timer.reset();
            // Released away from the centre: a marking gesture chooses that direction.
            const int item = p.menu->item_toward(at);
            if (item >= 0) {
                ++marks_;
                choose(p, item);
            } else if (!p.menu_shown) {
                // A click: the menu stays, drawn, to be pointed at.
                p.menu_shown = true;
                ++menus_drawn_;
                server_.damage_table(p.menu->bounds());
            }
        } else if (p.stroke) {
            end_stroke(p);
        } else if (p.gesture) {
            end_gesture(p, at, t);
        }
        return true;
    }
    if (p.menu) {
        // An open menu takes the next press: an item is chosen, the centre or anywhere
        // else closes it, and nothing else happens.
        p.swallowed.insert(button);
        const int item = p.menu->contains(at) ? p.menu->item_toward(at) : -1;
        if (item >= 0)
            choose(p, item);
        else
            close(p);
        return true;
    }
    const InputTarget target = server_.seat->target_at(at);
    // A menu or tooltip of a window is the window's: a press there is never a mode's.
    if (target.on_popup) return false;
    const bool empty = !target.bubble && !target.surface;
    // A press at empty table ends the group being made (the bonds stay).
    if (empty && !p.marked.empty()) clear_marks(p);
    // Tracing on empty table: in trace mode, and in navigate mode whenever the table is bare
    // (there is nothing else a click there could do).
    const bool traces =
        empty && (p.mode == Mode::trace || (p.mode == Mode::navigate && server_.bubbles().empty()));
    if (empty && menu_button == button) {
        p.swallowed.insert(button);
        open(p, at, button);
        // The mouse traces with its other button; a laser's one button traces if it moves.
        if (traces && !is_mouse) p.pending_trace = std::vector<warp::Vec2>{at};
        return true;
    }
    if (button != BTN_LEFT) return false;
    if (traces && (p.mode == Mode::trace || is_mouse)) {
        p.swallowed.insert(button);
        p.stroke = std::vector<warp::Vec2>{at};
        p.stroke_on = 0;
        return true;
    }
    if (p.mode == Mode::paste) {
        p.swallowed.insert(button);
        std::vector<uint32_t> pasted;
        server_.operations.paste(at, pasted);
        return true;
    }
    if (p.mode == Mode::navigate || p.mode == Mode::trace || !target.bubble) return false;
    p.swallowed.insert(button);
    const uint32_t id = target.bubble->id();
    switch (p.mode) {
    case Mode::group:
        toggle_mark(p, id);
        return true;
    case Mode::cut:
        server_.operations.cut({id});
        return true;
    case Mode::cycle:
        server_.operations.cycle(id);
        return true;
    case Mode::annotate:
        p.stroke = std::vector<warp::Vec2>{at};
        p.stroke_on = id;
        return true;
    default:
        break;
    }
    p.gesture = Gesture{};
    p.gesture->bubble = id;
    p.gesture->about_centre = target.hit.region != BubbleRegion::focus;
    if (!start_gesture(p, at, t)) p.gesture.reset();
    return true;
}

void Interaction::end_stroke(Pointer& p) {
    std::vector<warp::Vec2> curve = std::move(*p.stroke);
    p.stroke.reset();
    damage_trace(curve, 0);
    if (p.stroke_on) {
        // Drawn on a bubble: kept on its content (a dot is a stroke too).
        if (curve.size() == 1) curve.push_back(curve[0] + warp::Vec2(1, 0));
        server_.operations.annotate(p.stroke_on, curve, annotation_rgb, annotation_width);
        return;
    }
    // A traced curve closes on itself; a scribble too small to be a shape is dropped.
    curve = closed_loop(curve);
    warp::Rect box{curve[0].x(), curve[0].y(), curve[0].x(), curve[0].y()};
    for (const auto& q : curve)
        box = {std::min(box.x0, q.x()), std::min(box.y0, q.y()), std::max(box.x1, q.x()),
               std::max(box.y1, q.y())};
    uint32_t made = 0;
    if (curve.size() >= 8 && box.width() > 40 && box.height() > 40)
        server_.operations.instantiate(curve, made);
}

void Interaction::toggle_mark(Pointer& p, uint32_t bubble) {
    Operations& ops = server_.operations;
    damage_marks(p);
    // Bubbles gone since they were marked are marked no more.
    std::erase_if(p.marked, [&](uint32_t id) { return !server_.find_bubble(id); });
    const auto it = std::find(p.marked.begin(), p.marked.end(), bubble);
    if (it != p.marked.end()) {
        p.marked.erase(it);
        ops.ungroup(bubble);
    } else {
        // The first mark takes the group the bubble is in, to be grown or thinned.
        if (p.marked.empty() && server_.table_layout)
            for (uint32_t id : server_.table_layout->group_of(bubble))
                if (id != bubble) p.marked.push_back(id);
        p.marked.push_back(bubble);
    }
    if (p.marked.size() >= 2)
        ops.group(p.marked);
    else if (p.marked.size() == 1 && server_.table_layout &&
             !server_.table_layout->group_of(p.marked[0]).empty())
        ops.ungroup(p.marked[0]);
    damage_marks(p);
}

void Interaction::damage_marks(const Pointer& p) {
    // The dots lie on the outline, half of each outside it.
    for (uint32_t id : p.marked)
        if (const Bubble* b = server_.find_bubble(id)) {
            const warp::Rect box = b->table_bounds();
            server_.damage_table({box.x0 - 4, box.y0 - 4, box.x1 + 4, box.y1 + 4});
        }
}

void Interaction::clear_marks(Pointer& p) {
    damage_marks(p);
    p.marked.clear();
}

void Interaction::set_mode(Pointer& p, Mode mode) {
    damage_badge(p);
    if (mode != p.mode) clear_marks(p);
    p.mode = mode;
    damage_badge(p);
}

bool Interaction::motion(wlr_input_device* device, const warp::Vec2& at, uint32_t time_msec) {
    if (server_.seat->inhibited()) return false;
    return handle_motion(pointer(device), at, time_msec);
}

Interaction::Pointer& Interaction::touch_point(int32_t id) {
    const void* key = &touch_keys_[id];
    auto [it, fresh] = pointers_.try_emplace(key);
    if (fresh) it->second.label = "touch-" + std::to_string(id);
    return it->second;
}

bool Interaction::touch_down(int32_t id, const warp::Vec2& at, uint32_t time_msec) {
    if (server_.seat->inhibited()) return false;
    Pointer& p = touch_point(id);
    damage_badge(p);
    p.touching = true;
    const bool taken = handle_button(p, std::nullopt, false, at, BTN_LEFT, true, time_msec);
    // A long touch at empty table opens the menu there, drawn, to be tapped.
    const InputTarget target = server_.seat->target_at(at);
    if (!taken && !target.bubble && !target.surface) {
        p.touch_start = at;
        Pointer* self = &p;
        p.long_touch = std::make_unique<Timer>(server_.loop, [this, self] {
            if (self->menu || !self->touch_start) return;
            self->swallowed.insert(BTN_LEFT); // its lift is not the apps'
            open(*self, *self->touch_start, std::nullopt);
        });
        p.long_touch->arm(long_touch_ms);
    }
    return taken;
}

bool Interaction::touch_motion(int32_t id, const warp::Vec2& at, uint32_t time_msec) {
    if (server_.seat->inhibited()) return false;
    Pointer& p = touch_point(id);
    if (p.touch_start && (at - *p.touch_start).norm() > long_touch_slop) {
        p.long_touch.reset(); // a finger that moves is no long touch
        p.touch_start.reset();
    }
    return handle_motion(p, at, time_msec);
}

bool Interaction::touch_up(int32_t id, uint32_t time_msec) {
    if (server_.seat->inhibited()) return false;
    Pointer& p = touch_point(id);
    p.touching = false;
    p.long_touch.reset();
    p.touch_start.reset();
    return handle_button(p, std::nullopt, false, p.at, BTN_LEFT, false, time_msec);
}

bool Interaction::handle_motion(Pointer& p, const warp::Vec2& at, uint32_t time_msec) {
    if (p.mode != Mode::navigate) damage_badge(p);
    p.at = at;
    if (p.mode != Mode::navigate) damage_badge(p);
    if (p.pending_trace && p.menu && p.menu_button && !p.menu_shown) {
        std::vector<warp::Vec2>& curve = *p.pending_trace;
        if ((at - curve.back()).norm() >= 3) curve.push_back(at);
        if ((at - curve.front()).norm() >= PieMenu::inner_radius) {
            // Beyond the marking radius where a laser can trace: a curve, not a mark. Its
            // press stays taken, so that its release ends the stroke.
            std::vector<warp::Vec2> traced = std::move(curve);
            close(p);
            p.stroke = std::move(traced);
            p.stroke_on = 0;
            damage_trace(*p.stroke, 0);
        }
        return true;
    }
    if (p.menu && p.menu_button && !p.menu_shown &&
        (at - p.menu->centre()).norm() >= mark_segment) {
        // A compound mark (Kurtenbach and Buxton): a stroke toward a submenu goes into it,
        // and the mark goes on from here in the direction of the submenu's item. Held
        // still here, the submenu shows.
        const int item = p.menu->item_toward(at);
        if (item >= 0 && p.menu->enter(item, at)) {
            arm_show(p);
        }
    }
    if (p.menu) {
        if (p.menu_shown && p.menu->highlight(p.menu->contains(at) ? p.menu->item_toward(at) : -1))
            server_.damage_table(p.menu->bounds());
        return p.menu_button.has_value();
    }
    if (p.stroke) {
        if ((at - p.stroke->back()).norm() >= 3) {
            p.stroke->push_back(at);
            damage_trace(*p.stroke, p.stroke->size() - 2);
        }
        return true;
    }
    if (!p.gesture) return false;
    continue_gesture(p, at, time_msec / 1000.0);
    return true;
}

bool Interaction::start_gesture(Pointer& p, const warp::Vec2& at, double t) {
    Gesture& g = *p.gesture;
    Bubble* b = server_.find_bubble(g.bubble);
    if (!b) return false;
    g.start = g.last = at;
    g.centre = b->content_to_table().apply(b->geometry().S.centroid());
    g.start_translation = b->pose().translation;
    g.start_vdelta = b->params().V_delta;
    g.trail.push_back({t, at});
    Operations& ops = server_.operations;
    if (p.mode == Mode::remove) {
        ops.remove({g.bubble});
        return false;
    }
    ops.hold_undo(g.bubble, true);
    switch (p.mode) {
    case Mode::move:
        ops.raise(g.bubble);
        return true;
    default:
        return true;
    }
}

void Interaction::continue_gesture(Pointer& p, const warp::Vec2& at, double t) {
    Gesture& g = *p.gesture;
    Operations& ops = server_.operations;
    const warp::Vec2 from = g.last;
    g.last = at;
    g.trail.push_back({t, at});
    while (g.trail.size() > 2 && t - g.trail.front().first > flick_window) g.trail.pop_front();
    switch (p.mode) {
    case Mode::move:
        ops.drag(g.bubble, g.start_translation + (at - g.start));
        break;
    case Mode::rotate: {
        const warp::Vec2 a = from - g.centre, b = at - g.centre;
        if (a.norm() < 4 || b.norm() < 4) break;
        const double turn = std::atan2(warp::cross(a, b), a.dot(b));
        ops.rotate(g.bubble, turn * 180 / pi);
        break;
    }
    case Mode::scale: {
        const double a = (from - g.centre).norm(), b = (at - g.centre).norm();
        if (a < 8 || b < 8) break;
        ops.scale(g.bubble, b / a);
        break;
    }
    case Mode::focus:
        ops.focus(g.bubble, at - from);
        break;
    case Mode::align: {
        Bubble* b = server_.find_bubble(g.bubble);
        if (!b) break;
        warp::Alignment a;
        if (g.about_centre) {
            // The point taken in the ring stays under the pointer: R turns by the angle the
            // drag sweeps about S's centre and zooms by how much nearer or farther it goes.
            const warp::Vec2 u = from - g.centre, v = at - g.centre;
            if (u.norm() < 8 || v.norm() < 8) break;
            a.angle = std::atan2(warp::cross(u, v), u.dot(v));
            a.zoom = v.norm() / u.norm();
        } else {
            // Taken inside S: R moves with the pointer (in the bubble's frame) under S.
            const warp::Similarity to_local{1 / b->pose().scale, -b->pose().angle,
                                            warp::Vec2::Zero()};
            const warp::Vec2 d = to_local.apply(at - from);
            a.dx = d.x();
            a.dy = d.y();
        }
        ops.align(g.bubble, a);
        break;
    }
    case Mode::freeform:
        if ((at - g.start).norm() > 3) ops.edit_preview(g.bubble, g.start, at);
        break;
    case Mode::potential:
        // Down lowers V_delta (a wider ring), up raises it: a factor of e per 150 px.
        ops.set_vdelta(g.bubble, g.start_vdelta * std::exp(-(at.y() - g.start.y()) / 150));
        break;
    default:
        break;
    }
}

void Interaction::end_gesture(Pointer& p, const warp::Vec2& at, double t) {
    Gesture g = *p.gesture;
    p.gesture.reset();
    Operations& ops = server_.operations;
    ops.hold_undo(g.bubble, false);
    switch (p.mode) {
    case Mode::move:
        ops.drop(g.bubble);
        break;
    case Mode::push: {
        // The flick's velocity over its last tenth of a second; events closer together than
        // a frame are taken as a frame apart, and no flick is faster than max_flick.
        const auto& [t0, p0] = g.trail.front();
        warp::Vec2 v = (at - p0) / std::max(t - t0, 1.0 / 60);
        if (v.norm() > max_flick) v *= max_flick / v.norm();
        if (v.norm() > 1) ops.push(g.bubble, v);
        break;
    }
    case Mode::clone: {
        uint32_t copy = 0;
        if ((at - g.start).norm() > 10) ops.clone(g.bubble, at, copy);
        break;
    }
    case Mode::freeform:
        // One drag of S's outline from where it was taken to where it was let go; a result
        // that would cross itself is refused and the old curve stays.
        if ((at - g.start).norm() > 3) ops.edit(g.bubble, g.start, at);
        ops.end_preview(g.bubble); // when the edit was refused, the old shape shows again
        break;
    default:
        break;
    }
}

void Interaction::damage_trace(const std::vector<warp::Vec2>& points, size_t from) {
    for (size_t i = from; i < points.size(); ++i)
        server_.damage_table(
            {points[i].x() - 4, points[i].y() - 4, points[i].x() + 4, points[i].y() + 4});
    for (size_t i = std::max<size_t>(from, 1); i < points.size(); ++i) {
        const warp::Vec2 &a = points[i - 1], &b = points[i];
        server_.damage_table({std::min(a.x(), b.x()) - 4, std::min(a.y(), b.y()) - 4,
                              std::max(a.x(), b.x()) + 4, std::max(a.y(), b.y()) + 4});
    }
}

void Interaction::damage_badge(const Pointer& p) {
    server_.damage_table({p.at.x(), p.at.y(), p.at.x() + 200, p.at.y() + 24 + badge_height});
}

void Interaction::device_going(wlr_input_device* device) {
    const auto it = pointers_.find(device);
    if (it == pointers_.end()) return;
    if (it->second.gesture) server_.operations.hold_undo(it->second.gesture->bubble, false);
    close(it->second);
    damage_badge(it->second);
    pointers_.erase(it);
}

nlohmann::json Interaction::status() const {
    nlohmann::json pointers = nlohmann::json::array();
    for (const auto& [key, p] : pointers_) {
        nlohmann::json entry = {{"pointer", p.label},
                                {"mode", mode_name(p.mode)},
                                {"x", p.at.x()},
                                {"y", p.at.y()},
                                {"gesture", p.gesture.has_value()},
                                {"marked", p.marked},
                                {"stroke", p.stroke ? p.stroke->size() : 0}};
        if (p.touching) entry["touching"] = *p.touching;
        if (p.menu)
            entry["menu"] = {{"x", p.menu->centre().x()}, {"y", p.menu->centre().y()},
                             {"up", p.menu->up()},        {"shown", p.menu_shown},
                             {"path", p.menu->path()},    {"items", nlohmann::json::array()}};
        if (p.menu)
            for (const auto& i : p.menu->items()) entry["menu"]["items"].push_back(i.label);
        pointers.push_back(entry);
    }
    return {{"pointers", pointers},
            {"menus_opened", menus_opened_},
            {"menus_drawn", menus_drawn_},
            {"marks", marks_}};
}

void Interaction::prepare() {
    for (auto& [key, p] : pointers_) {
        if (p.menu && p.menu_shown) p.menu->prepare(server_.renderer);
        if (p.mode != Mode::navigate && !badges_.count(p.mode))
            badges_[p.mode] = make_badge(server_.renderer, mode_name(p.mode));
    }
}

void Interaction::render(Output& output, const pixman_region32_t& damage) {
    wlr_renderer* r = server_.renderer;
    const warp::Similarity to_output = output.table_to_output();
    for (const auto& [key, p] : pointers_) {
        if (p.menu && p.menu_shown && p.menu->texture()) {
            const warp::Rect box = p.menu->bounds();
            render::draw_overlay(r, output.wlr, to_output, p.menu->texture(), {box.x0, box.y0},
                                 damage);
        }
        if (p.stroke) {
            // The curve as it is traced or drawn: dots along it, every few pixels.
            const float traced[4] = {0.3f, 0.8f, 1.0f, 1.0f};
            const float drawn[4] = {((annotation_rgb >> 16) & 0xff) / 255.0f,
                                    ((annotation_rgb >> 8) & 0xff) / 255.0f,
                                    (annotation_rgb & 0xff) / 255.0f, 1.0f};
            render::draw_dots(r, output.wlr, to_output, *p.stroke, p.stroke_on ? drawn : traced,
                              damage);
        }
        if (p.gesture && p.mode == Mode::freeform) {
            // The shape the drag gives so far, over its reduced-grid preview.
            const Bubble* b = server_.find_bubble(p.gesture->bubble);
            if (b && b->previewing()) {
                std::vector<warp::Vec2> dots;
                const warp::Similarity m = b->content_to_table();
                for (const warp::Vec2& q : b->warp().S.points()) dots.push_back(m.apply(q));
                const float colour[4] = {0.3f, 0.8f, 1.0f, 1.0f};
                render::draw_dots(r, output.wlr, to_output, dots, colour, damage);
            }
        }
        for (uint32_t id : p.marked) {
            // A marked bubble: dots along its outline, every 12 pixels or so.
            const Bubble* b = server_.find_bubble(id);
            if (!b || !b->has_warp()) continue;
            const warp::Polygon& outline = b->outline_table();
            std::vector<warp::Vec2> dots;
            for (size_t i = 0; i < outline.size(); ++i) {
                const warp::Vec2 &a = outline[i], &c = outline[(i + 1) % outline.size()];
                const int steps = std::max(1, int((c - a).norm() / 12));
                for (int k = 0; k < steps; ++k) dots.push_back(a + (c - a) * (double(k) / steps));
            }
            const float colour[4] = {1.0f, 0.55f, 0.1f, 1.0f};
            render::draw_dots(r, output.wlr, to_output, dots, colour, damage);
        }
        const auto badge = badges_.find(p.mode);
        if (p.mode != Mode::navigate && badge != badges_.end() && badge->second)
            render::draw_overlay(r, output.wlr, to_output, badge->second, p.at + warp::Vec2(16, 22),
                                 damage);
    }
}

} // namespace bubbles
