// A timer of the main loop owned by a C++ object: removed from the loop in the destructor,
// so it never fires into a dead object.
#pragma once

#include <functional>
#include <wayland-server-core.h>

namespace bubbles {

class Timer {
public:
    Timer(wl_event_loop* loop, std::function<void()> handler)
        : handler_(std::move(handler)) {
        source_ = wl_event_loop_add_timer(
            loop,
            [](void* data) {
                static_cast<Timer*>(data)->handler_();
                return 0;
            },
            this);
    }
    ~Timer() {
        if (source_) wl_event_source_remove(source_);
    }
    Timer(const Timer&) = delete;
    Timer& operator=(const Timer&) = delete;

    // Fires once, in ms milliseconds (0: not at all).
    void arm(int ms) {
        if (source_) wl_event_source_timer_update(source_, ms);
    }
    void disarm() { arm(0); }

private:
    std::function<void()> handler_;
    wl_event_source* source_ = nullptr;
};

} // namespace bubbles
