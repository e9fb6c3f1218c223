// The implementations of input devices the compositor makes itself (lasers, scripted touch
// screens, pens and touchpads): their parts belong to their owners, so wlroots' destroy
// hooks have nothing to free.
#pragma once

#include "compositor/wlr.hpp"

namespace bubbles {

extern const wlr_input_device_impl inert_device_impl;
extern const wlr_pointer_impl inert_pointer_impl;
extern const wlr_touch_impl inert_touch_impl;
extern const wlr_tablet_impl inert_tablet_impl;

} // namespace bubbles
