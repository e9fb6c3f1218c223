#include "key_bindings.hpp"

#include "compositor/bubble/bubble.hpp"
#include "compositor/control/control_server.hpp"
#include "compositor/input/seat.hpp"
#include "compositor/interact/interaction.hpp"
#include "compositor/server.hpp"

#include <nlohmann/json.hpp>

#include <cstdlib>

namespace bubbles {

static_assert(WLR_MODIFIER_SHIFT == 1 << 0 && WLR_MODIFIER_CTRL == 1 << 2 &&
                  WLR_MODIFIER_ALT == 1 << 3 && WLR_MODIFIER_LOGO == 1 << 6,
              "config/binding.cpp writes modifiers as wlroots' bits");

const Binding* match_binding(const std::vector<Binding>& bindings, uint32_t modifiers,
                             const xkb_keysym_t* level0, int n0, const xkb_keysym_t* translated,
                             int n) {
    // Caps Lock and Num Lock (Mod2) change no binding.
    const uint32_t mods = modifiers & ~uint32_t(WLR_MODIFIER_CAPS | WLR_MODIFIER_MOD2);
    const auto matches = [&](const Binding& b, const xkb_keysym_t* syms, int count) {
        for (int i = 0; i < count; ++i)
            if (xkb_keysym_to_lower(syms[i]) == b.keysym) return true;
        return false;
    };
    for (const Binding& b : bindings)
        if (b.modifiers == mods && (matches(b, level0, n0) || matches(b, translated, n))) return &b;
    return nullptr;
}

namespace {

// The bubble after (or before) the focused one in stacking order, wrapping round; it comes
// to the front, so that `next` goes through every bubble in turn.
Bubble* neighbour(Server& server, bool next) {
    const auto& all = server.bubbles();
    if (all.empty()) return nullptr;
    const Bubble* focused = server.seat->focused();
    size_t at = all.size() - 1;
    for (size_t i = 0; i < all.size(); ++i)
        if (all[i].get() == focused) at = i;
    const size_t to = next ? (at + 1) % all.size() : (at + all.size() - 1) % all.size();
    return all[to].get();
}

bool run_operation(Server& server, const BindingAction& a) {
    const BindableOperation* op = bindable_operation(a.operation);
    Bubble* focused = server.seat->focused();
    nlohmann::json doc = {{"op", a.operation}};
    if (a.operation == "paste") {
        doc["x"] = server.seat->cursor->x;
        doc["y"] = server.seat->cursor->y;
    } else {
        if (!focused) {
            wlr_log(WLR_INFO, "binding: %s needs a focused bubble", a.operation.c_str());
            return false;
        }
        if (a.operation == "delete" || a.operation == "cut")
            doc["ids"] = {focused->id()};
        else
            doc["id"] = focused->id();
    }
    for (size_t i = 0; op && i < op->keys.size() && i < a.args.size(); ++i)
        doc[op->keys[i]] = op->numbers ? nlohmann::json(std::strtod(a.args[i].c_str(), nullptr))
                                       : nlohmann::json(a.args[i]);
    std::string out;
    uint32_t code = 0;
    if (server.control->run_json(doc.dump(), out, code)) return true;
    wlr_log(WLR_INFO, "binding: %s: %s", a.operation.c_str(), out.c_str());
    return false;
}

} // namespace

bool run_binding(Server& server, const BindingAction& a) {
    using Kind = BindingAction::Kind;
    switch (a.kind) {
    case Kind::exec:
        server.spawn(a.command);
        return true;
    case Kind::close:
        if (Bubble* b = server.seat->focused()) {
            b->content().close();
            return true;
        }
        return false;
    case Kind::focus_next:
    case Kind::focus_prev:
        if (Bubble* b = neighbour(server, a.kind == Kind::focus_next)) {
            server.raise(*b);
            server.seat->focus(b);
            return true;
        }
        return false;
    case Kind::plain:
        if (Bubble* b = server.seat->focused()) return !server.operations.plain(b->id());
        return false;
    case Kind::menu:
        server.interaction->open_menu(nullptr, {server.seat->cursor->x, server.seat->cursor->y});
        return true;
    case Kind::reload:
        server.reload_config();
        return true;
    case Kind::exit:
        server.terminate();
        return true;
    case Kind::operation:
        return run_operation(server, a);
    }
    return false;
}

} // namespace bubbles
