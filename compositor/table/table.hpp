// The table model: the bubbles in stacking order, the cut buffer, the contents kept without a
// bubble, the lights and the annotations of each content, with the look-ups and restacking
// the rest of the compositor asks of them. It owns no protocol object and draws nothing: what
// changes is announced to its observers (the server repaints and tells the seat, and later
// parts — replication between nodes — subscribe the same way), so that the table exists
// apart from the one compositor that shows it.
#pragma once

#include "compositor/bubble/bubble.hpp"
#include "compositor/bubble/light.hpp"
#include "compositor/ops/annotations.hpp"

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace bubbles {

// What the table announces; each change once, in the order it happens.
class TableObserver {
public:
    virtual ~TableObserver() = default;
    // On top of the table (made, cloned, pasted).
    virtual void bubble_added(Bubble& /*bubble*/) {}
    // About to go off the table: it is still there, in its place.
    virtual void bubble_leaving(Bubble& /*bubble*/) {}
    // Off the table (`why`: deleted, removed, cut); still alive until the call returns.
    virtual void bubble_left(Bubble& /*bubble*/, const char* /*why*/) {}
    // About to be raised or lowered (still in its place), and then raised or lowered.
    virtual void bubble_restacking(Bubble& /*bubble*/) {}
    virtual void bubble_restacked(Bubble& /*bubble*/) {}
    // Bubbles went into the cut buffer, or the buffer was emptied.
    virtual void cut_buffer_changed() {}
    // A content's annotations were made or dropped.
    virtual void annotations_changed(const Content& /*content*/) {}
};

class Table {
public:
    using Bubbles = std::vector<std::unique_ptr<Bubble>>;

    Table() = default;
    Table(const Table&) = delete;
    Table& operator=(const Table&) = delete;
    ~Table();

    // Everything goes, untold (the compositor is ending).
    void clear();

    void add_observer(TableObserver& observer);
    void remove_observer(TableObserver& observer);

    // A new bubble for the content, not on the table yet (it is given its place first).
    std::unique_ptr<Bubble> make_bubble(Content& content, std::string focus_shape,
                                        warp::WarpParams params);
    // Puts a bubble on top of the table.
    Bubble& put(std::unique_ptr<Bubble> bubble);
    // A second bubble of the same content, geometry, parameters and pose, on top.
    Bubble& clone(const Bubble& original, std::string focus_shape);
    // Takes a bubble off the table and hands it over; null when it is not on the table.
    std::unique_ptr<Bubble> take(Bubble& bubble, const char* why);
    void remove(Bubble& bubble);
    // Into the cut buffer (`first`: the buffer is emptied first); its content stays. False
    // when the bubble is not on the table.
    bool cut(Bubble& bubble, bool first);
    // Every bubble of the content, on the table and in the cut buffer, goes; so do its
    // annotations and its place among the hidden contents.
    void remove_content(const Content& content);

    const Bubbles& bubbles() const { return bubbles_; }
    const Bubbles& cut_buffer() const { return cut_; }
    Bubble* find(uint32_t id) const;
    // The first bubble (from the back) showing the content, or whose content's main surface
    // this is.
    Bubble* bubble_of(const Content& content) const;
    Bubble* bubble_of(const wlr_surface* surface) const;
    // The topmost bubble under a table point, and what of it is there.
    Bubble* bubble_at(const warp::Vec2& table, ContentHit* hit = nullptr) const;
    // The topmost bubble showing the content: the one its popups hang from.
    Bubble* topmost_of(const Content& content) const;
    size_t showing(const Content& content) const;
    bool in_cut_buffer(const Content& content) const;
    void raise(Bubble& bubble);
    void lower(Bubble& bubble);

    // Contents kept running without a bubble, for a traced bubble to take, oldest first.
    void hide_content(Content& content);
    Content* take_hidden_content();

    // Lights: contents of the table's own. put_out is how one goes when it is closed.
    Light& add_light(uint32_t rgb, double intensity, std::function<void(Light&)> put_out);
    // Its bubbles go off the table, then the light.
    void remove_light(Light& light);
    const std::vector<std::unique_ptr<Light>>& lights() const { return lights_; }

    // The annotations of a content (made on first use), or null when it has none.
    Annotations& annotations_of(const Content& content);
    Annotations* find_annotations(const Content& content) const;

private:
    Bubbles::iterator slot_of(const Bubble& bubble);
    template <class Call> void announce(Call&& call) {
        // A copy: an observer added or removed while the others are told changes the next
        // announcement, not this one.
        for (TableObserver* o : std::vector<TableObserver*>(observers_)) call(*o);
    }

    std::vector<TableObserver*> observers_;
    uint32_t next_bubble_id_ = 1;
    Bubbles bubbles_; // back to front
    Bubbles cut_;     // not drawn; pasted as clones
    std::vector<Content*> hidden_;
    std::vector<std::unique_ptr<Light>> lights_;
    uint32_t next_light_ = 1;
    std::map<const Content*, std::unique_ptr<Annotations>> annotations_;
};

} // namespace bubbles
