#include "edge_scroll.hpp"

#include "compositor/server.hpp"

#include <algorithm>
#include <cmath>

namespace bubbles {

namespace {

constexpr double edge_width = 16;    // table pixels inside the outline
constexpr double ease_seconds = 0.5; // from standing still to full speed
constexpr double rest_radius = 8;    // table pixels the pointer moves off a click to leave it
constexpr double dwell_radius = 4;   // a pointer that moves more than this is not resting
constexpr int tick_ms = 16;

double seconds(std::chrono::steady_clock::duration d) {
    return std::chrono::duration<double>(d).count();
}

} // namespace

EdgeScroll::EdgeScroll(Server& server)
    : server_(server)
    , timer_(server.loop, [this] { tick(); }) {}

bool EdgeScroll::in_edge(const warp::Vec2& table, const Bubble& bubble,
                         const ContentHit& hit) const {
    if (!bubble.has_warp() || hit.region != BubbleRegion::context) return false;
    return warp::distance_to_boundary(bubble.outline_table(), table) < edge_width;
}

bool EdgeScroll::held_off(const Bubble& bubble) const {
    return buttons_ > 0 || rest_.has_value() || !bubble.content().popups().empty();
}

warp::Rect EdgeScroll::covering_offsets(const warp::BubbleGeometry& g) {
    // The content covers [f, f + size] of the mesh's frame; S's box is covered while
    // f ≤ S.min and f + size ≥ S.max.
    const warp::Rect s = warp::bounding_box(g.S.points());
    const double ax = s.x1 - g.content_w, ay = s.y1 - g.content_h;
    return {std::min(s.x0, ax), std::min(s.y0, ay), std::max(s.x0, ax), std::max(s.y0, ay)};
}

void EdgeScroll::pointer_at(const warp::Vec2& table, const Bubble* bubble, const ContentHit& hit) {
    pointer_ = table;
    if (rest_ && (table - *rest_).norm() > rest_radius) rest_.reset();
    // Moving toward the edge: nearer the outline than at the last motion on the same bubble.
    bool toward = false;
    if (bubble && bubble->has_warp()) {
        const double distance = warp::distance_to_boundary(bubble->outline_table(), table);
        toward = last_bubble_ == bubble->id() && distance < last_distance_ - 0.25;
        last_bubble_ = bubble->id();
        last_distance_ = distance;
    } else {
        last_bubble_.reset();
    }
    if (!server_.config.edge_scroll || !bubble || !in_edge(table, *bubble, hit)) {
        stop();
        return;
    }
    // Onto the edge of another bubble: what was under way on the first one ends there.
    if (target_ && *target_ != bubble->id()) stop();
    const auto now = std::chrono::steady_clock::now();
    if (target_ == bubble->id()) {
        // Once scrolling, the pointer may wander along the edge; before, it must rest.
        if (!scrolling_ && (table - dwell_at_).norm() > dwell_radius) {
            if (!toward) {
                stop();
                return;
            }
            since_ = now;
            dwell_at_ = table;
        }
        return;
    }
    // Come to the edge from inside, not landed there from outside the bubble or by a click.
    if (!toward) return;
    target_ = bubble->id();
    since_ = last_ = now;
    dwell_at_ = table;
    timer_.arm(tick_ms);
}

void EdgeScroll::button(bool pressed) {
    if (pressed) {
        ++buttons_;
        stop();
        return;
    }
    buttons_ = std::max(0, buttons_ - 1);
    rest_ = pointer_;
}

void EdgeScroll::stop() {
    if (target_ && scrolled_) server_.operations.hold_undo(*target_, false);
    target_.reset();
    scrolled_ = scrolling_ = false;
    timer_.disarm();
}

const char* EdgeScroll::state() const {
    return !target_ ? "idle" : scrolling_ ? "scrolling" : "dwelling";
}

void EdgeScroll::tick() {
    const Bubble* b = target_ ? server_.find_bubble(*target_) : nullptr;
    const ContentHit hit = b ? b->hit(pointer_) : ContentHit{};
    if (!b || !server_.config.edge_scroll || !in_edge(pointer_, *b, hit)) {
        stop();
        return;
    }
    const auto now = std::chrono::steady_clock::now();
    if (held_off(*b)) {
        // A tooltip or menu of the window is up, or the pointer rests where it clicked: the
        // user works a control there. The dwell starts over once nothing holds it off.
        if (scrolling_) {
            stop();
            return;
        }
        since_ = last_ = now;
        timer_.arm(tick_ms);
        return;
    }
    const double dt = std::min(seconds(now - last_), 0.1);
    last_ = now;
    const double waited = seconds(now - since_) - server_.config.edge_scroll_dwell;
    if (waited >= 0) {
        scrolling_ = true;
        const double ease = std::min(1.0, waited / ease_seconds);
        const double speed = server_.config.edge_scroll_speed * ease * ease * (3 - 2 * ease);
        // The content under the pointer slides into S, as far as the content
        // still covers S (an offset already beyond that, set by hand, only comes back).
        const warp::BubbleGeometry& g = b->geometry();
        // Toward the nearest point of S (at the left edge the content slides right, not also
        // down, as it would toward S's middle).
        const warp::Vec2 towards =
            warp::nearest_boundary_point(g.S.points(), hit.content) - hit.content;
        const warp::Vec2 f = g.focus_offset;
        const warp::Rect ok = covering_offsets(g);
        warp::Vec2 next = f;
        if (towards.norm() > 1e-9) next += towards.normalized() * speed * dt;
        next = {std::clamp(next.x(), std::min(f.x(), ok.x0), std::max(f.x(), ok.x1)),
                std::clamp(next.y(), std::min(f.y(), ok.y0), std::max(f.y(), ok.y1))};
        const warp::Vec2 step = next - f;
        if (ease >= 1 && step.norm() < 1e-9) {
            // At the end of the content's way: the scrolling is over.
            stop();
            return;
        }
        if (step.norm() > 0) {
            const uint32_t id = *target_;
            if (!scrolled_) server_.operations.hold_undo(id, true);
            scrolled_ = true;
            // Operations take the change in the bubble's local frame.
            const warp::Similarity& m = g.content_to_local;
            if (server_.operations.focus(id, m.apply(step) - m.apply(warp::Vec2::Zero()))) {
                stop();
                return;
            }
            server_.damage_bubble(*b);
        }
    }
    timer_.arm(tick_ms);
}

} // namespace bubbles
