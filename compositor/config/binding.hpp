// A key binding of the configuration (`bind MODS+KEY ACTION`): which keys, and what they do.
// Parsed and checked when the configuration is read, so that a bad line is reported with its
// file and line and never half-applies; run by the seat (input/key_bindings).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace bubbles {

struct BindingAction {
    enum class Kind {
        exec,       // a command through /bin/sh
        close,      // ask the focused window to close
        focus_next, // the keyboard to the next bubble (and it to the front)
        focus_prev,
        plain,     // the focused bubble shown unwarped, or warped again
        menu,      // the pie menu at the pointer
        reload,    // read the configuration again
        exit,      // end the session
        operation, // a bubble operation by name, on the focused bubble
    } kind = Kind::exec;
    std::string command; // exec
    // Every action is run as this operation of the schema (control/operation_schema), with
    // these words for its binding_args(); the bubble or place it acts on is filled in then.
    std::string operation;
    std::vector<std::string> args;
};

struct Binding {
    uint32_t modifiers = 0; // WLR_MODIFIER_* bits
    uint32_t keysym = 0;    // lower case
    BindingAction action;
    std::string keys; // as written, for messages
};

// The words after `bind` and the text of the action: a binding, or what is wrong with it.
std::variant<Binding, std::string> parse_binding(const std::vector<std::string>& words,
                                                 const std::string& action_text);

} // namespace bubbles
