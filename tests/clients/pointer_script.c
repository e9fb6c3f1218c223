/* pointer-script: drives one virtual pointer through a list of steps and waits until the
 * compositor has handled each (a roundtrip), so that no step is lost when the client exits.
 *   pointer-script WIDTH HEIGHT STEP...
 *   move X Y            absolute motion to table point (X, Y) of a WIDTHxHEIGHT layout
 *   press N | release N button N (evdev code, 272 = left)
 *   click N             press and release
 *   scroll DY           vertical axis motion
 */
#include "client_util.h"
#include "wlr-virtual-pointer-unstable-v1-client-protocol.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <wayland-client.h>

static struct zwlr_virtual_pointer_manager_v1* manager;
static struct wl_seat* seat;

/* Events carry real timestamps, as a mouse's do: toolkits compare them (a menu ignores the
 * release of the click that opened it). */
static uint32_t now_ms(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (uint32_t)(t.tv_sec * 1000 + t.tv_nsec / 1000000);
}

int main(int argc, char** argv) {
    if (argc < 3) {
        fprintf(stderr, "usage: pointer-script WIDTH HEIGHT STEP...\n");
        return 2;
    }
    const unsigned width = (unsigned)atoi(argv[1]), height = (unsigned)atoi(argv[2]);
    struct wl_display* display = wl_display_connect(NULL);
    if (!display) {
        fprintf(stderr, "pointer-script: no Wayland display\n");
        return 1;
    }
    manager = bind_global(display, &zwlr_virtual_pointer_manager_v1_interface, 1);
    seat = bind_global(display, &wl_seat_interface, 1);
    if (!manager) {
        fprintf(stderr, "pointer-script: no virtual pointer manager\n");
        return 1;
    }
    struct zwlr_virtual_pointer_v1* pointer =
        zwlr_virtual_pointer_manager_v1_create_virtual_pointer(manager, seat);
    for (int i = 3; i < argc; ++i) {
        const char* step = argv[i];
        if (strcmp(step, "move") == 0 && i + 2 < argc) {
            const unsigned x = (unsigned)atoi(argv[i + 1]), y = (unsigned)atoi(argv[i + 2]);
            zwlr_virtual_pointer_v1_motion_absolute(pointer, now_ms(), x, y, width, height);
            i += 2;
        } else if ((strcmp(step, "press") == 0 || strcmp(step, "release") == 0) && i + 1 < argc) {
            zwlr_virtual_pointer_v1_button(pointer, now_ms(), (uint32_t)atoi(argv[i + 1]),
                                           step[0] == 'p' ? WL_POINTER_BUTTON_STATE_PRESSED
                                                          : WL_POINTER_BUTTON_STATE_RELEASED);
            i += 1;
        } else if (strcmp(step, "click") == 0 && i + 1 < argc) {
            const uint32_t button = (uint32_t)atoi(argv[i + 1]);
            zwlr_virtual_pointer_v1_button(pointer, now_ms(), button,
                                           WL_POINTER_BUTTON_STATE_PRESSED);
            zwlr_virtual_pointer_v1_frame(pointer);
            zwlr_virtual_pointer_v1_button(pointer, now_ms(), button,
                                           WL_POINTER_BUTTON_STATE_RELEASED);
            i += 1;
        } else if (strcmp(step, "scroll") == 0 && i + 1 < argc) {
            zwlr_virtual_pointer_v1_axis(pointer, now_ms(), WL_POINTER_AXIS_VERTICAL_SCROLL,
                                         wl_fixed_from_double(atof(argv[i + 1])));
            i += 1;
        } else {
            fprintf(stderr, "pointer-script: bad step '%s'\n", step);
            return 2;
        }
        zwlr_virtual_pointer_v1_frame(pointer);
        /* The compositor has handled the step once the roundtrip returns. */
        wl_display_roundtrip(display);
    }
    zwlr_virtual_pointer_v1_destroy(pointer);
    wl_display_roundtrip(display);
    wl_display_disconnect(display);
    return 0;
}
