// The table model without a compositor: bubbles of plain contents put on, restacked, cloned,
// cut, pasted back and removed, and every change announced once, in order.
#include "compositor/table/table.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace bubbles {
namespace {

// A content with no client: a box of its size.
class Box : public Content {
public:
    Box(std::string name, int w, int h)
        : name_(std::move(name))
        , w_(w)
        , h_(h) {}
    const char* kind() const override { return "box"; }
    std::string app_id() const override { return name_; }
    std::string title() const override { return name_; }
    wlr_surface* surface() const override { return nullptr; }
    wlr_box geometry() const override { return {0, 0, w_, h_}; }
    void for_each_surface(const SurfaceVisitor&) const override {}
    wlr_surface* surface_at(double, double, double&, double&) const override { return nullptr; }
    void set_activated(bool) override {}
    void close() override {}
    void configure(int, int) override {}

private:
    std::string name_;
    int w_, h_;
};

// Every announcement, as a line.
struct Recorder : TableObserver {
    std::vector<std::string> events;
    void bubble_added(Bubble& b) override { events.push_back("added " + std::to_string(b.id())); }
    void bubble_leaving(Bubble& b) override {
        events.push_back("leaving " + std::to_string(b.id()));
    }
    void bubble_left(Bubble& b, const char* why) override {
        events.push_back(std::string(why) + " " + std::to_string(b.id()));
    }
    void bubble_restacking(Bubble& b) override {
        events.push_back("restacking " + std::to_string(b.id()));
    }
    void bubble_restacked(Bubble& b) override {
        events.push_back("restacked " + std::to_string(b.id()));
    }
    void cut_buffer_changed() override { events.push_back("cut buffer"); }
    void annotations_changed(const Content& c) override {
        events.push_back("annotations " + c.app_id());
    }
    std::vector<std::string> take() { return std::exchange(events, {}); }
};

using Events = std::vector<std::string>;

// A bubble of the content on the table, warped at its size.
Bubble& put_bubble(Table& t, Content& c) {
    auto b = t.make_bubble(c, "blob", warp::WarpParams{});
    const wlr_box g = c.geometry();
    EXPECT_TRUE(b->update_size(g.width, g.height));
    return t.put(std::move(b));
}

std::vector<uint32_t> order(const Table& t) {
    std::vector<uint32_t> ids;
    for (const auto& b : t.bubbles()) ids.push_back(b->id());
    return ids;
}

TEST(Table, BubblesGoOnTopWithIdsOfTheirOwnAndAreFoundByIdContentAndPlace) {
    Table t;
    Recorder r;
    t.add_observer(r);
    Box a("a", 400, 300), b("b", 320, 240);
    Bubble& first = put_bubble(t, a);
    Bubble& second = put_bubble(t, b);
    EXPECT_EQ(r.take(), (Events{"added 1", "added 2"}));
    EXPECT_EQ(order(t), (std::vector<uint32_t>{1, 2}));
    EXPECT_EQ(t.find(2), &second);
    EXPECT_EQ(t.find(7), nullptr);
    EXPECT_EQ(t.bubble_of(a), &first);
    EXPECT_EQ(t.showing(b), 1u);
    // Both at the origin: the topmost is under a point of both.
    const warp::Vec2 centre = first.content_to_table().apply(first.geometry().S.centroid());
    ContentHit hit;
    EXPECT_EQ(t.bubble_at(centre, &hit), &second);
    EXPECT_EQ(hit.region, BubbleRegion::focus);
    EXPECT_EQ(t.bubble_at({-5000, -5000}), nullptr);
}

TEST(Table, RaiseAndLowerRestackOnceAndNotAtAllWhenNothingMoves) {
    Table t;
    Recorder r;
    Box a("a", 400, 300), b("b", 400, 300), c("c", 400, 300);
    Bubble& one = put_bubble(t, a);
    put_bubble(t, b);
    Bubble& three = put_bubble(t, c);
    t.add_observer(r);
    t.raise(one);
    EXPECT_EQ(order(t), (std::vector<uint32_t>{2, 3, 1}));
    t.raise(one); // on top already
    t.lower(three);
    EXPECT_EQ(order(t), (std::vector<uint32_t>{3, 2, 1}));
    t.lower(three); // at the back already
    EXPECT_EQ(r.take(), (Events{"restacking 1", "restacked 1", "restacking 3", "restacked 3"}));
}

TEST(Table, ACloneShowsTheSameContentWithTheOriginalsGeometryAndPoseOnTop) {
    Table t;
    Recorder r;
    Box a("a", 400, 300);
    Bubble& original = put_bubble(t, a);
    warp::Similarity pose;
    pose.translation = {300, 200};
    original.set_pose(pose);
    t.add_observer(r);
    Bubble& copy = t.clone(original, "blob");
    EXPECT_EQ(r.take(), (Events{"added 2"}));
    EXPECT_NE(copy.id(), original.id());
    EXPECT_EQ(&copy.content(), &a);
    EXPECT_EQ(copy.pose().translation, original.pose().translation);
    EXPECT_EQ(copy.geometry().S.points(), original.geometry().S.points());
    EXPECT_EQ(t.showing(a), 2u);
    EXPECT_EQ(t.topmost_of(a), &copy);
    EXPECT_EQ(t.bubble_of(a), &original);
}

TEST(Table, CutTakesBubblesOffIntoTheBufferAndAPasteIsAClone) {
    Table t;
    Recorder r;
    Box a("a", 400, 300), b("b", 400, 300);
    Bubble& one = put_bubble(t, a);
    Bubble& two = put_bubble(t, b);
    t.add_observer(r);
    EXPECT_TRUE(t.cut(one, true));
    EXPECT_TRUE(t.cut(two, false));
    EXPECT_EQ(r.take(),
              (Events{"leaving 1", "cut 1", "cut buffer", "leaving 2", "cut 2", "cut buffer"}));
    EXPECT_TRUE(t.bubbles().empty());
    ASSERT_EQ(t.cut_buffer().size(), 2u);
    EXPECT_TRUE(t.in_cut_buffer(a));
    // A bubble not on the table is not cut (nor announced).
    Bubble& cut = *t.cut_buffer()[0];
    EXPECT_FALSE(t.cut(cut, true));
    EXPECT_EQ(t.cut_buffer().size(), 2u);
    // Pasting clones what is in the buffer, which stays for another paste.
    Bubble& pasted = t.clone(*t.cut_buffer()[0], "blob");
    EXPECT_EQ(&pasted.content(), &a);
    EXPECT_EQ(t.cut_buffer().size(), 2u);
    // A new first cut empties the buffer.
    EXPECT_TRUE(t.cut(pasted, true));
    ASSERT_EQ(t.cut_buffer().size(), 1u);
    EXPECT_EQ(t.cut_buffer()[0]->id(), pasted.id());
    r.take();
    t.remove_observer(r);
    t.clear();
}

TEST(Table, RemovingAContentTakesEveryBubbleOfItItsCutCopiesAnnotationsAndHiddenPlace) {
    Table t;
    Recorder r;
    Box a("a", 400, 300), b("b", 400, 300);
    Bubble& one = put_bubble(t, a);
    put_bubble(t, b);
    t.clone(one, "blob");
    Bubble& cut = t.clone(one, "blob");
    t.cut(cut, true);
    t.hide_content(a);
    t.hide_content(a); // once only
    t.add_observer(r);
    t.annotations_of(a).add({{1, 1}, {5, 5}}, 0xff0000, 3);
    t.annotations_of(a); // made once
    EXPECT_EQ(r.take(), (Events{"annotations a"}));
    ASSERT_NE(t.find_annotations(a), nullptr);
    EXPECT_EQ(t.find_annotations(a)->size(), 1u);
    t.remove_content(a);
    EXPECT_EQ(r.take(), (Events{"annotations a", "cut buffer", "leaving 1", "removed 1",
                                "leaving 3", "removed 3"}));
    EXPECT_EQ(order(t), (std::vector<uint32_t>{2}));
    EXPECT_TRUE(t.cut_buffer().empty());
    EXPECT_EQ(t.find_annotations(a), nullptr);
    EXPECT_EQ(t.take_hidden_content(), nullptr);
}

TEST(Table, HiddenContentsAreTakenOldestFirstAndOnce) {
    Table t;
    Box a("a", 400, 300), b("b", 400, 300);
    t.hide_content(a);
    t.hide_content(b);
    EXPECT_EQ(t.take_hidden_content(), &a);
    EXPECT_EQ(t.take_hidden_content(), &b);
    EXPECT_EQ(t.take_hidden_content(), nullptr);
}

TEST(Table, AClosedLightGoesOffTheTableWithItsBubbles) {
    Table t;
    Recorder r;
    int put_out = 0;
    Light& light = t.add_light(0xffcc00, 0.5, [&](Light& l) {
        ++put_out;
        t.remove_light(l);
    });
    put_bubble(t, light);
    t.clone(*t.bubbles()[0], "blob");
    EXPECT_EQ(t.lights().size(), 1u);
    t.add_observer(r);
    light.close();
    EXPECT_EQ(put_out, 1);
    EXPECT_EQ(r.take(), (Events{"leaving 1", "removed 1", "leaving 2", "removed 2"}));
    EXPECT_TRUE(t.lights().empty());
    EXPECT_TRUE(t.bubbles().empty());
}

TEST(Table, DeletingTakesTheBubbleOffOnceAndAnObserverThatLeftHearsNothing) {
    Table t;
    Recorder r, gone;
    Box a("a", 400, 300);
    Bubble& one = put_bubble(t, a);
    Bubble& two = put_bubble(t, a);
    t.add_observer(r);
    t.add_observer(gone);
    t.remove_observer(gone);
    t.remove(one);
    EXPECT_EQ(r.take(), (Events{"leaving 1", "deleted 1"}));
    EXPECT_TRUE(gone.events.empty());
    const auto taken = t.take(two, "taken");
    ASSERT_NE(taken, nullptr);
    EXPECT_EQ(t.take(*taken, "again"), nullptr);
    EXPECT_EQ(r.take(), (Events{"leaving 2", "taken 2"}));
}

} // namespace
} // namespace bubbles
