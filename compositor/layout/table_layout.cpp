#include "table_layout.hpp"

#include "bubble/bubble.hpp"
#include "server.hpp"
#include "shell/layer_shell.hpp"

#include <algorithm>
#include <cmath>

namespace bubbles {

namespace {

constexpr int tick_ms = 16;   // how often the main loop looks in while anything moves
constexpr int max_steps = 12; // per tick: a loop that stalled does not make bubbles jump

warp::Polygon body_outline(const Bubble& b) {
    warp::Polygon out;
    const warp::Similarity& pose = b.pose();
    const double c = std::cos(-pose.angle), s = std::sin(-pose.angle);
    for (const warp::Vec2& p : b.outline_table()) {
        const warp::Vec2 d = p - pose.translation;
        out.emplace_back(c * d.x() - s * d.y(), s * d.x() + c * d.y());
    }
    return out;
}

layout::BodyPose body_pose(const Bubble& b) {
    return {b.pose().translation, b.pose().angle};
}

} // namespace

TableLayout::TableLayout(Server& server)
    : server_(server)
    , timer_(server.loop, [this] { tick(); }) {
    configure();
}

void TableLayout::configure() {
    const LayoutConfig& c = server_.config.layout;
    layout::LayoutParams p = engine_.params();
    p.damping = c.damping;
    p.margin = c.margin;
    p.bond_length = c.bond_length;
    p.bond_frequency = c.bond_frequency;
    p.bond_damping = c.bond_damping;
    const bool margin_changed = p.margin != engine_.params().margin;
    engine_.set_params(p);
    enabled_ = c.enabled;
    auto_fit_ = c.auto_fit;
    if (margin_changed && !mask_.empty()) set_obstacles(mask_);
    wake();
}

void TableLayout::wake() {
    if (!enabled_ || running_) return;
    running_ = true;
    last_tick_ = std::chrono::steady_clock::now();
    backlog_ = 0;
    timer_.arm(1);
}

void TableLayout::set_obstacles(const sensing::ObstacleMask& mask) {
    mask_ = mask;
    engine_.set_obstacles(
        mask.empty() ? nullptr
                     : std::make_shared<layout::ObstacleField>(mask, engine_.params().margin));
    fitted_.clear();
    server_.damage_whole();
    if (auto_fit_) grow_back();
    wake();
}

bool TableLayout::sync() {
    bool changed = false;
    const warp::Rect table = server_.table_box();
    if (table.valid() && (table.x0 != engine_.table().x0 || table.y0 != engine_.table().y0 ||
                          table.x1 != engine_.table().x1 || table.y1 != engine_.table().y1)) {
        engine_.set_table(table);
        changed = true;
    }
    std::map<uint32_t, bool> present;
    for (const auto& b : server_.bubbles()) {
        if (!b->has_warp()) continue;
        present[b->id()] = true;
        auto it = synced_.find(b->id());
        if (it != synced_.end() && it->second.generation == b->generation()) continue;
        Synced now{b->generation(), body_outline(*b), body_pose(*b)};
        if (it == synced_.end() || !engine_.has_body(b->id())) {
            if (!engine_.set_body(b->id(), now.outline, now.pose)) continue;
        } else {
            if (now.outline.size() != it->second.outline.size() ||
                !std::equal(now.outline.begin(), now.outline.end(), it->second.outline.begin(),
                            [](const warp::Vec2& a, const warp::Vec2& c) {
                                return (a - c).squaredNorm() < 1e-6;
                            }))
                engine_.set_body(b->id(), now.outline, now.pose);
            if ((now.pose.position - it->second.pose.position).squaredNorm() > 1e-6 ||
                std::abs(now.pose.angle - it->second.pose.angle) > 1e-9)
                engine_.teleport(b->id(), now.pose);
        }
        synced_[b->id()] = std::move(now);
        changed = true;
    }
    for (auto it = synced_.begin(); it != synced_.end();) {
        if (present.count(it->first)) {
            ++it;
            continue;
        }
        engine_.remove_body(it->first);
        shrunk_.erase(it->first);
        it = synced_.erase(it);
        changed = true;
        fitted_.clear(); // its room may fit another
    }
    return changed;
}

void TableLayout::write_back() {
    for (const auto& b : server_.bubbles()) {
        auto it = synced_.find(b->id());
        if (it == synced_.end()) continue;
        const layout::BodyPose now = engine_.pose(b->id());
        if ((now.position - it->second.pose.position).squaredNorm() < 1e-4 &&
            std::abs(now.angle - it->second.pose.angle) < 1e-6)
            continue;
        warp::Similarity pose = b->pose();
        pose.translation = now.position;
        pose.angle = now.angle;
        server_.damage_bubble(*b);
        b->set_pose(pose);
        server_.damage_bubble(*b);
        it->second.pose = now;
        it->second.generation = b->generation();
        moved_ = true;
    }
}

void TableLayout::tick() {
    if (!enabled_) {
        running_ = false;
        return;
    }
    sync();
    const auto now = std::chrono::steady_clock::now();
    backlog_ += std::chrono::duration<double>(now - last_tick_).count();
    last_tick_ = now;
    const double dt = engine_.params().step;
    int n = 0;
    while (backlog_ >= dt && n < max_steps) {
        engine_.step();
        backlog_ -= dt;
        ++n;
        ++steps_;
    }
    if (n == max_steps) backlog_ = 0;
    write_back();
    if (auto_fit_) fit_crowded();
    if (engine_.at_rest()) {
        running_ = false;
        // Where the bubbles came to rest is the layout to keep.
        if (moved_) server_.save_layout_soon();
        moved_ = false;
        return;
    }
    timer_.arm(tick_ms);
}

void TableLayout::push(const Bubble& bubble, const warp::Vec2& velocity) {
    sync();
    engine_.push(bubble.id(), velocity);
    wake();
}

void TableLayout::group(const std::vector<uint32_t>& ids) {
    sync();
    engine_.group(ids);
    wake();
}

void TableLayout::ungroup(uint32_t id) {
    engine_.ungroup(id);
    wake();
}

void TableLayout::drag(const Bubble& bubble, const warp::Similarity& pose) {
    sync();
    engine_.drag(bubble.id(), {pose.translation, pose.angle});
    wake();
}

void TableLayout::release(const Bubble& bubble) {
    engine_.release(bubble.id());
    wake();
}

void TableLayout::set_pinned(const Bubble& bubble, bool pinned) {
    sync();
    engine_.set_pinned(bubble.id(), pinned);
    wake();
}

namespace {

warp::Polygon relative_outline(const Bubble& b, double factor) {
    warp::Polygon out = b.outline_table();
    for (warp::Vec2& p : out) p = (p - b.pose().translation) * factor;
    return out;
}

} // namespace

layout::RoomFinder TableLayout::finder_without(const Bubble* except, const warp::Rect& area) const {
    std::vector<warp::Polygon> others;
    for (const auto& b : server_.bubbles())
        if (b.get() != except && b->has_warp()) others.push_back(b->outline_table());
    return layout::RoomFinder(area, engine_.obstacles(), others);
}

void TableLayout::fit_crowded() {
    for (uint32_t id : engine_.crowded()) {
        if (std::find(fitted_.begin(), fitted_.end(), id) != fitted_.end()) continue;
        fitted_.push_back(id);
        const Bubble* b = server_.find_bubble(id);
        if (!b) continue;
        const layout::RoomFinder finder = finder_without(b, engine_.table());
        const auto fits = [&](double factor) {
            return finder.nearest(relative_outline(*b, factor), b->pose().translation).has_value();
        };
        // The largest factor (by bisection) at which the outline fits somewhere; the scale
        // operation's own limit is the floor.
        double lo = std::max(0.1 / b->pose().scale, 0.2), hi = 1;
        if (lo >= hi || !fits(lo)) continue;
        for (int i = 0; i < 6; ++i) {
            const double mid = (lo + hi) / 2;
            (fits(mid) ? lo : hi) = mid;
        }
        // A little smaller than just fitting, so that the simulation can settle it.
        const double factor = lo * 0.97;
        if (server_.operations.scale(id, factor)) continue;
        auto [it, fresh] = shrunk_.emplace(id, factor);
        if (!fresh) it->second *= factor;
    }
}

void TableLayout::grow_back() {
    for (auto it = shrunk_.begin(); it != shrunk_.end();) {
        const Bubble* b = server_.find_bubble(it->first);
        const double back = 1 / it->second;
        if (b &&
            finder_without(b, engine_.table())
                .nearest(relative_outline(*b, back), b->pose().translation) &&
            !server_.operations.scale(it->first, back)) {
            it = shrunk_.erase(it);
            continue;
        }
        ++it;
    }
}

std::optional<warp::Vec2> TableLayout::roomiest(const warp::Polygon& outline,
                                                const warp::Rect& area,
                                                const Bubble* except) const {
    return finder_without(except, area).roomiest(outline);
}

} // namespace bubbles
