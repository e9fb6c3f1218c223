#include "layout_keeper.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace bubbles {

namespace {

// A save that failed is tried again after this long.
constexpr int save_retry_ms = 2000;

} // namespace

LayoutKeeper::LayoutKeeper(Table& table, const Config& config, Hooks hooks)
    : table_(table)
    , config_(config)
    , hooks_(std::move(hooks)) {
    table_.add_observer(*this);
}

LayoutKeeper::~LayoutKeeper() {
    table_.remove_observer(*this);
}

void LayoutKeeper::start(wl_event_loop* loop) {
    std::string error;
    saved_ = store_.load(error);
    if (!error.empty()) {
        wlr_log(WLR_ERROR, "%s", error.c_str());
        std::fprintf(stderr, "bubbles: %s\n", error.c_str());
    }
    timer_ = std::make_unique<Timer>(loop, [this] { save(); });
}

void LayoutKeeper::save_soon() {
    if (timer_) timer_->arm(100);
}

void LayoutKeeper::save() {
    std::vector<SavedBubble> out;
    const auto keep = [&](const Bubble& b, bool in_cut_buffer) {
        // A light is saved with its colour: it is lit again at the next start.
        const auto* light = dynamic_cast<const Light*>(&b.content());
        if (!b.has_warp() || (!light && !b.content().keeps_without_bubble())) return;
        const warp::BubbleGeometry& g = b.geometry();
        SavedBubble s;
        if (light) s.light = SavedBubble::Light{light->rgb(), light->intensity()};
        s.app_id = b.content().app_id();
        s.title = b.content().title();
        s.content_w = g.content_w;
        s.content_h = g.content_h;
        s.shape = g.S.points();
        s.rect = g.R;
        s.placement = g.content_to_local;
        s.focus_offset = g.focus_offset;
        s.V_delta = b.params().V_delta;
        s.D_delta = b.params().D_delta;
        s.mode = std::string(warp::context_mode_name(b.params().mode));
        s.pose = b.pose();
        if (const Annotations* notes = table_.find_annotations(b.content()))
            for (const auto& st : notes->strokes())
                s.strokes.push_back({st.points, st.rgb, st.width});
        s.cut = in_cut_buffer;
        if (hooks_.arranging() && !in_cut_buffer) {
            s.pinned = hooks_.pinned(b.id());
            s.group = group_name(b);
        }
        out.push_back(std::move(s));
    };
    for (const auto& b : table_.bubbles()) keep(*b, false);
    for (const auto& b : table_.cut_buffer()) keep(*b, true);
    // Apps that are not on the table now keep their saved layouts for when they come back;
    // a light that is not on the table has been put out.
    for (const auto& old : saved_) {
        if (old.light) continue;
        const bool present = std::any_of(out.begin(), out.end(), [&](const SavedBubble& s) {
            return same_app(s.app_id, s.title, old);
        });
        if (!present) out.push_back(old);
    }
    saved_ = out;
    std::string error;
    if (store_.save(saved_, error)) {
        ++status_.saves;
        if (!status_.error.empty())
            std::fprintf(stderr, "bubbles: layout: saved again in %s\n", store_.path().c_str());
        status_.error.clear();
        return;
    }
    // A full or read-only disk: the layout stays in memory, the file on disk keeps the last
    // one saved, and one message says so rather than one per change.
    ++status_.failures;
    if (status_.error.empty())
        wlr_log(WLR_ERROR, "layout: %s; the layout is kept in memory and saved when it can be",
                error.c_str());
    status_.error = error;
    timer_->arm(save_retry_ms);
}

bool LayoutKeeper::same_app(const std::string& app_id, const std::string& title,
                            const SavedBubble& saved) const {
    return app_id == saved.app_id && (!config_.restore_by_title || title == saved.title);
}

std::string LayoutKeeper::group_name(const Bubble& bubble) const {
    std::vector<uint32_t> members = hooks_.group_of(bubble.id());
    if (members.empty()) return {};
    members.push_back(bubble.id());
    std::vector<std::string> names;
    for (uint32_t id : members)
        if (const Bubble* m = table_.find(id))
            names.push_back(m->content().app_id() + "\x1f" + m->content().title());
    std::sort(names.begin(), names.end());
    std::string name;
    for (const auto& n : names) name += n + "\x1e";
    return name;
}

void LayoutKeeper::restore_arrangement(Bubble& bubble, const SavedBubble& saved) {
    if (!hooks_.arranging()) return;
    if (saved.pinned) hooks_.pin(bubble.id());
    if (saved.group.empty()) return;
    // The group forms again as its members come back.
    std::vector<uint32_t>& members = returning_groups_[saved.group];
    members.erase(std::remove_if(members.begin(), members.end(),
                                 [&](uint32_t id) { return !table_.find(id); }),
                  members.end());
    members.push_back(bubble.id());
    if (members.size() >= 2) hooks_.group(members);
}

// A bubble of an app that comes back gets the layout it had, when its window has the size it
// had then.
const SavedBubble* LayoutKeeper::restore(Bubble& bubble) {
    if (!bubble.has_warp()) return nullptr;
    const std::string app_id = bubble.content().app_id(), title = bubble.content().title();
    for (const SavedBubble& s : saved_) {
        if (!same_app(app_id, title, s)) continue;
        if (std::abs(s.content_w - bubble.geometry().content_w) > 0.5 ||
            std::abs(s.content_h - bubble.geometry().content_h) > 0.5)
            continue;
        // Another bubble of the same app already took this layout.
        const bool taken =
            std::any_of(table_.bubbles().begin(), table_.bubbles().end(), [&](const auto& b) {
                return b.get() != &bubble && b->has_warp() &&
                       same_app(b->content().app_id(), b->content().title(), s) &&
                       b->pose().translation == s.pose.translation;
            });
        if (taken || !apply(bubble, s)) continue;
        wlr_log(WLR_INFO, "bubble %u: layout restored for '%s'", bubble.id(), app_id.c_str());
        return &s;
    }
    return nullptr;
}

bool LayoutKeeper::apply(Bubble& bubble, const SavedBubble& s) {
    if (!bubble.has_warp()) return false;
    auto S = warp::Shape::make_inside(s.shape, s.rect);
    const auto mode = warp::parse_context_mode(s.mode);
    if (!S || !mode) return false;
    warp::BubbleGeometry g = bubble.geometry();
    g.S = std::move(*S);
    g.R = s.rect;
    g.content_to_local = s.placement;
    g.focus_offset = s.focus_offset;
    warp::WarpParams p = bubble.params();
    p.V_delta = s.V_delta;
    p.D_delta = s.D_delta;
    p.mode = *mode;
    if (bubble.reshape(std::move(g), p)) return false;
    bubble.set_pose(s.pose);
    if (const Annotations* had = table_.find_annotations(bubble.content());
        !s.strokes.empty() && (!had || had->empty())) {
        Annotations& notes = table_.annotations_of(bubble.content());
        for (const auto& st : s.strokes) notes.add(st.points, st.rgb, st.width);
    }
    return true;
}

void LayoutKeeper::restore_lights() {
    // A copy: lighting them schedules saves, which rewrite saved_.
    std::vector<SavedBubble> lights;
    for (const SavedBubble& s : saved_)
        if (s.light) lights.push_back(s);
    for (const SavedBubble& s : lights) {
        hooks_.light(s.light->rgb, s.light->intensity, s);
        wlr_log(WLR_INFO, "light #%06x at %.2f lit again", s.light->rgb, s.light->intensity);
    }
}

} // namespace bubbles
