// The configuration's key bindings at work: the binding a key press matches, and what its
// action does. Every action is an operation document run by control/commands, the way the
// control protocol runs bubblectl's, so a key does exactly what the same command does.
#pragma once

#include "compositor/config/binding.hpp"

#include <xkbcommon/xkbcommon.h>

#include <vector>

namespace bubbles {

class Server;

// The binding for a press with these modifiers, whose key gives `syms` at its first level
// (Tab, not the ISO_Left_Tab of Shift+Tab) or as translated now; null when none.
const Binding* match_binding(const std::vector<Binding>& bindings, uint32_t modifiers,
                             const xkb_keysym_t* level0, int n0, const xkb_keysym_t* translated,
                             int n);

// Runs the action's operation on the focused bubble (or at the pointer); false (and a line
// in the log) when it could not.
bool run_binding(Server& server, const BindingAction& action);

} // namespace bubbles
