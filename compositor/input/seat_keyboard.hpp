// A keyboard of the seat (internal to input/seat*.cpp): its device, whether it is a virtual
// keyboard, and its signals. Each key goes to the bindings, then to the input method or
// the client with the keyboard.
#pragma once

#include "seat.hpp"

namespace bubbles {

struct Seat::Keyboard {
    Keyboard(Seat& owner, wlr_input_device* dev, bool is_virtual);
    void handle_key(wlr_event_keyboard_key* event);

    Seat& seat;
    wlr_input_device* device;
    bool virtual_device;
    Listener modifiers, key, keymap, destroy;
};

} // namespace bubbles
