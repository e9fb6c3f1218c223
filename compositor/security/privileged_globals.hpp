// The globals that see or drive the whole session (the control protocol, screencopy,
// data-control, virtual keyboards and pointers, foreign-toplevel management, input methods,
// output management, gamma control, input inhibition) are offered only to clients that may
// have them: none to a sandboxed client (a Flatpak app, known by the /.flatpak-info in its
// root), and, where the configuration names `privileged-clients`, only to those programs.
// Every other global is offered to everyone, as before.
#pragma once

#include "compositor/wlr.hpp"

#include <string>
#include <vector>

namespace bubbles {

class PrivilegedGlobals {
public:
    // Installs the display's global filter.
    explicit PrivilegedGlobals(wl_display* display);
    ~PrivilegedGlobals();
    PrivilegedGlobals(const PrivilegedGlobals&) = delete;
    PrivilegedGlobals& operator=(const PrivilegedGlobals&) = delete;

    // The programs (real paths) that alone may bind them; empty: any unsandboxed client.
    // Applies to globals offered from now on; what a client bound already stays bound.
    void allow_only(std::vector<std::string> programs) { programs_ = std::move(programs); }

    static bool is_privileged(const wl_interface& interface);
    bool may_bind(const wl_client& client) const;

private:
    static bool filter(const wl_client* client, const wl_global* global, void* data);
    wl_display* display_;
    std::vector<std::string> programs_;
};

} // namespace bubbles
