// Linux evdev key codes to the XT scancodes of QEMU's extended key events, for servers that
// take keys by their place on the keyboard rather than by keysym.
#pragma once

#include <cstdint>

namespace bubbles::vnc {

// 0 for a key with no XT code.
uint32_t xt_keycode(uint32_t evdev_code);

// The RFB button mask bit of a Linux button code (BTN_LEFT ...), 0 for none.
int rfb_button_bit(uint32_t evdev_button);

} // namespace bubbles::vnc
