// Where the compositor keeps what it learns and must find again after a restart (layouts,
// measured laser colours): $XDG_STATE_HOME/bubbles, else ~/.local/state/bubbles.
#pragma once

#include <cstdlib>
#include <string>

namespace bubbles {

inline std::string state_dir() {
    if (const char* xdg = std::getenv("XDG_STATE_HOME"); xdg && *xdg)
        return std::string(xdg) + "/bubbles";
    if (const char* home = std::getenv("HOME"); home && *home)
        return std::string(home) + "/.local/state/bubbles";
    return "/tmp/bubbles-state";
}

} // namespace bubbles
