/* A client of wlr-output-power-management, as wlopm is (Debian 12 packages no such tool):
 *   output-power on|off   sets the first output's mode, and exits once the output says so
 *   output-power watch    prints every mode the output reports ("mode on", "mode off")
 * It prints "failed" and exits 1 when the compositor refuses the output. */
#include "client_util.h"
#include "wlr-output-power-management-unstable-v1-client-protocol.h"

#include <stdio.h>
#include <string.h>

struct state {
    int mode; /* last mode reported, -1 before any */
    int failed;
};

static void handle_mode(void* data, struct zwlr_output_power_v1* power, uint32_t mode) {
    (void)power;
    struct state* st = data;
    st->mode = (int)mode;
    printf("mode %s\n", mode == ZWLR_OUTPUT_POWER_V1_MODE_ON ? "on" : "off");
    fflush(stdout);
}

static void handle_failed(void* data, struct zwlr_output_power_v1* power) {
    (void)power;
    struct state* st = data;
    st->failed = 1;
    printf("failed\n");
    fflush(stdout);
}

static const struct zwlr_output_power_v1_listener power_listener = {
    .mode = handle_mode,
    .failed = handle_failed,
};

int main(int argc, char** argv) {
    const char* what = argc > 1 ? argv[1] : "";
    const int watch = strcmp(what, "watch") == 0;
    if (!watch && strcmp(what, "on") != 0 && strcmp(what, "off") != 0) {
        fprintf(stderr, "usage: output-power on|off|watch\n");
        return 2;
    }
    struct wl_display* display = wl_display_connect(NULL);
    if (!display) {
        fprintf(stderr, "output-power: no Wayland display\n");
        return 1;
    }
    struct zwlr_output_power_manager_v1* manager =
        bind_global(display, &zwlr_output_power_manager_v1_interface, 1);
    struct wl_output* output = bind_global(display, &wl_output_interface, 1);
    if (!manager || !output) {
        fprintf(stderr, "output-power: no output power manager or no output\n");
        return 1;
    }
    struct state st = {.mode = -1, .failed = 0};
    struct zwlr_output_power_v1* power =
        zwlr_output_power_manager_v1_get_output_power(manager, output);
    zwlr_output_power_v1_add_listener(power, &power_listener, &st);
    if (wl_display_roundtrip(display) < 0 || st.failed) return 1;
    if (watch) {
        while (wl_display_dispatch(display) >= 0 && !st.failed) {
        }
        return st.failed;
    }
    const int want =
        strcmp(what, "on") == 0 ? ZWLR_OUTPUT_POWER_V1_MODE_ON : ZWLR_OUTPUT_POWER_V1_MODE_OFF;
    zwlr_output_power_v1_set_mode(power, (uint32_t)want);
    while (st.mode != want && !st.failed && wl_display_dispatch(display) >= 0) {
    }
    return st.mode == want ? 0 : 1;
}
