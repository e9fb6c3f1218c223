#include "touchpad_script.hpp"

#include "compositor/input/inert_impls.hpp"
#include "compositor/input/seat.hpp"
#include "compositor/server.hpp"
#include "compositor/util/event_time.hpp"

namespace bubbles {

TouchpadScript::TouchpadScript(Server& server) {
    wlr_input_device_init(&parts_.device, WLR_INPUT_DEVICE_POINTER, &inert_device_impl,
                          "touchpad-script", 0, 0);
    wlr_pointer_init(&parts_.pointer, &inert_pointer_impl);
    parts_.device.pointer = &parts_.pointer;
    server.seat->add_input(&parts_.device);
}

TouchpadScript::~TouchpadScript() {
    wlr_input_device_destroy(&parts_.device);
}

void TouchpadScript::swipe(uint32_t fingers, const warp::Vec2& by) {
    const uint32_t t = event_time_msec();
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
    const uint32_t t = event_time_msec();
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
    const uint32_t t = event_time_msec();
    wlr_event_pointer_hold_begin begin{&parts_.device, t, fingers};
    wl_signal_emit(&parts_.pointer.events.hold_begin, &begin);
    wlr_event_pointer_hold_end end{&parts_.device, t + 1, false};
    wl_signal_emit(&parts_.pointer.events.hold_end, &end);
}

} // namespace bubbles
