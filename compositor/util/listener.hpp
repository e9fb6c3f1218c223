// A wl_listener owned by a C++ object: connected in the constructor (or later), removed
// from its signal in the destructor, so no signal ever calls into a dead object.
#pragma once

#include <functional>
#include <wayland-server-core.h>

namespace bubbles {

class Listener {
public:
    using Handler = std::function<void(void* data)>;

    Listener() { wl_list_init(&link_.listener.link); }
    Listener(wl_signal* signal, Handler handler)
        : Listener() {
        connect(signal, std::move(handler));
    }
    ~Listener() { disconnect(); }
    Listener(const Listener&) = delete;
    Listener& operator=(const Listener&) = delete;

    void connect(wl_signal* signal, Handler handler) {
        disconnect();
        handler_ = std::move(handler);
        link_.listener.notify = &Listener::notify;
        link_.owner = this;
        wl_signal_add(signal, &link_.listener);
    }
    void disconnect() {
        wl_list_remove(&link_.listener.link);
        wl_list_init(&link_.listener.link);
    }
    bool connected() const { return !wl_list_empty(&link_.listener.link); }

private:
    // The wl_listener comes first so that the pointer wlroots hands back is the link's.
    struct Link {
        wl_listener listener;
        Listener* owner;
    };
    static void notify(wl_listener* listener, void* data) {
        // A handler may destroy its owner (a destroy signal usually does): nothing of this
        // object is touched after the call, and a handler that destroys its own Listener
        // must copy what it still needs (its captures die with it) before doing so.
        reinterpret_cast<Link*>(listener)->owner->handler_(data);
    }
    Link link_{};
    Handler handler_;
};

} // namespace bubbles
