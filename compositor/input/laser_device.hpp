// One laser as a pointer device of the compositor's own making: a wlr_input_device holding a
// wlr_pointer, handed to a seat like any libinput pointer and driven by emitting its absolute
// motion, button and frame signals, so that the laser's events take the one path every
// pointer takes (the inverse warp, focus, constraints, idle, edge scrolling).
#pragma once

#include "compositor/wlr.hpp"

#include <string>

namespace bubbles {

class LaserDevice {
public:
    explicit LaserDevice(const std::string& name);
    // Destroys the device: whoever listens to its destroy signal (the cursor, the seat) lets
    // go of it first.
    ~LaserDevice();
    LaserDevice(const LaserDevice&) = delete;
    LaserDevice& operator=(const LaserDevice&) = delete;

    wlr_input_device* device() { return &parts_.device; }
    // x and y from 0 to 1 over the output layout, as an absolute pointer gives them.
    void move_to(double x, double y, uint32_t time_msec);
    void button(bool pressed, uint32_t time_msec);
    void frame();

private:
    // wlroots frees neither part: the device and its pointer are this object's, and the
    // implementations' destroy hooks do nothing.
    struct Parts {
        wlr_input_device device;
        wlr_pointer pointer;
    } parts_{};
};

} // namespace bubbles
