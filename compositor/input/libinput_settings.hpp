// The configuration's `input` lines applied to a libinput device (a touchpad taps, a
// left-handed mouse swaps its buttons). Devices that are not libinput's (virtual pointers,
// lasers, the headless backend's) have no such settings and are left alone.
#pragma once

#include "compositor/config/input_settings.hpp"
#include "compositor/wlr.hpp"

#include <vector>

namespace bubbles {

// The kind of device for `type:` lines: "touchpad", "pointer", "touch", or empty.
std::string input_kind(wlr_input_device* device);
// What none of the lines for the device sets is left as libinput has it.
void apply_input_settings(wlr_input_device* device, const std::vector<InputSettings>& lines);

} // namespace bubbles
