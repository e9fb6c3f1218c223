// A touchpad of the compositor's own making (`bubblectl gesture swipe|pinch|hold`): one
// gesture at a time, played at once in five steps, through the same path a libinput
// touchpad's gestures take (the cursor, then pointer-gestures to the window under the
// pointer). For tests and demos: the headless backend has no touchpad.
#pragma once

#include "compositor/wlr.hpp"
#include "warp/geometry.hpp"

namespace bubbles {

class Server;

class TouchpadScript {
public:
    explicit TouchpadScript(Server& server);
    ~TouchpadScript();
    TouchpadScript(const TouchpadScript&) = delete;
    TouchpadScript& operator=(const TouchpadScript&) = delete;

    // Fingers moving together by `by` (pixels, in all).
    void swipe(uint32_t fingers, const warp::Vec2& by);
    // Fingers spreading to `scale` (from 1) and turning by `degrees` clockwise.
    void pinch(uint32_t fingers, double scale, double degrees);
    // Fingers resting, then lifted.
    void hold(uint32_t fingers);

private:
    static constexpr int steps = 5;
    struct Parts {
        wlr_input_device device;
        wlr_pointer pointer;
    } parts_{};
};

} // namespace bubbles
