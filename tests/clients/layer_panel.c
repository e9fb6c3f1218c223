/* layer-panel [RRGGBB] [--output N] [--popup]: a layer-shell panel for the tests, a solid
 * band 48 pixels high anchored to the top edge of an output (the compositor's choice, or the
 * N-th wl_output announced, 0 the first) in the top layer. Prints "configured W H" once it
 * has drawn, and "closed" when the compositor closes it (then exits). With --popup a left
 * press on the panel opens a 200 × 150 green popup below the point pressed, as a panel's
 * menu does: it prints "popup at X Y" (panel coordinates) once drawn, and "popup pointer X Y"
 * for the pointer's motion over it. */
#include "client_util.h"
#include "wlr-layer-shell-unstable-v1-client-protocol.h"
#include "xdg-shell-client-protocol.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <wayland-client.h>

static struct wl_compositor* compositor;
static struct wl_shm* shm;
static struct zwlr_layer_shell_v1* layer_shell;
static struct xdg_wm_base* wm_base;
static struct wl_surface* surface;
static struct zwlr_layer_surface_v1* layer;
static uint32_t colour = 0xff3366aau;
static int configured;

static struct wl_surface* popup_surface;
static int popup_x, popup_y, popup_drawn;
static double pointer_x;

static void draw(uint32_t width, uint32_t height) {
    wl_surface_attach(surface, solid_buffer(shm, (int)width, (int)height, colour & 0xffffffu), 0,
                      0);
    wl_surface_damage(surface, 0, 0, (int32_t)width, (int32_t)height);
    wl_surface_commit(surface);
}

static void on_configure(void* data, struct zwlr_layer_surface_v1* l, uint32_t serial,
                         uint32_t width, uint32_t height) {
    (void)data;
    zwlr_layer_surface_v1_ack_configure(l, serial);
    draw(width, height);
    if (!configured) {
        printf("configured %u %u\n", width, height);
        fflush(stdout);
    }
    configured = 1;
}

static void on_closed(void* data, struct zwlr_layer_surface_v1* l) {
    (void)data;
    (void)l;
    printf("closed\n");
    fflush(stdout);
    exit(0);
}

static const struct zwlr_layer_surface_v1_listener layer_listener = {on_configure, on_closed};

static void on_ping(void* data, struct xdg_wm_base* base, uint32_t serial) {
    (void)data;
    xdg_wm_base_pong(base, serial);
}

static const struct xdg_wm_base_listener wm_base_listener = {on_ping};

static void on_popup_configure(void* data, struct xdg_popup* popup, int32_t x, int32_t y,
                               int32_t width, int32_t height) {
    (void)data;
    (void)popup;
    (void)width;
    (void)height;
    popup_x = x;
    popup_y = y;
}

static void on_popup_done(void* data, struct xdg_popup* popup) {
    (void)data;
    (void)popup;
}

static const struct xdg_popup_listener popup_listener = {.configure = on_popup_configure,
                                                         .popup_done = on_popup_done};

static void on_popup_surface_configure(void* data, struct xdg_surface* xdg, uint32_t serial) {
    (void)data;
    xdg_surface_ack_configure(xdg, serial);
    if (popup_drawn) {
        wl_surface_commit(popup_surface);
        return;
    }
    wl_surface_attach(popup_surface, solid_buffer(shm, 200, 150, 0x33aa66), 0, 0);
    wl_surface_damage(popup_surface, 0, 0, 200, 150);
    wl_surface_commit(popup_surface);
    popup_drawn = 1;
    printf("popup at %d %d\n", popup_x, popup_y);
    fflush(stdout);
}

static const struct xdg_surface_listener popup_surface_listener = {on_popup_surface_configure};

static void open_popup(void) {
    struct xdg_positioner* positioner = xdg_wm_base_create_positioner(wm_base);
    xdg_positioner_set_size(positioner, 200, 150);
    xdg_positioner_set_anchor_rect(positioner, (int32_t)pointer_x, 0, 1, 48);
    xdg_positioner_set_anchor(positioner, XDG_POSITIONER_ANCHOR_BOTTOM_LEFT);
    xdg_positioner_set_gravity(positioner, XDG_POSITIONER_GRAVITY_BOTTOM_RIGHT);
    popup_surface = wl_compositor_create_surface(compositor);
    struct xdg_surface* xdg = xdg_wm_base_get_xdg_surface(wm_base, popup_surface);
    xdg_surface_add_listener(xdg, &popup_surface_listener, NULL);
    struct xdg_popup* popup = xdg_surface_get_popup(xdg, NULL, positioner);
    xdg_popup_add_listener(popup, &popup_listener, NULL);
    zwlr_layer_surface_v1_get_popup(layer, popup);
    xdg_positioner_destroy(positioner);
    wl_surface_commit(popup_surface);
}

