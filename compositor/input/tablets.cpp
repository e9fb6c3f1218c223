#include "tablets.hpp"

#include "compositor/input/seat.hpp"

#include <cmath>
#include <linux/input-event-codes.h>

namespace bubbles {

Tablets::Tablets(wl_display* display, wlr_seat* seat, wlr_cursor* cursor, Hooks hooks)
    : seat_(seat)
    , cursor_(cursor)
    , hooks_(std::move(hooks))
    , manager_(wlr_tablet_v2_create(display)) {
    axis_.connect(&cursor->events.tablet_tool_axis, [this](void* data) {
        const auto* ev = static_cast<wlr_event_tablet_tool_axis*>(data);
        Tablet* tablet = tablet_of(ev->device);
        if (!tablet) return;
        Tool& tool = tool_of(ev->tool);
        if (ev->updated_axes & (WLR_TABLET_TOOL_AXIS_X | WLR_TABLET_TOOL_AXIS_Y)) {
            wlr_cursor_warp_absolute(
                cursor_, ev->device,
                (ev->updated_axes & WLR_TABLET_TOOL_AXIS_X) ? ev->x : std::nan(""),
                (ev->updated_axes & WLR_TABLET_TOOL_AXIS_Y) ? ev->y : std::nan(""));
            moved(tool, *tablet, ev->time_msec);
        }
        if (!tool.as_pointer && (ev->updated_axes & WLR_TABLET_TOOL_AXIS_PRESSURE))
            wlr_tablet_v2_tablet_tool_notify_pressure(tool.v2, ev->pressure);
    });
    proximity_.connect(&cursor->events.tablet_tool_proximity, [this](void* data) {
        const auto* ev = static_cast<wlr_event_tablet_tool_proximity*>(data);
        Tablet* tablet = tablet_of(ev->device);
        if (!tablet) return;
        Tool& tool = tool_of(ev->tool);
        if (ev->state == WLR_TABLET_TOOL_PROXIMITY_IN) {
            tool.near = true;
            wlr_cursor_warp_absolute(cursor_, ev->device, ev->x, ev->y);
            moved(tool, *tablet, ev->time_msec);
            return;
        }
        tool.near = false;
        if (tool.as_pointer && tool.tip_down)
            hooks_.pointer_button(ev->device, ev->time_msec, BTN_LEFT, false);
        tool.tip_down = false;
        wlr_tablet_v2_tablet_tool_notify_proximity_out(tool.v2);
    });
    tip_.connect(&cursor->events.tablet_tool_tip, [this](void* data) {
        const auto* ev = static_cast<wlr_event_tablet_tool_tip*>(data);
        if (!tablet_of(ev->device)) return;
        Tool& tool = tool_of(ev->tool);
        const bool down = ev->state == WLR_TABLET_TOOL_TIP_DOWN;
        tool.tip_down = down;
        if (tool.as_pointer) {
            hooks_.pointer_button(ev->device, ev->time_msec, BTN_LEFT, down);
            return;
        }
        if (down) {
            hooks_.pressed_on(hooks_.target());
            wlr_tablet_v2_tablet_tool_notify_down(tool.v2);
        } else {
            wlr_tablet_v2_tablet_tool_notify_up(tool.v2);
        }
    });
    button_.connect(&cursor->events.tablet_tool_button, [this](void* data) {
        const auto* ev = static_cast<wlr_event_tablet_tool_button*>(data);
        if (!tablet_of(ev->device)) return;
        Tool& tool = tool_of(ev->tool);
        const bool pressed = ev->state == WLR_BUTTON_PRESSED;
        if (tool.as_pointer) {
            // The pen's lower button is the right one, the upper the middle one.
            const uint32_t button = ev->button == BTN_STYLUS2 ? BTN_MIDDLE : BTN_RIGHT;
            hooks_.pointer_button(ev->device, ev->time_msec, button, pressed);
            return;
        }
        wlr_tablet_v2_tablet_tool_notify_button(tool.v2, ev->button,
                                                pressed ? ZWP_TABLET_PAD_V2_BUTTON_STATE_PRESSED
                                                        : ZWP_TABLET_PAD_V2_BUTTON_STATE_RELEASED);
    });
}

Tablets::~Tablets() {
    tools_.clear();
    tablets_.clear();
}

void Tablets::add(wlr_input_device* device) {
    auto entry = std::make_unique<Tablet>();
    Tablet* t = entry.get();
    t->device = device;
    t->v2 = wlr_tablet_create(manager_, seat_, device);
    tablets_.push_back(std::move(entry));
    t->destroy.connect(&device->events.destroy, [this, t](void*) {
        tablets_.remove_if([t](const auto& x) { return x.get() == t; });
    });
}

const char* Tablets::pen_path() const {
    if (!last_ || !last_->near) return nullptr;
    return last_->as_pointer ? "pointer" : "tablet";
}

Tablets::Tablet* Tablets::tablet_of(wlr_input_device* device) {
    for (const auto& t : tablets_)
        if (t->device == device) return t.get();
    return nullptr;
}

Tablets::Tool& Tablets::tool_of(wlr_tablet_tool* wlr) {
    for (const auto& t : tools_)
        if (t->wlr == wlr) return *t;
    auto entry = std::make_unique<Tool>();
    Tool* t = entry.get();
    t->wlr = wlr;
    t->v2 = wlr_tablet_tool_create(manager_, seat_, wlr);
    tools_.push_back(std::move(entry));
    t->destroy.connect(&wlr->events.destroy, [this, t](void*) {
        if (last_ == t) last_ = nullptr;
        tools_.remove_if([t](const auto& x) { return x.get() == t; });
    });
    return *t;
}

void Tablets::moved(Tool& tool, Tablet& tablet, uint32_t time_msec) {
    last_ = &tool;
    hooks_.activity();
    // A pen that is down keeps its window (wlroots holds the implicit grab).
    if (!tool.as_pointer && tool.tip_down && tool.v2->focused_surface) {
        const InputTarget t = hooks_.target();
        if (t.surface == tool.v2->focused_surface)
            wlr_tablet_v2_tablet_tool_notify_motion(tool.v2, t.sx, t.sy);
        return;
    }
    const InputTarget t = hooks_.target();
    if (t.surface && wlr_surface_accepts_tablet_v2(tablet.v2, t.surface)) {
        if (tool.as_pointer) wlr_seat_pointer_clear_focus(seat_);
        tool.as_pointer = false;
        if (tool.v2->focused_surface != t.surface)
            wlr_tablet_v2_tablet_tool_notify_proximity_in(tool.v2, tablet.v2, t.surface);
        wlr_tablet_v2_tablet_tool_notify_motion(tool.v2, t.sx, t.sy);
        return;
    }
    if (!tool.as_pointer && tool.v2->focused_surface)
        wlr_tablet_v2_tablet_tool_notify_proximity_out(tool.v2);
    tool.as_pointer = true;
    hooks_.pointer_moved(tablet.device, time_msec);
    wlr_seat_pointer_notify_frame(seat_);
}

} // namespace bubbles
