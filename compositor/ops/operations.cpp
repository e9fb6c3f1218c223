#include "operations.hpp"

#include "compositor/bubble/bubble.hpp"
#include "compositor/bubble/light.hpp"
#include "compositor/layout/table_layout.hpp"
#include "compositor/sensing/sensing_feed.hpp"
#include "compositor/server.hpp"
#include "compositor/util/spawn.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unistd.h>

namespace bubbles {

namespace {

bool finite(const warp::Vec2& p) {
    return std::isfinite(p.x()) && std::isfinite(p.y());
}

// The distinct bubbles of a list of ids, or the error for the first unknown one.
OpError resolve(Server& server, const std::vector<uint32_t>& ids, std::vector<Bubble*>& out) {
    if (ids.empty()) return "at least one bubble id is needed";
    for (uint32_t id : ids) {
        Bubble* b = server.find_bubble(id);
        if (!b) return "no bubble " + std::to_string(id);
        if (std::find(out.begin(), out.end(), b) == out.end()) out.push_back(b);
    }
    return std::nullopt;
}

} // namespace

Bubble* Operations::find(uint32_t id, OpError& error) const {
    Bubble* b = server_.find_bubble(id);
    if (!b)
        error = "no bubble " + std::to_string(id);
    else if (!b->has_warp())
        error = "bubble " + std::to_string(id) + " has no content yet";
    return b && b->has_warp() ? b : nullptr;
}

template <typename F> OpError Operations::on(uint32_t id, F&& operation) {
    OpError error;
    Bubble* b = find(id, error);
    return b ? operation(*b) : error;
}

OpError Operations::reshape(Bubble& b, const warp::BubbleGeometry& g, const warp::WarpParams& p) {
    const warp::Rect before = server_.damage_extent(b);
    Bubble::State state = b.state();
    if (auto err = b.reshape(g, p)) return err->message;
    b.remember(std::move(state));
    server_.layout_changed();
    server_.damage_table(before);
    server_.damage_bubble(b);
    return std::nullopt;
}

OpError Operations::repose(Bubble& b, const warp::Similarity& pose) {
    const warp::Rect before = server_.damage_extent(b);
    b.remember(b.state());
    b.set_pose(pose);
    server_.layout_changed();
    server_.damage_table(before);
    server_.damage_bubble(b);
    return std::nullopt;
}

OpError Operations::edit(uint32_t id, const warp::Vec2& L0, const warp::Vec2& Lt) {
    return on(id, [&](Bubble& b) -> OpError {
        if (!finite(L0) || !finite(Lt)) return "the drag's points must be finite numbers";
        const warp::Similarity to_content = b.content_to_table().inverse();
        const warp::BubbleGeometry& g = b.geometry();
        auto S = warp::freeform_commit(g.S, to_content.apply(L0), to_content.apply(Lt), g.R);
        if (!S) return "the edited shape is refused: " + S.error().message;
        warp::BubbleGeometry next = g;
        next.S = std::move(*S);
        return reshape(b, next, b.params());
    });
}

OpError Operations::edit_preview(uint32_t id, const warp::Vec2& L0, const warp::Vec2& Lt) {
    return on(id, [&](Bubble& b) -> OpError {
        if (!finite(L0) || !finite(Lt)) return "the drag's points must be finite numbers";
        const warp::Similarity to_content = b.content_to_table().inverse();
        const warp::BubbleGeometry& g = b.geometry();
        auto S = warp::Shape::make_inside(
            warp::freeform_preview(g.S, to_content.apply(L0), to_content.apply(Lt)), g.R);
        if (!S) return "the previewed shape is refused: " + S.error().message;
        // Half the nodes both ways: a quarter of the solve, quick enough for every motion.
        warp::WarpParams reduced = b.params();
        reduced.field_M = std::max(reduced.field_M / 2, 20);
        reduced.field_N = std::max(reduced.field_N / 2, 15);
        reduced.grid_W = std::max(reduced.grid_W / 2, 8);
        reduced.grid_H = std::max(reduced.grid_H / 2, 6);
        const warp::Rect before = server_.damage_extent(b);
        if (auto err = b.preview(*S, reduced)) return err->message;
        server_.damage_table(before);
        server_.damage_bubble(b);
        return std::nullopt;
    });
}

void Operations::end_preview(uint32_t id) {
    Bubble* b = server_.find_bubble(id);
    if (!b || !b->previewing()) return;
    const warp::Rect before = server_.damage_extent(*b);
    b->end_preview();
    server_.damage_table(before);
    server_.damage_bubble(*b);
}

OpError Operations::set_shape(uint32_t id, const warp::Polygon& points) {
    return on(id, [&](Bubble& b) -> OpError {
        if (points.size() > max_shape_points)
            return "a shape has at most " + std::to_string(max_shape_points) + " points, not " +
                   std::to_string(points.size());
        auto S = warp::Shape::make_inside(points, b.geometry().R);
        if (!S) return "the shape is refused: " + S.error().message;
        warp::BubbleGeometry next = b.geometry();
        next.S = std::move(*S);
        return reshape(b, next, b.params());
    });
}

OpError Operations::align(uint32_t id, const warp::Alignment& a) {
    return on(id, [&](Bubble& b) -> OpError {
        auto g = warp::align_rectangle(b.geometry(), a);
        if (!g) return "the alignment is refused: " + g.error().message;
        return reshape(b, *g, b.params());
    });
}

OpError Operations::focus(uint32_t id, const warp::Vec2& d) {
    return on(id, [&](Bubble& b) -> OpError {
        if (!finite(d)) return "the focus change must be finite numbers";
        const warp::BubbleGeometry next = warp::change_focus(b.geometry(), warp::Vec2::Zero(), d);
        return reshape(b, next, b.params());
    });
}

OpError Operations::set_vdelta(uint32_t id, double V_delta) {
    return on(id, [&](Bubble& b) -> OpError {
        if (!(std::isfinite(V_delta) && V_delta >= warp::min_V_delta &&
              V_delta <= warp::max_V_delta))
            return "V_delta must be a number from 0.0001 to 1000000";
        warp::WarpParams p = b.params();
        p.V_delta = V_delta;
        return reshape(b, b.geometry(), p);
    });
}

OpError Operations::set_ddelta(uint32_t id, double D_delta) {
    return on(id, [&](Bubble& b) -> OpError {
        if (!(std::isfinite(D_delta) && D_delta > 0 && D_delta <= 1e6))
            return "D_delta must be a number above 0 and at most 1000000 (content pixels)";
        warp::WarpParams p = b.params();
        p.D_delta = D_delta;
        return reshape(b, b.geometry(), p);
    });
}

OpError Operations::set_mode(uint32_t id, const std::string& mode) {
    return on(id, [&](Bubble& b) -> OpError {
        const auto m = warp::parse_context_mode(mode);
        if (!m) return "unknown mode '" + mode + "' (potential, distance or convex)";
        if (*m == warp::ContextMode::convex && !b.geometry().S.is_convex())
            return "convex mode needs a convex focus shape";
        warp::WarpParams p = b.params();
        p.mode = *m;
        return reshape(b, b.geometry(), p);
    });
}

OpError Operations::move(uint32_t id, const warp::Vec2& to) {
    return on(id, [&](Bubble& b) -> OpError {
        if (!finite(to)) return "the place must be finite numbers";
        const warp::Vec2 centre = b.content_to_table().apply(b.geometry().S.centroid());
        warp::Similarity pose = b.pose();
        pose.translation += to - centre;
        return repose(b, pose);
    });
}

OpError Operations::rotate(uint32_t id, double degrees) {
    return on(id, [&](Bubble& b) -> OpError {
        if (!std::isfinite(degrees)) return "the angle must be a finite number";
        const warp::Vec2 centre = b.content_to_table().apply(b.geometry().S.centroid());
        const warp::Similarity turn{1, degrees * std::numbers::pi / 180, warp::Vec2::Zero()};
        warp::Similarity about = turn;
        about.translation = centre - turn.apply(centre);
        return repose(b, about.compose(b.pose()));
    });
}

OpError Operations::scale(uint32_t id, double factor) {
    return on(id, [&](Bubble& b) -> OpError {
        if (!(std::isfinite(factor) && factor > 0)) return "the factor must be a number above 0";
        const double result = b.pose().scale * factor;
        if (result < 0.1 || result > 10) return "a bubble's scale stays between 0.1 and 10";
        const warp::Vec2 centre = b.content_to_table().apply(b.geometry().S.centroid());
        warp::Similarity grow{factor, 0, warp::Vec2::Zero()};
        grow.translation = centre - grow.apply(centre);
        return repose(b, grow.compose(b.pose()));
    });
}

namespace {

OpError layout_off(const Server& server) {
    if (server.table_layout && server.table_layout->enabled()) return std::nullopt;
    return "the layout engine is off (the configuration's 'layout off')";
}

} // namespace

OpError Operations::aspect(uint32_t id, double ratio) {
    return on(id, [&](Bubble& b) -> OpError {
        if (!(std::isfinite(ratio) && ratio >= 0.1 && ratio <= 10))
            return "an aspect ratio is a number from 0.1 to 10";
        if (!b.content().surface())
            return "bubble " + std::to_string(id) + " has no window to reshape";
        const wlr_box geo = b.content().geometry();
        const double area = double(geo.width) * geo.height;
        const int w = static_cast<int>(std::lround(std::sqrt(area * ratio)));
        const int h = static_cast<int>(std::lround(std::sqrt(area / ratio)));
        if (w < 16 || h < 16) return "the window would be too small";
        b.content().configure(w, h);
        return std::nullopt;
    });
}

OpError Operations::push(uint32_t id, const warp::Vec2& velocity) {
    return on(id, [&](Bubble& b) -> OpError {
        if (!finite(velocity)) return "the velocity must be finite numbers";
        if (auto off = layout_off(server_)) return off;
        server_.table_layout->push(b, velocity);
        return std::nullopt;
    });
}

OpError Operations::group(const std::vector<uint32_t>& ids) {
    if (ids.size() < 2) return "a group needs two bubbles at least";
    for (size_t i = 0; i < ids.size(); ++i) {
        OpError error;
        if (!find(ids[i], error)) return error;
        if (std::find(ids.begin(), ids.begin() + static_cast<std::ptrdiff_t>(i), ids[i]) !=
            ids.begin() + static_cast<std::ptrdiff_t>(i))
            return "bubble " + std::to_string(ids[i]) + " is named twice";
    }
    if (auto off = layout_off(server_)) return off;
    server_.table_layout->group(ids);
    server_.save_layout_soon();
    return std::nullopt;
}

OpError Operations::ungroup(uint32_t id) {
    return on(id, [&](Bubble& b) -> OpError {
        if (auto off = layout_off(server_)) return off;
        if (server_.table_layout->group_of(b.id()).empty())
            return "bubble " + std::to_string(b.id()) + " is in no group";
        server_.table_layout->ungroup(b.id());
        server_.save_layout_soon();
        return std::nullopt;
    });
}

OpError Operations::drag(uint32_t id, const warp::Vec2& translation) {
    return on(id, [&](Bubble& b) -> OpError {
        if (!finite(translation)) return "the place must be finite numbers";
        warp::Similarity pose = b.pose();
        pose.translation = translation;
        if (!layout_off(server_)) {
            server_.table_layout->drag(b, pose);
            return std::nullopt;
        }
        server_.damage_bubble(b);
        b.set_pose(pose);
        server_.damage_bubble(b);
        return std::nullopt;
    });
}

OpError Operations::drop(uint32_t id) {
    return on(id, [&](Bubble& b) -> OpError {
        if (!layout_off(server_)) server_.table_layout->release(b);
        server_.save_layout_soon();
        return std::nullopt;
    });
}

OpError Operations::pin(uint32_t id, bool pinned) {
    return on(id, [&](Bubble& b) -> OpError {
        if (auto off = layout_off(server_)) return off;
        server_.table_layout->set_pinned(b, pinned);
        server_.save_layout_soon();
        return std::nullopt;
    });
}

OpError Operations::load_obstacles(const std::string& path) {
    if (!server_.table_layout) return "the layout engine is not running";
    std::string error;
    auto mask = sensing::load_obstacle_mask(path, server_.table_box(), error);
    if (!mask) return error;
    server_.table_layout->set_obstacles(*mask);
    return std::nullopt;
}

OpError Operations::clear_obstacles() {
    if (!server_.table_layout) return "the layout engine is not running";
    server_.table_layout->set_obstacles({});
    return std::nullopt;
}

OpError Operations::plain(uint32_t id) {
    return on(id, [&](Bubble& b) -> OpError {
        // A fullscreen or maximised window leaves that state: its size and place again.
        return b.filled() ? fill(id, WindowFill::none) : toggle_plain(b);
    });
}

OpError Operations::toggle_plain(Bubble& b) {
    const warp::Rect before = server_.damage_extent(b);
    if (auto& back = b.plain_before()) {
        Bubble::State state = std::move(*back);
        back.reset();
        b.restore(std::move(state));
    } else {
        const warp::BubbleGeometry& g = b.geometry();
        const double w = g.content_w, h = g.content_h;
        const warp::BubbleGeometry plain = plain_geometry(w, h, b.params());
        const warp::Vec2 centre = b.content_to_table().apply(g.S.centroid());
        Bubble::State state = b.state();
        if (auto err = b.reshape(plain, b.params())) return err->message;
        b.set_pose({1, 0, centre - warp::Vec2(w / 2, h / 2)});
        b.plain_before() = std::move(state);
    }
    server_.raise(b);
    server_.layout_changed();
    server_.damage_table(before);
    server_.damage_bubble(b);
    return std::nullopt;
}

OpError Operations::fill(uint32_t id, WindowFill fill) {
    return on(id, [&](Bubble& b) -> OpError {
        auto& filled = b.filled();
        Content& c = b.content();
        if (fill == WindowFill::none) {
            c.set_window_state(false, false);
            if (!filled) return std::nullopt;
            const Bubble::Filled was = *filled;
            filled.reset();
            c.configure(was.width, was.height);
            if (server_.table_layout && !was.was_pinned) server_.table_layout->set_pinned(b, false);
            return b.is_plain() ? toggle_plain(b) : std::nullopt;
        }
        const warp::Vec2 centre = b.content_to_table().apply(b.geometry().S.centroid());
        const warp::Rect box =
            fill == WindowFill::output ? server_.output_box_at(centre) : server_.usable_box();
        if (!filled) {
            const wlr_box geo = c.geometry();
            filled = Bubble::Filled{fill, geo.width, geo.height,
                                    server_.table_layout && server_.table_layout->pinned(b.id())};
        }
        filled->fill = fill;
        if (!b.is_plain())
            if (OpError error = toggle_plain(b)) return error;
        const warp::Rect before = server_.damage_extent(b);
        b.set_pose({1, 0, {box.x0, box.y0}});
        // The layout engine would push it back inside the table, ring and all: it stays.
        if (server_.table_layout) server_.table_layout->set_pinned(b, true);
        c.set_window_state(fill == WindowFill::output, fill == WindowFill::table);
        c.configure(int(box.width()), int(box.height()));
        server_.raise(b);
        server_.layout_changed();
        server_.damage_table(before);
        server_.damage_bubble(b);
        return std::nullopt;
    });
}

OpError Operations::raise(uint32_t id) {
    return on(id, [&](Bubble& b) -> OpError {
        server_.raise(b);
        return std::nullopt;
    });
}

OpError Operations::lower(uint32_t id) {
    return on(id, [&](Bubble& b) -> OpError {
        server_.lower(b);
        return std::nullopt;
    });
}

OpError Operations::clone(uint32_t id, const std::optional<warp::Vec2>& at, uint32_t& new_id) {
    return on(id, [&](Bubble& b) -> OpError {
        if (at && !finite(*at)) return "the place must be finite numbers";
        Bubble* copy = server_.clone_bubble(b);
        new_id = copy->id();
        const warp::Vec2 centre = b.content_to_table().apply(b.geometry().S.centroid());
        const warp::Vec2 target = at ? *at : centre + warp::Vec2(60, 60);
        move(new_id, target);
        return std::nullopt;
    });
}

OpError Operations::remove(const std::vector<uint32_t>& ids) {
    std::vector<Bubble*> doomed;
    if (OpError error = resolve(server_, ids, doomed)) return error;
    for (Bubble* b : doomed) {
        Content& content = b->content();
        const bool last = server_.bubbles_showing(content) == 1;
        server_.remove_bubble(*b);
        if (last && (server_.config.close_with_last_bubble || !content.keeps_without_bubble()))
            content.close();
        else if (last)
            server_.hide_content(content);
    }
    return std::nullopt;
}

OpError Operations::cut(const std::vector<uint32_t>& ids) {
    std::vector<Bubble*> bubbles;
    if (OpError error = resolve(server_, ids, bubbles)) return error;
    for (size_t k = 0; k < bubbles.size(); ++k) server_.cut_bubble(*bubbles[k], k == 0);
    return std::nullopt;
}

OpError Operations::paste(const std::optional<warp::Vec2>& at, std::vector<uint32_t>& new_ids) {
    if (at && !finite(*at)) return "the place must be finite numbers";
    const auto& buffer = server_.cut_buffer();
    if (buffer.empty()) return "the cut buffer is empty";
    // The first bubble goes to `at`, the others keep their places relative to it.
    const auto centre = [](const Bubble& b) {
        return b.content_to_table().apply(b.geometry().S.centroid());
    };
    warp::Vec2 shift = warp::Vec2::Zero();
    if (at && buffer.front()->has_warp()) shift = *at - centre(*buffer.front());
    for (const auto& template_bubble : buffer) {
        Bubble* copy = server_.clone_bubble(*template_bubble);
        new_ids.push_back(copy->id());
        if (copy->has_warp()) move(copy->id(), centre(*copy) + shift);
    }
    return std::nullopt;
}

namespace {

OpError check_light(std::optional<uint32_t> rgb, std::optional<double> intensity) {
    if (rgb && *rgb > 0xffffff) return "a colour is 0xRRGGBB, at most 16777215";
    if (intensity && !(std::isfinite(*intensity) && *intensity >= 0 && *intensity <= 1))
        return "an intensity is a number from 0 to 1";
    return std::nullopt;
}

} // namespace

OpError Operations::light_new(uint32_t rgb, double intensity, const std::optional<warp::Vec2>& at,
                              uint32_t& new_id) {
    if (OpError e = check_light(rgb, intensity)) return e;
    if (at && !finite(*at)) return "the place must be finite numbers";
    Bubble* b = server_.add_light(rgb, intensity);
    if (!b) return "a light could not be made";
    new_id = b->id();
    if (at) move(new_id, *at);
    return std::nullopt;
}

OpError Operations::light_set(uint32_t id, std::optional<uint32_t> rgb,
                              std::optional<double> intensity) {
    return on(id, [&](Bubble& b) -> OpError {
        auto* light = dynamic_cast<Light*>(&b.content());
        if (!light) return "bubble " + std::to_string(id) + " shows no light";
        if (OpError e = check_light(rgb, intensity)) return e;
        light->set(rgb.value_or(light->rgb()), intensity.value_or(light->intensity()));
        for (const auto& other : server_.bubbles())
            if (&other->content() == light) server_.damage_bubble(*other);
        return std::nullopt;
    });
}

OpError Operations::vnc_connect(const std::string& address, const std::string& password_file) {
    // bubble-vnc checks the address itself; here only what would make it an option or several
    // words is refused, so that the error comes back to whoever asked.
    if (address.empty() || address[0] == '-' || address.find_first_of(" \t\n") != std::string::npos)
        return "'" + address + "' is not a VNC server's HOST[:PORT]";
    std::vector<std::string> argv = {companion_program("bubble-vnc"), address};
    if (!password_file.empty()) {
        if (access(password_file.c_str(), R_OK) != 0)
            return "cannot read the password file " + password_file;
        argv.insert(argv.end(), {"--password-file", password_file});
    }
    if (!spawn_detached(argv)) return "bubble-vnc could not be started";
    return std::nullopt;
}

OpError Operations::sensing_calibrate(const std::string& path) {
    if (!server_.sensing) return "sensing is off";
    const std::string error = server_.sensing->calibrate(path);
    if (!error.empty()) return error;
    return std::nullopt;
}

OpError Operations::cycle(uint32_t id) {
    return on(id, [&](Bubble& b) -> OpError {
        const auto& bubbles = server_.bubbles();
        std::vector<Content*> contents;
        for (const auto& other : bubbles)
            if (std::find(contents.begin(), contents.end(), &other->content()) == contents.end())
                contents.push_back(&other->content());
        if (contents.size() < 2) return "there is no other content to show";
        const auto it = std::find(contents.begin(), contents.end(), &b.content());
        Content* next = it + 1 == contents.end() ? contents.front() : *(it + 1);
        const warp::Rect before = server_.damage_extent(b);
        b.set_content(*next);
        server_.damage_table(before);
        server_.damage_bubble(b);
        return std::nullopt;
    });
}

OpError Operations::swap(uint32_t a, uint32_t b) {
    OpError error;
    Bubble* first = find(a, error);
    if (!first) return error;
    Bubble* second = find(b, error);
    if (!second) return error;
    if (first == second) return "a bubble cannot swap with itself";
    Content& ca = first->content();
    Content& cb = second->content();
    for (Bubble* x : {first, second}) server_.damage_bubble(*x);
    first->set_content(cb);
    second->set_content(ca);
    for (Bubble* x : {first, second}) server_.damage_bubble(*x);
    return std::nullopt;
}

OpError Operations::undo(uint32_t id) {
    return on(id, [&](Bubble& b) -> OpError {
        const warp::Rect before = server_.damage_extent(b);
        if (!b.undo()) return "bubble " + std::to_string(id) + " has nothing to undo";
        server_.damage_table(before);
        server_.damage_bubble(b);
        return std::nullopt;
    });
}

void Operations::hold_undo(uint32_t id, bool held) {
    if (Bubble* b = server_.find_bubble(id)) b->hold_undo(held);
}

OpError Operations::annotate(uint32_t id, const warp::Polygon& stroke, uint32_t rgb, double width) {
    return on(id, [&](Bubble& b) -> OpError {
        if (stroke.size() > max_shape_points)
            return "a stroke has at most " + std::to_string(max_shape_points) + " points";
        if (!(std::isfinite(width) && width > 0 && width <= 100))
            return "the stroke width must be above 0 and at most 100";
        warp::Polygon content;
        for (const auto& p : stroke) {
            if (!finite(p)) return "the stroke's points must be finite numbers";
            const ContentHit h = b.hit(p);
            if (h.region != BubbleRegion::none) content.push_back(h.surface);
        }
        if (content.size() < 2) return "the stroke does not cross the bubble";
        server_.annotations_of(b.content()).add(std::move(content), rgb & 0xffffffu, width);
        server_.layout_changed();
        for (const auto& other : server_.bubbles())
            if (&other->content() == &b.content()) server_.damage_bubble(*other);
        return std::nullopt;
    });
}

OpError Operations::clear_annotations(uint32_t id) {
    return on(id, [&](Bubble& b) -> OpError {
        if (Annotations* notes = server_.find_annotations(b.content())) notes->clear();
        server_.layout_changed();
        for (const auto& other : server_.bubbles())
            if (&other->content() == &b.content()) server_.damage_bubble(*other);
        return std::nullopt;
    });
}

OpError Operations::instantiate(const warp::Polygon& curve, uint32_t& new_id) {
    if (curve.size() > max_shape_points)
        return "a curve has at most " + std::to_string(max_shape_points) + " points";
    for (const auto& p : curve)
        if (!finite(p)) return "the curve's points must be finite numbers";
    auto traced = warp::Shape::make(curve);
    if (!traced) return "the curve is refused: " + traced.error().message;
    // The next unassigned content, else a light (paper 6.3).
    Bubble* b = nullptr;
    Content* content = server_.take_hidden_content();
    if (content) {
        b = server_.add_bubble(*content, false);
        if (!b->has_warp()) {
            server_.remove_bubble(*b);
            server_.hide_content(*content);
            return "the content has no size yet";
        }
    } else {
        b = server_.add_light(0xffffff, 1.0);
        if (!b) return "a light could not be made";
        content = &b->content();
    }
    new_id = b->id();
    // The content fills R: scaled so that it covers the enlarged box, centred on it.
    const warp::Rect box = traced->bounds();
    const double mx = box.width() / 10, my = box.height() / 10;
    const warp::Rect R{box.x0 - mx, box.y0 - my, box.x1 + mx, box.y1 + my};
    const warp::BubbleGeometry& g = b->geometry();
    warp::Similarity pose;
    pose.scale = std::max(R.width() / g.content_w, R.height() / g.content_h);
    pose.translation = R.center() - pose.scale * warp::Vec2(g.content_w / 2, g.content_h / 2);
    const warp::Similarity to_content = pose.inverse();
    warp::Polygon S;
    for (const auto& p : traced->points()) S.push_back(to_content.apply(p));
    b->set_pose(pose);
    if (OpError error = set_shape(new_id, S)) {
        // Nothing changes: the bubble goes and the content is unassigned again.
        server_.remove_bubble(*b);
        server_.hide_content(*content);
        new_id = 0;
        return error;
    }
    return std::nullopt;
}

} // namespace bubbles