static struct wl_surface* pointer_surface;

static void on_pointer_enter(void* data, struct wl_pointer* pointer, uint32_t serial,
                             struct wl_surface* s, wl_fixed_t x, wl_fixed_t y) {
    (void)data;
    (void)pointer;
    (void)serial;
    (void)y;
    pointer_surface = s;
    pointer_x = wl_fixed_to_double(x);
}

static void on_pointer_leave(void* data, struct wl_pointer* pointer, uint32_t serial,
                             struct wl_surface* s) {
    (void)data;
    (void)pointer;
    (void)serial;
    (void)s;
    pointer_surface = NULL;
}

static void on_pointer_motion(void* data, struct wl_pointer* pointer, uint32_t time, wl_fixed_t x,
                              wl_fixed_t y) {
    (void)data;
    (void)pointer;
    (void)time;
    pointer_x = wl_fixed_to_double(x);
    if (pointer_surface && pointer_surface == popup_surface) {
        printf("popup pointer %.1f %.1f\n", wl_fixed_to_double(x), wl_fixed_to_double(y));
        fflush(stdout);
    }
}

static void on_pointer_button(void* data, struct wl_pointer* pointer, uint32_t serial,
                              uint32_t time, uint32_t button, uint32_t state) {
    (void)data;
    (void)pointer;
    (void)serial;
    (void)time;
    if (button == 0x110 /* BTN_LEFT */ && state == WL_POINTER_BUTTON_STATE_PRESSED &&
        pointer_surface == surface && !popup_surface)
        open_popup();
}

/* Bound at version 1: only these events come. */
static const struct wl_pointer_listener pointer_listener = {
    .enter = on_pointer_enter,
    .leave = on_pointer_leave,
    .motion = on_pointer_motion,
    .button = on_pointer_button,
    .axis = ignore_pointer_axis,
};

int main(int argc, char** argv) {
    int output_index = -1, popup = 0;
    for (int i = 1; i < argc; ++i) {
        if (strcmp(argv[i], "--output") == 0 && i + 1 < argc)
            output_index = atoi(argv[++i]);
        else if (strcmp(argv[i], "--popup") == 0)
            popup = 1;
        else
            colour = 0xff000000u | (uint32_t)strtoul(argv[i], NULL, 16);
    }
    struct wl_display* display = wl_display_connect(NULL);
    if (!display) {
        fprintf(stderr, "layer-panel: no Wayland display\n");
        return 1;
    }
    compositor = bind_global(display, &wl_compositor_interface, 4);
    shm = bind_global(display, &wl_shm_interface, 1);
    layer_shell = bind_global(display, &zwlr_layer_shell_v1_interface, 1);
    if (!compositor || !shm || !layer_shell) {
        fprintf(stderr, "layer-panel: the compositor lacks wl_compositor, wl_shm or layer-shell\n");
        return 1;
    }
    struct wl_output* output = NULL;
    if (output_index >= 0 &&
        !(output = bind_nth_global(display, &wl_output_interface, 1, output_index))) {
        fprintf(stderr, "layer-panel: there is no wl_output %d\n", output_index);
        return 1;
    }
    if (popup) {
        wm_base = bind_global(display, &xdg_wm_base_interface, 1);
        struct wl_seat* seat = bind_global(display, &wl_seat_interface, 1);
        if (!wm_base || !seat) {
            fprintf(stderr, "layer-panel: the compositor lacks xdg_wm_base or wl_seat\n");
            return 1;
        }
        xdg_wm_base_add_listener(wm_base, &wm_base_listener, NULL);
        /* bubbles always offers a pointer. */
        wl_pointer_add_listener(wl_seat_get_pointer(seat), &pointer_listener, NULL);
    }
    surface = wl_compositor_create_surface(compositor);
    layer = zwlr_layer_shell_v1_get_layer_surface(layer_shell, surface, output,
                                                  ZWLR_LAYER_SHELL_V1_LAYER_TOP, "panel");
    zwlr_layer_surface_v1_add_listener(layer, &layer_listener, NULL);
    zwlr_layer_surface_v1_set_size(layer, 0, 48);
    zwlr_layer_surface_v1_set_anchor(layer, ZWLR_LAYER_SURFACE_V1_ANCHOR_TOP |
                                                ZWLR_LAYER_SURFACE_V1_ANCHOR_LEFT |
                                                ZWLR_LAYER_SURFACE_V1_ANCHOR_RIGHT);
    zwlr_layer_surface_v1_set_exclusive_zone(layer, 48);
    wl_surface_commit(surface);
    while (wl_display_dispatch(display) >= 0) {
    }
    return 0;
}
