#include "idle_inhibitors.hpp"

#include "compositor/server.hpp"

namespace bubbles {

IdleInhibitors::IdleInhibitors(Server& server)
    : server_(server) {
    new_inhibitor_.connect(&server.idle_inhibit->events.new_inhibitor, [this](void* data) {
        auto held = std::make_unique<Held>();
        Held* h = held.get();
        h->inhibitor = static_cast<wlr_idle_inhibitor_v1*>(data);
        h->destroy.connect(&h->inhibitor->events.destroy, [this, h](void*) {
            // This handler lives in h, which the removal destroys: nothing after it.
            IdleInhibitors* self = this;
            self->held_.remove_if([h](const auto& x) { return x.get() == h; });
            self->update();
        });
        held_.push_back(std::move(held));
        update();
    });
}

void IdleInhibitors::update() {
    // Every seat's timers: the main one and each laser's.
    wlr_idle_set_enabled(server_.idle, nullptr, held_.empty());
}

} // namespace bubbles
