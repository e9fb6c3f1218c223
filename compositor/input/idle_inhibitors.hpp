// idle-inhibit: while any surface holds an inhibitor (a video playing, a presentation),
// the idle protocol's timers do not run, so swayidle neither blanks nor locks.
#pragma once

#include "compositor/util/listener.hpp"
#include "compositor/wlr.hpp"

#include <list>
#include <memory>

namespace bubbles {

class Server;

class IdleInhibitors {
public:
    explicit IdleInhibitors(Server& server);
    IdleInhibitors(const IdleInhibitors&) = delete;
    IdleInhibitors& operator=(const IdleInhibitors&) = delete;

    size_t count() const { return held_.size(); }

private:
    struct Held {
        wlr_idle_inhibitor_v1* inhibitor;
        Listener destroy;
    };
    void update();

    Server& server_;
    std::list<std::unique_ptr<Held>> held_;
    Listener new_inhibitor_;
};

} // namespace bubbles
