#include "privileged_globals.hpp"
#include "privileged_interfaces.hpp"

#include <algorithm>
#include <array>
#include <climits>
#include <cstring>
#include <string_view>
#include <sys/stat.h>
#include <unistd.h>

namespace bubbles {

namespace {

std::string proc_path(pid_t pid, const char* entry) {
    return "/proc/" + std::to_string(pid) + "/" + entry;
}

// Flatpak puts /.flatpak-info in the root of every sandbox it makes; the client's root is
// seen through /proc, whatever mount namespace it lives in.
bool sandboxed(pid_t pid) {
    struct stat info {};
    return stat((proc_path(pid, "root") + "/.flatpak-info").c_str(), &info) == 0;
}

std::string program_of(pid_t pid) {
    char path[PATH_MAX];
    const ssize_t n = readlink(proc_path(pid, "exe").c_str(), path, sizeof path - 1);
    return n > 0 ? std::string(path, size_t(n)) : std::string();
}

} // namespace

PrivilegedGlobals::PrivilegedGlobals(wl_display* display)
    : display_(display) {
    wl_display_set_global_filter(display_, &PrivilegedGlobals::filter, this);
}

PrivilegedGlobals::~PrivilegedGlobals() {
    wl_display_set_global_filter(display_, nullptr, nullptr);
}

bool PrivilegedGlobals::is_privileged(const wl_interface& interface) {
    return std::find(privileged_interfaces.begin(), privileged_interfaces.end(),
                     std::string_view(interface.name)) != privileged_interfaces.end();
}

bool PrivilegedGlobals::may_bind(const wl_client& client) const {
    pid_t pid = 0;
    // Every check is of the process at the socket's other end (SO_PEERCRED), as the kernel
    // saw it connect; a client whose process cannot be looked at gets nothing privileged.
    wl_client_get_credentials(const_cast<wl_client*>(&client), &pid, nullptr, nullptr);
    if (pid <= 0) return false;
    if (sandboxed(pid)) return false;
    if (programs_.empty()) return true;
    const std::string program = program_of(pid);
    return std::find(programs_.begin(), programs_.end(), program) != programs_.end();
}

bool PrivilegedGlobals::filter(const wl_client* client, const wl_global* global, void* data) {
    const auto* self = static_cast<const PrivilegedGlobals*>(data);
    const wl_interface* interface = wl_global_get_interface(global);
    return !interface || !is_privileged(*interface) || self->may_bind(*client);
}

} // namespace bubbles
