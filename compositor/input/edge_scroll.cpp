#include "edge_scroll.hpp"

#include "compositor/server.hpp"

namespace bubbles {

namespace {

constexpr double edge_width = 16;     // table pixels inside the outline
constexpr double dwell_seconds = 0.4; // resting there this long starts scrolling
constexpr double speed = 400;         // content pixels per second
constexpr int tick_ms = 33;

} // namespace

EdgeScroll::EdgeScroll(Server& server)
    : server_(server)
    , timer_(server.loop, [this] { tick(); }) {}

bool EdgeScroll::in_edge(const warp::Vec2& table, const Bubble& bubble,
                         const ContentHit& hit) const {
    if (!bubble.has_warp() || hit.region != BubbleRegion::context) return false;
    return warp::distance_to_boundary(bubble.outline_table(), table) < edge_width;
}

void EdgeScroll::pointer_at(const warp::Vec2& table, const Bubble* bubble, const ContentHit& hit) {
    pointer_ = table;
    if (!server_.config.edge_scroll || !bubble || !in_edge(table, *bubble, hit)) {
        stop();
        return;
    }
    if (target_ == bubble->id()) return; // still at the edge: keep going
    target_ = bubble->id();
    since_ = last_ = std::chrono::steady_clock::now();
    timer_.arm(tick_ms);
}

void EdgeScroll::stop() {
    target_.reset();
    timer_.disarm();
}

void EdgeScroll::tick() {
    const Bubble* b = target_ ? server_.find_bubble(*target_) : nullptr;
    const ContentHit hit = b ? b->hit(pointer_) : ContentHit{};
    if (!b || !in_edge(pointer_, *b, hit)) {
        stop();
        return;
    }
    const auto now = std::chrono::steady_clock::now();
    const double dt = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    if (std::chrono::duration<double>(now - since_).count() >= dwell_seconds) {
        // The content under the pointer slides towards the middle of S.
        const warp::Vec2 towards = b->geometry().S.centroid() - hit.content;
        const warp::Vec2 before = b->geometry().focus_offset;
        if (towards.norm() > 1e-9 &&
            !server_.operations.focus(*target_, towards.normalized() * speed * std::min(dt, 0.1))) {
            server_.damage_bubble(*b);
            // At the end of the content the offset stops changing: so does the scrolling.
            if (b->geometry().focus_offset == before) {
                stop();
                return;
            }
        }
    }
    timer_.arm(tick_ms);
}

} // namespace bubbles
