// bubbles: a Wayland compositor whose windows are display bubbles.
#include "server.hpp"

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <getopt.h>
#include <string>
#include <unistd.h>

namespace {

void usage(FILE* out) {
    std::fprintf(out, "Usage: bubbles [options]\n"
                      "  -s, --startup CMD   run CMD (with /bin/sh) once the compositor is up\n"
                      "  -c, --config FILE   read FILE instead of $XDG_CONFIG_HOME/bubbles/config\n"
                      "  -C, --check-config  report problems in the configuration and exit\n"
                      "  -d, --debug         log everything wlroots says\n"
                      "  -q, --quiet         log errors only\n"
                      "  -v, --version       print the version\n"
                      "  -h, --help          this text\n");
}

// Desktop sessions started by a display manager read these from the systemd user manager
// and D-Bus; portals and activated services find the compositor that way.
void export_environment(const bubbles::Server& server) {
    const char* const vars =
        "WAYLAND_DISPLAY XDG_CURRENT_DESKTOP XDG_SESSION_TYPE DISPLAY XCURSOR_THEME XCURSOR_SIZE";
    if (std::system("command -v systemctl >/dev/null 2>&1 && systemctl --user show-environment "
                    ">/dev/null 2>&1") == 0)
        server.spawn(std::string("systemctl --user import-environment ") + vars);
    if (std::system("command -v dbus-update-activation-environment >/dev/null 2>&1") == 0 &&
        std::getenv("DBUS_SESSION_BUS_ADDRESS"))
        server.spawn(std::string("dbus-update-activation-environment ") + vars);
}

int on_signal(int signal, void* data) {
    auto* server = static_cast<bubbles::Server*>(data);
    if (signal == SIGHUP)
        server->reload_config();
    else
        server->terminate();
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    std::string startup;
    std::optional<std::string> config_path;
    bool check_only = false;
    wlr_log_importance level = WLR_INFO;
    const option options[] = {
        {"startup", required_argument, nullptr, 's'}, {"config", required_argument, nullptr, 'c'},
        {"check-config", no_argument, nullptr, 'C'},  {"debug", no_argument, nullptr, 'd'},
        {"quiet", no_argument, nullptr, 'q'},         {"version", no_argument, nullptr, 'v'},
        {"help", no_argument, nullptr, 'h'},          {nullptr, 0, nullptr, 0},
    };
    int c;
    while ((c = getopt_long(argc, argv, "s:c:Cdqvh", options, nullptr)) != -1) {
        switch (c) {
        case 's':
            startup = optarg;
            break;
        case 'c':
            config_path = std::string(optarg);
            break;
        case 'C':
            check_only = true;
            break;
        case 'd':
            level = WLR_DEBUG;
            break;
        case 'q':
            level = WLR_ERROR;
            break;
        case 'v':
            std::printf("bubbles %s\n", BUBBLES_VERSION);
            return 0;
        case 'h':
            usage(stdout);
            return 0;
        default:
            usage(stderr);
            return 2;
        }
    }
    if (optind < argc) {
        std::fprintf(stderr, "bubbles: unexpected argument '%s'\n", argv[optind]);
        usage(stderr);
        return 2;
    }

    bubbles::Config config = bubbles::Config::load(config_path);
    if (check_only) {
        for (const auto& p : config.problems) std::fprintf(stderr, "%s\n", p.text().c_str());
        return config.problems.empty() ? 0 : 1;
    }
    for (const auto& p : config.problems)
        std::fprintf(stderr, "bubbles: %s (line skipped)\n", p.text().c_str());
    config.problems.clear();

    wlr_log_init(level, nullptr);
    if (!std::getenv("XDG_CURRENT_DESKTOP")) setenv("XDG_CURRENT_DESKTOP", "bubbles:wlroots", 1);
    // What bubbles starts runs on its Wayland display, whatever session it was started from
    // (Qt 5 reads this to choose its platform; without it, Qt apps go to Xwayland).
    setenv("XDG_SESSION_TYPE", "wayland", 1);

    bubbles::Server server(std::move(config));
    std::string error;
    if (!server.start(error)) {
        std::fprintf(stderr, "bubbles: %s\n", error.c_str());
        return 1;
    }
    wl_event_source* signals[] = {
        wl_event_loop_add_signal(server.loop, SIGINT, on_signal, &server),
        wl_event_loop_add_signal(server.loop, SIGTERM, on_signal, &server),
        wl_event_loop_add_signal(server.loop, SIGHUP, on_signal, &server),
    };
    std::printf("WAYLAND_DISPLAY=%s\n", server.socket().c_str());
    if (const char* x = std::getenv("DISPLAY"); x && server.xwayland)
        std::printf("DISPLAY=%s\n", x);
    std::fflush(stdout);
    wlr_log(WLR_INFO, "running on WAYLAND_DISPLAY=%s", server.socket().c_str());

    export_environment(server);
    for (const auto& cmd : server.config.autostart) server.spawn(cmd);
    if (!startup.empty()) server.spawn(startup);

    server.run();
    for (wl_event_source* s : signals)
        if (s) wl_event_source_remove(s);
    return 0;
}
