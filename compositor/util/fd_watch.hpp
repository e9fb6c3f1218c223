// A descriptor watched by the main loop for an owner object: removed from the loop in the
// destructor, so it never calls into a dead object.
#pragma once

#include <functional>
#include <wayland-server-core.h>

namespace bubbles {

class FdWatch {
public:
    FdWatch(wl_event_loop* loop, int fd, std::function<void()> readable)
        : readable_(std::move(readable)) {
        source_ = wl_event_loop_add_fd(
            loop, fd, WL_EVENT_READABLE,
            [](int, uint32_t, void* data) {
                static_cast<FdWatch*>(data)->readable_();
                return 0;
            },
            this);
    }
    ~FdWatch() {
        if (source_) wl_event_source_remove(source_);
    }
    FdWatch(const FdWatch&) = delete;
    FdWatch& operator=(const FdWatch&) = delete;

private:
    std::function<void()> readable_;
    wl_event_source* source_ = nullptr;
};

} // namespace bubbles
