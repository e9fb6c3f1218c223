// pointer-gestures: a touchpad's swipes, pinches and holds go to the client under the
// pointer (a browser zooms, an image viewer turns), as sway passes them on. The interaction
// modes do not take touchpad gestures: they are the app's.
#pragma once

#include "compositor/util/listener.hpp"
#include "compositor/wlr.hpp"

namespace bubbles {

class PointerGestures {
public:
    PointerGestures(wl_display* display, wlr_seat* seat, wlr_cursor* cursor);

private:
    wlr_pointer_gestures_v1* gestures_;
    wlr_seat* seat_;
    Listener swipe_begin_, swipe_update_, swipe_end_;
    Listener pinch_begin_, pinch_update_, pinch_end_;
    Listener hold_begin_, hold_end_;
};

} // namespace bubbles
