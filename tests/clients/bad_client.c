/* bad-client: a client that misbehaves on purpose, for the robustness tests. It maps a
 * toplevel (app_id "bad-client"), waits a second, then breaks the xdg-shell protocol (a
 * window geometry of negative size), for which the compositor must disconnect it and
 * nothing else. */
#include "client_util.h"
#include "xdg-shell-client-protocol.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <wayland-client.h>

static struct wl_compositor* compositor;
static struct wl_shm* shm;
static struct xdg_wm_base* wm_base;
static int configured;

static void on_ping(void* data, struct xdg_wm_base* base, uint32_t serial) {
    (void)data;
    xdg_wm_base_pong(base, serial);
}

static const struct xdg_wm_base_listener wm_base_listener = {on_ping};

static void on_surface_configure(void* data, struct xdg_surface* xdg, uint32_t serial) {
    (void)data;
    xdg_surface_ack_configure(xdg, serial);
    configured = 1;
}

static const struct xdg_surface_listener surface_listener = {on_surface_configure};

int main(void) {
    struct wl_display* display = wl_display_connect(NULL);
    if (!display) return 1;
    compositor = bind_global(display, &wl_compositor_interface, 4);
    shm = bind_global(display, &wl_shm_interface, 1);
    wm_base = bind_global(display, &xdg_wm_base_interface, 1);
    if (!compositor || !shm || !wm_base) return 1;
    xdg_wm_base_add_listener(wm_base, &wm_base_listener, NULL);
    struct wl_surface* surface = wl_compositor_create_surface(compositor);
    struct xdg_surface* xdg = xdg_wm_base_get_xdg_surface(wm_base, surface);
    xdg_surface_add_listener(xdg, &surface_listener, NULL);
    struct xdg_toplevel* toplevel = xdg_surface_get_toplevel(xdg);
    xdg_toplevel_set_app_id(toplevel, "bad-client");
    wl_surface_commit(surface);
    while (!configured && wl_display_dispatch(display) >= 0) {
    }
    wl_surface_attach(surface, solid_buffer(shm, 320, 200, 0xcc3300), 0, 0);
    wl_surface_commit(surface);
    wl_display_roundtrip(display);
    printf("mapped\n");
    fflush(stdout);
    sleep(1);
    /* The protocol error: a window geometry must not be negative. */
    xdg_surface_set_window_geometry(xdg, 0, 0, -5, -5);
    wl_surface_commit(surface);
    while (wl_display_dispatch(display) >= 0) {
    }
    printf("disconnected: %d\n", wl_display_get_error(display));
    fflush(stdout);
    return 0;
}
