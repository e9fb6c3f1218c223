#include "clients/vnc/key_codes.hpp"

#include <linux/input-event-codes.h>

namespace bubbles::vnc {

uint32_t xt_keycode(uint32_t evdev) {
    // The keys of the original PC keyboard have the same number in both.
    if ((evdev >= KEY_ESC && evdev <= KEY_KPDOT) || evdev == KEY_102ND || evdev == KEY_F11 ||
        evdev == KEY_F12)
        return evdev;
    // Keys sent with an 0xe0 prefix: the prefix becomes the high bit.
    struct Extended {
        uint32_t evdev, xt;
    };
    static constexpr Extended extended[] = {
        {KEY_KPENTER, 0x9c},   {KEY_RIGHTCTRL, 0x9d}, {KEY_KPSLASH, 0xb5}, {KEY_SYSRQ, 0xb7},
        {KEY_RIGHTALT, 0xb8},  {KEY_HOME, 0xc7},      {KEY_UP, 0xc8},      {KEY_PAGEUP, 0xc9},
        {KEY_LEFT, 0xcb},      {KEY_RIGHT, 0xcd},     {KEY_END, 0xcf},     {KEY_DOWN, 0xd0},
        {KEY_PAGEDOWN, 0xd1},  {KEY_INSERT, 0xd2},    {KEY_DELETE, 0xd3},  {KEY_LEFTMETA, 0xdb},
        {KEY_RIGHTMETA, 0xdc}, {KEY_COMPOSE, 0xdd},
    };
    for (const Extended& e : extended)
        if (e.evdev == evdev) return e.xt;
    return 0;
}

int rfb_button_bit(uint32_t button) {
    switch (button) {
    case BTN_LEFT:
        return 1 << 0;
    case BTN_MIDDLE:
        return 1 << 1;
    case BTN_RIGHT:
        return 1 << 2;
    case BTN_SIDE:
        return 1 << 7; // X's button 8, "back"
    default:
        return 0;
    }
}

} // namespace bubbles::vnc
