#include "binding.hpp"

#include <xkbcommon/xkbcommon.h>

#include <charconv>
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

bool is_number(const std::string& s) {
    char* end = nullptr;
    std::strtod(s.c_str(), &end);
    return !s.empty() && end == s.c_str() + s.size();
}

} // namespace

const BindableOperation* bindable_operation(const std::string& name) {
    static const std::vector<BindableOperation> table = {
        {"rotate", {"degrees"}},
        {"scale", {"factor"}},
        {"aspect", {"ratio"}},
        {"vdelta", {"value"}},
        {"ddelta", {"value"}},
        {"move", {"x", "y"}},
        {"focus", {"dx", "dy"}},
        {"push", {"vx", "vy"}},
        {"align", {"dx", "dy", "zoom", "angle"}},
        {"mode", {"mode"}, false},
        {"pin", {"state"}, false},
        {"clone", {}},
        {"delete", {}},
        {"cut", {}},
        {"paste", {}},
        {"cycle", {}},
        {"undo", {}},
        {"raise", {}},
        {"lower", {}},
        {"ungroup", {}},
        {"clear-annotations", {}},
    };
    for (const auto& op : table)
        if (name == op.name) return &op;
    return nullptr;
}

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
    // The action.
    using Kind = BindingAction::Kind;
    const std::string& name = words[1];
    const size_t argc = words.size() - 2;
    BindingAction& a = b.action;
    const auto no_args = [&](Kind kind) -> std::optional<std::string> {
        if (argc) return "'" + name + "' takes no argument";
        a.kind = kind;
        return std::nullopt;
    };
    static const std::map<std::string, Kind> plain_actions = {
        {"close", Kind::close},   {"plain", Kind::plain}, {"menu", Kind::menu},
        {"reload", Kind::reload}, {"exit", Kind::exit},
    };
    if (name == "exec") {
        // The command is the text after the word exec, as written.
        const size_t at = action_text.find("exec");
        const size_t from = action_text.find_first_not_of(" \t", at + 4);
        if (argc == 0 || from == std::string::npos) return std::string("'exec' wants a command");
        a.kind = Kind::exec;
        a.command = action_text.substr(from);
        return b;
    }
    if (const auto it = plain_actions.find(name); it != plain_actions.end()) {
        if (auto e = no_args(it->second)) return *e;
        return b;
    }
    if (name == "focus" && argc == 1) {
        if (words[2] != "next" && words[2] != "prev")
            return "'focus' wants next or prev (or DX DY, a focus change), not '" + words[2] + "'";
        a.kind = words[2] == "next" ? Kind::focus_next : Kind::focus_prev;
        return b;
    }
    const BindableOperation* op = bindable_operation(name);
    if (!op)
        return "unknown action '" + name +
               "' (exec, close, focus next|prev, plain, menu, reload, exit, or an operation)";
    if (argc != op->keys.size())
        return "'" + name + "' takes " + std::to_string(op->keys.size()) + " argument" +
               (op->keys.size() == 1 ? "" : "s") + " after the bubble, not " + std::to_string(argc);
    for (size_t i = 2; i < words.size(); ++i)
        if (op->numbers && !is_number(words[i]))
            return "'" + name + "' wants numbers, not '" + words[i] + "'";
    a.kind = Kind::operation;
    a.operation = name;
    a.args.assign(words.begin() + 2, words.end());
    return b;
}

} // namespace bubbles
