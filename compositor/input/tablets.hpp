// Drawing tablets and pens (tablet-v2), as in sway: a window that speaks tablet-v2 (GTK,
// Krita, Inkscape) gets the pen as a pen (proximity, motion, pressure, tip, its buttons);
// any other gets it as the pointer, the tip as the left button and the pen's two buttons as
// the right and middle ones, so a pen works everywhere at least as a mouse does. The pen's
// point goes through the inverse warp like the pointer's.
#pragma once

#include "compositor/util/listener.hpp"
#include "compositor/wlr.hpp"

#include <functional>
#include <list>
#include <memory>

namespace bubbles {

struct InputTarget;

class Tablets {
public:
    // What the pen shares with the pointer, from the seat.
    struct Hooks {
        // The surface (through the inverse warp) under the cursor.
        std::function<InputTarget()> target;
        // The cursor moved (the pen as pointer): the seat's pointer path.
        std::function<void(wlr_input_device*, uint32_t time_msec)> pointer_moved;
        // A button of the pen as pointer: the seat's button path (modes, focus, the client).
        std::function<void(wlr_input_device*, uint32_t time_msec, uint32_t button, bool pressed)>
            pointer_button;
        // A pen's tip on a window: it is focused and raised, as by a click.
        std::function<void(const InputTarget&)> pressed_on;
        // Every move of the pen counts as activity for the idle timers.
        std::function<void()> activity;
    };
    Tablets(wl_display* display, wlr_seat* seat, wlr_cursor* cursor, Hooks hooks);
    ~Tablets();
    Tablets(const Tablets&) = delete;
    Tablets& operator=(const Tablets&) = delete;

    void add(wlr_input_device* device);
    // What the last pen's window gets it as: "tablet", "pointer", or null (none near).
    const char* pen_path() const;

private:
    struct Tablet {
        wlr_input_device* device;
        wlr_tablet_v2_tablet* v2;
        Listener destroy;
    };
    struct Tool {
        wlr_tablet_tool* wlr;
        wlr_tablet_v2_tablet_tool* v2;
        bool as_pointer = false, tip_down = false, near = false;
        Listener destroy;
    };
    Tablet* tablet_of(wlr_input_device* device);
    Tool& tool_of(wlr_tablet_tool* tool);
    // After the cursor moved to the pen's point: the window under it gets the pen.
    void moved(Tool& tool, Tablet& tablet, uint32_t time_msec);

    wlr_seat* seat_;
    wlr_cursor* cursor_;
    Hooks hooks_;
    wlr_tablet_manager_v2* manager_;
    std::list<std::unique_ptr<Tablet>> tablets_;
    std::list<std::unique_ptr<Tool>> tools_;
    const Tool* last_ = nullptr;
    Listener axis_, proximity_, tip_, button_;
};

} // namespace bubbles
