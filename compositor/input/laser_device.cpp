#include "laser_device.hpp"

#include "inert_impls.hpp"

#include <linux/input-event-codes.h>

namespace bubbles {

LaserDevice::LaserDevice(const std::string& name) {
    wlr_input_device_init(&parts_.device, WLR_INPUT_DEVICE_POINTER, &inert_device_impl,
                          name.c_str(), 0, 0);
    wlr_pointer_init(&parts_.pointer, &inert_pointer_impl);
    parts_.device.pointer = &parts_.pointer;
}

LaserDevice::~LaserDevice() {
    wlr_input_device_destroy(&parts_.device);
}

void LaserDevice::move_to(double x, double y, uint32_t time_msec) {
    wlr_event_pointer_motion_absolute event{};
    event.device = &parts_.device;
    event.time_msec = time_msec;
    event.x = x;
    event.y = y;
    wl_signal_emit(&parts_.pointer.events.motion_absolute, &event);
}

void LaserDevice::button(bool pressed, uint32_t time_msec) {
    wlr_event_pointer_button event{};
    event.device = &parts_.device;
    event.time_msec = time_msec;
    event.button = BTN_LEFT;
    event.state = pressed ? WLR_BUTTON_PRESSED : WLR_BUTTON_RELEASED;
    wl_signal_emit(&parts_.pointer.events.button, &event);
}

void LaserDevice::frame() {
    wl_signal_emit(&parts_.pointer.events.frame, &parts_.pointer);
}

} // namespace bubbles
