/* layer-panel [RRGGBB]: a layer-shell panel for the tests, a solid band 48 pixels high
 * anchored to the top edge of the output in the top layer. Prints "configured W H" once it
 * has drawn. */
#include "client_util.h"
#include "wlr-layer-shell-unstable-v1-client-protocol.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <wayland-client.h>

static struct wl_compositor* compositor;
static struct wl_shm* shm;
static struct zwlr_layer_shell_v1* layer_shell;
static struct wl_surface* surface;
static uint32_t colour = 0xff3366aau;
static int configured;

static void draw(uint32_t width, uint32_t height) {
    wl_surface_attach(surface, solid_buffer(shm, (int)width, (int)height, colour & 0xffffffu), 0,
                      0);
    wl_surface_damage(surface, 0, 0, (int32_t)width, (int32_t)height);
    wl_surface_commit(surface);
}

static void on_configure(void* data, struct zwlr_layer_surface_v1* layer, uint32_t serial,
                         uint32_t width, uint32_t height) {
    (void)data;
    zwlr_layer_surface_v1_ack_configure(layer, serial);
    draw(width, height);
    if (!configured) {
        printf("configured %u %u\n", width, height);
        fflush(stdout);
    }
    configured = 1;
}

static void on_closed(void* data, struct zwlr_layer_surface_v1* layer) {
    (void)data;
    (void)layer;
    exit(0);
}

static const struct zwlr_layer_surface_v1_listener layer_listener = {on_configure, on_closed};

int main(int argc, char** argv) {
    if (argc > 1) colour = 0xff000000u | (uint32_t)strtoul(argv[1], NULL, 16);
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
    surface = wl_compositor_create_surface(compositor);
    struct zwlr_layer_surface_v1* layer = zwlr_layer_shell_v1_get_layer_surface(
        layer_shell, surface, NULL, ZWLR_LAYER_SHELL_V1_LAYER_TOP, "panel");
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
