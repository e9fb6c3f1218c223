// A wl_seat of one laser's own (laser-seats own): its own cursor and pointer focus, so that
// two people at the table click into two apps in the same frames. Only a pointer: the
// keyboard stays with the main seat, which a laser's click focuses as a mouse click does.
#pragma once

#include "compositor/util/listener.hpp"
#include "compositor/wlr.hpp"

#include <string>

namespace bubbles {

class Server;

class LaserSeat {
public:
    LaserSeat(Server& server, const std::string& name, wlr_input_device* device);
    ~LaserSeat();
    LaserSeat(const LaserSeat&) = delete;
    LaserSeat& operator=(const LaserSeat&) = delete;

private:
    void moved(uint32_t time_msec);
    Server& server_;
    wlr_seat* seat_;
    wlr_cursor* cursor_;
    Listener motion_absolute_, button_, frame_;
};

} // namespace bubbles
