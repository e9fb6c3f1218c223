#include "table.hpp"

#include <algorithm>

namespace bubbles {

Table::~Table() {
    clear();
}

void Table::clear() {
    bubbles_.clear();
    cut_.clear();
    hidden_.clear();
    annotations_.clear();
    lights_.clear(); // after every bubble that showed one
}

void Table::add_observer(TableObserver& observer) {
    observers_.push_back(&observer);
}

void Table::remove_observer(TableObserver& observer) {
    std::erase(observers_, &observer);
}

std::unique_ptr<Bubble> Table::make_bubble(Content& content, std::string focus_shape,
                                           warp::WarpParams params) {
    return std::make_unique<Bubble>(next_bubble_id_++, content, std::move(focus_shape), params);
}

Bubble& Table::put(std::unique_ptr<Bubble> bubble) {
    Bubble& b = *bubble;
    bubbles_.push_back(std::move(bubble));
    announce([&](TableObserver& o) { o.bubble_added(b); });
    return b;
}

Bubble& Table::clone(const Bubble& original, std::string focus_shape) {
    auto copy = make_bubble(original.content(), std::move(focus_shape), original.params());
    copy->adopt(original);
    return put(std::move(copy));
}

Table::Bubbles::iterator Table::slot_of(const Bubble& bubble) {
    return std::find_if(bubbles_.begin(), bubbles_.end(),
                        [&](const auto& b) { return b.get() == &bubble; });
}

std::unique_ptr<Bubble> Table::take(Bubble& bubble, const char* why) {
    auto it = slot_of(bubble);
    if (it == bubbles_.end()) return nullptr;
    announce([&](TableObserver& o) { o.bubble_leaving(bubble); });
    // The observers may have changed the table: the bubble is looked for again.
    it = slot_of(bubble);
    if (it == bubbles_.end()) return nullptr;
    std::unique_ptr<Bubble> taken = std::move(*it);
    bubbles_.erase(it);
    announce([&](TableObserver& o) { o.bubble_left(*taken, why); });
    return taken;
}

void Table::remove(Bubble& bubble) {
    take(bubble, "deleted");
}

bool Table::cut(Bubble& bubble, bool first) {
    if (slot_of(bubble) == bubbles_.end()) return false;
    if (first) cut_.clear();
    auto taken = take(bubble, "cut");
    if (!taken) return false;
    cut_.push_back(std::move(taken));
    announce([&](TableObserver& o) { o.cut_buffer_changed(); });
    return true;
}

void Table::remove_content(const Content& content) {
    std::erase(hidden_, &content);
    if (annotations_.erase(&content))
        announce([&](TableObserver& o) { o.annotations_changed(content); });
    const size_t cut_before = cut_.size();
    std::erase_if(cut_, [&](const auto& b) { return &b->content() == &content; });
    if (cut_.size() != cut_before) announce([&](TableObserver& o) { o.cut_buffer_changed(); });
    for (size_t k = 0; k < bubbles_.size();)
        if (&bubbles_[k]->content() == &content)
            take(*bubbles_[k], "removed");
        else
            ++k;
}

Bubble* Table::find(uint32_t id) const {
    for (const auto& b : bubbles_)
        if (b->id() == id) return b.get();
    return nullptr;
}

Bubble* Table::bubble_of(const Content& content) const {
    for (const auto& b : bubbles_)
        if (&b->content() == &content) return b.get();
    return nullptr;
}

Bubble* Table::bubble_of(const wlr_surface* surface) const {
    for (const auto& b : bubbles_)
        if (b->content().surface() == surface) return b.get();
    return nullptr;
}

Bubble* Table::bubble_at(const warp::Vec2& table, ContentHit* hit) const {
    for (auto it = bubbles_.rbegin(); it != bubbles_.rend(); ++it) {
        const ContentHit h = (*it)->hit(table);
        if (h.region == BubbleRegion::none) continue;
        if (hit) *hit = h;
        return it->get();
    }
    return nullptr;
}

Bubble* Table::topmost_of(const Content& content) const {
    for (auto it = bubbles_.rbegin(); it != bubbles_.rend(); ++it)
        if (&(*it)->content() == &content) return it->get();
    return nullptr;
}

size_t Table::showing(const Content& content) const {
    return static_cast<size_t>(std::count_if(bubbles_.begin(), bubbles_.end(), [&](const auto& b) {
        return &b->content() == &content;
    }));
}

bool Table::in_cut_buffer(const Content& content) const {
    return std::any_of(cut_.begin(), cut_.end(),
                       [&](const auto& b) { return &b->content() == &content; });
}

void Table::raise(Bubble& bubble) {
    auto it = slot_of(bubble);
    if (it == bubbles_.end() || it + 1 == bubbles_.end()) return;
    announce([&](TableObserver& o) { o.bubble_restacking(bubble); });
    it = slot_of(bubble);
    if (it == bubbles_.end()) return;
    std::rotate(it, it + 1, bubbles_.end());
    announce([&](TableObserver& o) { o.bubble_restacked(bubble); });
}

void Table::lower(Bubble& bubble) {
    auto it = slot_of(bubble);
    if (it == bubbles_.end() || it == bubbles_.begin()) return;
    announce([&](TableObserver& o) { o.bubble_restacking(bubble); });
    it = slot_of(bubble);
    if (it == bubbles_.end()) return;
    std::rotate(bubbles_.begin(), it, it + 1);
    announce([&](TableObserver& o) { o.bubble_restacked(bubble); });
}

void Table::hide_content(Content& content) {
    if (std::find(hidden_.begin(), hidden_.end(), &content) == hidden_.end())
        hidden_.push_back(&content);
}

Content* Table::take_hidden_content() {
    if (hidden_.empty()) return nullptr;
    Content* c = hidden_.front();
    hidden_.erase(hidden_.begin());
    return c;
}

Light& Table::add_light(uint32_t rgb, double intensity, std::function<void(Light&)> put_out) {
    lights_.push_back(std::make_unique<Light>(next_light_++, rgb, intensity, std::move(put_out)));
    return *lights_.back();
}

void Table::remove_light(Light& light) {
    remove_content(light);
    // The light may be the caller (Light::close): nothing of it is touched after this.
    std::erase_if(lights_, [&](const auto& l) { return l.get() == &light; });
}

Annotations& Table::annotations_of(const Content& content) {
    auto& slot = annotations_[&content];
    if (!slot) {
        slot = std::make_unique<Annotations>();
        announce([&](TableObserver& o) { o.annotations_changed(content); });
    }
    return *slot;
}

Annotations* Table::find_annotations(const Content& content) const {
    const auto it = annotations_.find(&content);
    return it == annotations_.end() ? nullptr : it->second.get();
}

} // namespace bubbles
