// Reports every commit of a surface and of the subsurfaces it grows, so that a bubble can
// map each client's damage through its warp.
#pragma once

#include "compositor/util/listener.hpp"
#include "compositor/wlr.hpp"

#include <functional>
#include <list>
#include <memory>

namespace bubbles {

class SurfaceTracker {
public:
    using OnCommit = std::function<void(wlr_surface*)>;

    SurfaceTracker(wlr_surface* surface, OnCommit on_commit)
        : on_commit_(std::move(on_commit)) {
        commit_.connect(&surface->events.commit, [this, surface](void*) { on_commit_(surface); });
        new_subsurface_.connect(&surface->events.new_subsurface, [this](void* data) {
            auto* sub = static_cast<wlr_subsurface*>(data);
            children_.push_back(std::make_unique<Child>(sub, on_commit_));
            Child* child = children_.back().get();
            child->destroy.connect(&sub->events.destroy, [this, child](void*) {
                children_.remove_if([child](const auto& c) { return c.get() == child; });
            });
        });
    }

private:
    struct Child {
        Child(wlr_subsurface* sub, const OnCommit& on_commit)
            : tracker(std::make_unique<SurfaceTracker>(sub->surface, on_commit)) {}
        std::unique_ptr<SurfaceTracker> tracker;
        Listener destroy;
    };
    OnCommit on_commit_;
    Listener commit_, new_subsurface_;
    std::list<std::unique_ptr<Child>> children_;
};

} // namespace bubbles
