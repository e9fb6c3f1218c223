#include "touchpad_script.hpp"

#include "compositor/input/seat.hpp"
#include "compositor/server.hpp"

#include <chrono>

namespace bubbles {

namespace {

const wlr_input_device_impl device_impl = {.destroy = [](wlr_input_device*) {}};
const wlr_pointer_impl pointer_impl = {.destroy = [](wlr_pointer*) {}};

uint32_t now_msec() {
    return uint32_t(std::chrono::duration_cast<std::chrono::milliseconds>(
                        std::chrono::steady_clock::now().time_since_epoch())
                        .count());
}

} // namespace

TouchpadScript::TouchpadScript(Server& server) {
    wlr_input_device_init(&parts_.device, WLR_INPUT_DEVICE_POINTER, &device_impl, "touchpad-script",
                          0, 0);
    wlr_pointer_init(&parts_.pointer, &pointer_impl);
    parts_.device.pointer = &parts_.pointer;
    server.seat->add_input(&parts_.device);
}

TouchpadScript::~TouchpadScript() {
    wlr_input_device_destroy(&parts_.device);
}

void TouchpadScript::swipe(uint32_t fingers, const warp::Vec2& by) {
    const uint32_t t = now_msec();
    wlr_event_pointer_swipe_begin begin{&parts_.device, t, fingers};
    wl_signal_emit(&parts_.pointer.events.swipe_begin, &begin);
    for (int i = 1; i <= steps; ++i) {
        wlr_event_pointer_swipe_update update{&parts_.device, t + uint32_t(i), fingers,
                                              by.x() / steps, by.y() / steps};
        wl_signal_emit(&parts_.pointer.events.swipe_update, &update);
    }
    wlr_event_pointer_swipe_end end{&parts_.device, t + steps + 1, false};
    wl_signal_emit(&parts_.pointer.events.swipe_end, &end);
}

void TouchpadScript::pinch(uint32_t fingers, double scale, double degrees) {
    const uint32_t t = now_msec();
    wlr_event_pointer_pinch_begin begin{&parts_.device, t, fingers};
    wl_signal_emit(&parts_.pointer.events.pinch_begin, &begin);
    for (int i = 1; i <= steps; ++i) {
        // The scale is from the start; the rotation from the step before.
        wlr_event_pointer_pinch_update update{
            &parts_.device, t + uint32_t(i), fingers, 0, 0, 1 + (scale - 1) * i / steps,
            degrees / steps};
        wl_signal_emit(&parts_.pointer.events.pinch_update, &update);
    }
    wlr_event_pointer_pinch_end end{&parts_.device, t + steps + 1, false};
    wl_signal_emit(&parts_.pointer.events.pinch_end, &end);
}

void TouchpadScript::hold(uint32_t fingers) {
    const uint32_t t = now_msec();
    wlr_event_pointer_hold_begin begin{&parts_.device, t, fingers};
    wl_signal_emit(&parts_.pointer.events.hold_begin, &begin);
    wlr_event_pointer_hold_end end{&parts_.device, t + 1, false};
    wl_signal_emit(&parts_.pointer.events.hold_end, &end);
}

} // namespace bubbles
