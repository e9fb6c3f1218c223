#include "binding.hpp"

#include "compositor/control/operation_schema.hpp"

#include <xkbcommon/xkbcommon.h>

#include <cstdlib>
#include <map>

namespace bubbles {

namespace {

// wlroots' modifier bits (enum wlr_keyboard_modifier); the seat checks that they agree. This
// library is read by its tests without wlroots.
constexpr uint32_t shift = 1 << 0, ctrl = 1 << 2, alt = 1 << 3, logo = 1 << 6;

const std::map<std::string, uint32_t>& modifier_names() {
    static const std::map<std::string, uint32_t> names = {
        {"shift", shift}, {"ctrl", ctrl},  {"control", ctrl}, {"alt", alt},
        {"mod1", alt},    {"super", logo}, {"logo", logo},    {"mod4", logo},
    };
    return names;
}

std::string lower(std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

} // namespace

std::variant<Binding, std::string> parse_binding(const std::vector<std::string>& words,
                                                 const std::string& action_text) {
    if (words.size() < 2) return std::string("'bind' wants MODS+KEY ACTION");
    Binding b;
    b.keys = words[0];
    // The keys: modifiers and one key name, joined by '+' (a key may itself be "plus").
    std::string keys = words[0];
    for (size_t start = 0;;) {
        const size_t plus = keys.find('+', start);
        const std::string part =
            keys.substr(start, plus == std::string::npos ? plus : plus - start);
        if (plus == std::string::npos) {
            const xkb_keysym_t sym =
                xkb_keysym_from_name(part.c_str(), XKB_KEYSYM_CASE_INSENSITIVE);
            if (part.empty() || sym == XKB_KEY_NoSymbol)
                return "'" + part + "' is no key name (xkbcommon's, as in Return, q, F1, Tab)";
            b.keysym = xkb_keysym_to_lower(sym);
            break;
        }
        const auto m = modifier_names().find(lower(part));
        if (m == modifier_names().end())
            return "'" + part + "' is no modifier (Super, Shift, Ctrl, Alt)";
        b.modifiers |= m->second;
        start = plus + 1;
    }
    // The action: one of the schema's operations, some under names of their own.
    using Kind = BindingAction::Kind;
    const std::string& name = words[1];
    const std::vector<std::string> args(words.begin() + 2, words.end());
    BindingAction& a = b.action;
    struct Named {
        Kind kind;
        const char* operation;
    };
    static const std::map<std::string, Named> named_actions = {
        {"close", {Kind::close, "close"}}, {"plain", {Kind::plain, "plain"}},
        {"menu", {Kind::menu, "menu"}},    {"reload", {Kind::reload, "reload"}},
        {"exit", {Kind::exit, "exit"}},
    };
    if (name == "exec") {
        // The command is the text after the word exec, as written.
        const size_t at = action_text.find("exec");
        const size_t from = action_text.find_first_not_of(" \t", at + 4);
        if (args.empty() || from == std::string::npos) return std::string("'exec' wants a command");
        a.kind = Kind::exec;
        a.command = action_text.substr(from);
        a.operation = "exec";
        a.args = {a.command};
        return b;
    }
    if (const auto it = named_actions.find(name); it != named_actions.end()) {
        if (!args.empty()) return "'" + name + "' takes no argument";
        a.kind = it->second.kind;
        a.operation = it->second.operation;
        return b;
    }
    // focus next|prev moves the keyboard; focus DX DY is the focus change.
    if (name == "focus" && args.size() == 1) {
        if (args[0] != "next" && args[0] != "prev")
            return "'focus' wants next or prev (or DX DY, a focus change), not '" + args[0] + "'";
        a.kind = args[0] == "next" ? Kind::focus_next : Kind::focus_prev;
        a.operation = "keyboard-focus";
        a.args = args;
        return b;
    }
    const OperationSpec* op = find_operation_spec(name);
    if (!op || op->bind == BindTarget::none || op->bind == BindTarget::session)
        return "unknown action '" + name +
               "' (exec, close, focus next|prev, plain, menu, reload, exit, or an operation)";
    if (std::string e = check_binding_words(*op, args); !e.empty()) return e;
    a.kind = Kind::operation;
    a.operation = name;
    a.args = args;
    return b;
}

} // namespace bubbles
