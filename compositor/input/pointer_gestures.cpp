#include "pointer_gestures.hpp"

namespace bubbles {

PointerGestures::PointerGestures(wl_display* display, wlr_seat* seat, wlr_cursor* cursor)
    : gestures_(wlr_pointer_gestures_v1_create(display))
    , seat_(seat) {
    swipe_begin_.connect(&cursor->events.swipe_begin, [this](void* data) {
        auto* ev = static_cast<wlr_event_pointer_swipe_begin*>(data);
        wlr_pointer_gestures_v1_send_swipe_begin(gestures_, seat_, ev->time_msec, ev->fingers);
    });
    swipe_update_.connect(&cursor->events.swipe_update, [this](void* data) {
        auto* ev = static_cast<wlr_event_pointer_swipe_update*>(data);
        wlr_pointer_gestures_v1_send_swipe_update(gestures_, seat_, ev->time_msec, ev->dx, ev->dy);
    });
    swipe_end_.connect(&cursor->events.swipe_end, [this](void* data) {
        auto* ev = static_cast<wlr_event_pointer_swipe_end*>(data);
        wlr_pointer_gestures_v1_send_swipe_end(gestures_, seat_, ev->time_msec, ev->cancelled);
    });
    pinch_begin_.connect(&cursor->events.pinch_begin, [this](void* data) {
        auto* ev = static_cast<wlr_event_pointer_pinch_begin*>(data);
        wlr_pointer_gestures_v1_send_pinch_begin(gestures_, seat_, ev->time_msec, ev->fingers);
    });
    pinch_update_.connect(&cursor->events.pinch_update, [this](void* data) {
        auto* ev = static_cast<wlr_event_pointer_pinch_update*>(data);
        wlr_pointer_gestures_v1_send_pinch_update(gestures_, seat_, ev->time_msec, ev->dx, ev->dy,
                                                  ev->scale, ev->rotation);
    });
    pinch_end_.connect(&cursor->events.pinch_end, [this](void* data) {
        auto* ev = static_cast<wlr_event_pointer_pinch_end*>(data);
        wlr_pointer_gestures_v1_send_pinch_end(gestures_, seat_, ev->time_msec, ev->cancelled);
    });
    hold_begin_.connect(&cursor->events.hold_begin, [this](void* data) {
        auto* ev = static_cast<wlr_event_pointer_hold_begin*>(data);
        wlr_pointer_gestures_v1_send_hold_begin(gestures_, seat_, ev->time_msec, ev->fingers);
    });
    hold_end_.connect(&cursor->events.hold_end, [this](void* data) {
        auto* ev = static_cast<wlr_event_pointer_hold_end*>(data);
        wlr_pointer_gestures_v1_send_hold_end(gestures_, seat_, ev->time_msec, ev->cancelled);
    });
}

} // namespace bubbles
