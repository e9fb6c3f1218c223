#include "mode.hpp"

#include <array>
#include <utility>

namespace bubbles {

namespace {

constexpr std::array<std::pair<Mode, const char*>, 17> names = {{
    {Mode::navigate, "navigate"},
    {Mode::move, "move"},
    {Mode::rotate, "rotate"},
    {Mode::scale, "scale"},
    {Mode::push, "push"},
    {Mode::focus, "focus"},
    {Mode::potential, "potential"},
    {Mode::clone, "clone"},
    {Mode::remove, "delete"},
    {Mode::trace, "trace"},
    {Mode::freeform, "freeform"},
    {Mode::align, "align"},
    {Mode::group, "group"},
    {Mode::cut, "cut"},
    {Mode::paste, "paste"},
    {Mode::cycle, "cycle"},
    {Mode::annotate, "annotate"},
}};

} // namespace

const char* mode_name(Mode mode) {
    for (const auto& [m, name] : names)
        if (m == mode) return name;
    return "?";
}

std::optional<Mode> mode_named(const std::string& name) {
    for (const auto& [m, n] : names)
        if (name == n) return m;
    return std::nullopt;
}

} // namespace bubbles
