#include "key_bindings.hpp"

#include "compositor/bubble/bubble.hpp"
#include "compositor/control/commands.hpp"
#include "compositor/control/operation_schema.hpp"
#include "compositor/input/seat.hpp"
#include "compositor/server.hpp"

#include <nlohmann/json.hpp>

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

bool run_binding(Server& server, const BindingAction& a) {
    const OperationSpec* op = find_operation_spec(a.operation);
    if (!op) {
        wlr_log(WLR_ERROR, "binding: '%s' is no operation", a.operation.c_str());
        return false;
    }
    nlohmann::json doc = document_from_binding(*op, a.args);
    const Bubble* focused = server.seat->focused();
    switch (op->bind) {
    case BindTarget::focused_bubble:
    case BindTarget::focused_bubbles:
        if (!focused) {
            wlr_log(WLR_INFO, "binding: %s needs a focused bubble", a.operation.c_str());
            return false;
        }
        if (op->bind == BindTarget::focused_bubbles)
            doc["ids"] = {focused->id()};
        else
            doc["id"] = focused->id();
        break;
    case BindTarget::pointer:
        doc["x"] = server.seat->cursor->x;
        doc["y"] = server.seat->cursor->y;
        break;
    case BindTarget::session:
    case BindTarget::none:
        break;
    }
    const CommandResult r = run_command(server, doc);
    if (!r.ok()) wlr_log(WLR_INFO, "binding: %s: %s", a.operation.c_str(), r.error.c_str());
    return r.ok();
}

} // namespace bubbles
