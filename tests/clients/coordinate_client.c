/* coordinate-client APP_ID [WIDTHxHEIGHT] [MARKER] [CSD]: a toplevel whose every pixel tells where
 * in the window it is, so that a screenshot says which content point shows at each table
 * point: red is x scaled to 0..255 over the width, green y over the height, blue the marker
 * (0..255, default 90) that tells two such windows apart. It takes the size the compositor
 * configures (drawing the pattern anew), prints "drawn WxH" after each commit of a new
 * size, prints pointer motion in the words of weston-eventdemo --log-motion ("motion time:
 * T, x: X, y: Y"), so that the suite reads both alike, and stays until killed. With CSD > 0
 * it decorates itself as toolkits do: a left press in its top CSD rows asks the compositor
 * to move it, one in the top-left or bottom-right CSD × CSD corner to resize it from there
 * (it prints
 * "move asked" or "resize asked"); it prints "leave" when the pointer leaves it. */
#define _GNU_SOURCE
#include "client_util.h"
#include "xdg-shell-client-protocol.h"

#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>
#include <wayland-client.h>

static struct wl_shm* shm;
static int width = 600, height = 400, pending_width, pending_height, drawn_width, drawn_height;
static uint32_t marker = 90;
static uint32_t pending_serial;
static int csd;
static double pointer_x, pointer_y;
static struct wl_seat* seat;
static struct xdg_toplevel* toplevel;
static int configure_pending;

static void on_ping(void* data, struct xdg_wm_base* base, uint32_t serial) {
    (void)data;
    xdg_wm_base_pong(base, serial);
}

static const struct xdg_wm_base_listener wm_base_listener = {on_ping};

static void on_toplevel_configure(void* data, struct xdg_toplevel* toplevel, int32_t w, int32_t h,
                                  struct wl_array* states) {
    (void)data;
    (void)toplevel;
    (void)states;
    pending_width = w;
    pending_height = h;
}

static void on_toplevel_close(void* data, struct xdg_toplevel* toplevel) {
    (void)data;
    (void)toplevel;
    exit(0);
}

static void on_toplevel_bounds(void* data, struct xdg_toplevel* toplevel, int32_t w, int32_t h) {
    (void)data;
    (void)toplevel;
    (void)w;
    (void)h;
}

static void on_toplevel_capabilities(void* data, struct xdg_toplevel* toplevel,
                                     struct wl_array* capabilities) {
    (void)data;
    (void)toplevel;
    (void)capabilities;
}

/* Bound at version 1, the last two never come; the listener has them all the same. */
static const struct xdg_toplevel_listener toplevel_listener = {
    on_toplevel_configure, on_toplevel_close, on_toplevel_bounds, on_toplevel_capabilities};

static void on_surface_configure(void* data, struct xdg_surface* xdg, uint32_t serial) {
    (void)data;
    (void)xdg;
    pending_serial = serial;
    configure_pending = 1;
}

static const struct xdg_surface_listener surface_listener = {on_surface_configure};

static void on_pointer_enter(void* data, struct wl_pointer* pointer, uint32_t serial,
                             struct wl_surface* surface, wl_fixed_t x, wl_fixed_t y) {
    (void)data;
    (void)pointer;
    (void)serial;
    (void)surface;
    pointer_x = wl_fixed_to_double(x);
    pointer_y = wl_fixed_to_double(y);
}

static void on_pointer_leave(void* data, struct wl_pointer* pointer, uint32_t serial,
                             struct wl_surface* surface) {
    (void)data;
    (void)pointer;
    (void)serial;
    (void)surface;
    printf("leave\n");
    fflush(stdout);
}

static void on_pointer_motion(void* data, struct wl_pointer* pointer, uint32_t time, wl_fixed_t x,
                              wl_fixed_t y) {
    (void)data;
    (void)pointer;
    pointer_x = wl_fixed_to_double(x);
    pointer_y = wl_fixed_to_double(y);
    printf("motion time: %u, x: %f, y: %f\n", time, wl_fixed_to_double(x), wl_fixed_to_double(y));
    fflush(stdout);
}

static void on_pointer_button(void* data, struct wl_pointer* pointer, uint32_t serial,
                              uint32_t time, uint32_t button, uint32_t state) {
    (void)data;
    (void)pointer;
    (void)time;
    if (csd <= 0 || button != 0x110 /* BTN_LEFT */ || state != WL_POINTER_BUTTON_STATE_PRESSED)
        return;
    if (pointer_x < csd && pointer_y < csd) {
        xdg_toplevel_resize(toplevel, seat, serial, XDG_TOPLEVEL_RESIZE_EDGE_TOP_LEFT);
        printf("resize asked\n");
    } else if (pointer_y < csd) {
        xdg_toplevel_move(toplevel, seat, serial);
        printf("move asked\n");
    } else if (pointer_x >= drawn_width - csd && pointer_y >= drawn_height - csd) {
        xdg_toplevel_resize(toplevel, seat, serial, XDG_TOPLEVEL_RESIZE_EDGE_BOTTOM_RIGHT);
        printf("resize asked\n");
    }
    fflush(stdout);
}

/* The seat and pointer are bound at version 1: only these events come. */
static const struct wl_pointer_listener pointer_listener = {
    .enter = on_pointer_enter,
    .leave = on_pointer_leave,
    .motion = on_pointer_motion,
    .button = on_pointer_button,
    .axis = ignore_pointer_axis,
};

static void on_seat_capabilities(void* data, struct wl_seat* seat, uint32_t capabilities) {
    struct wl_pointer** pointer = data;
    if ((capabilities & WL_SEAT_CAPABILITY_POINTER) && !*pointer) {
        *pointer = wl_seat_get_pointer(seat);
        wl_pointer_add_listener(*pointer, &pointer_listener, NULL);
    }
}

static const struct wl_seat_listener seat_listener = {.capabilities = on_seat_capabilities};

static void paint_coordinates(uint32_t* pixels, int w, int h, void* data) {
    (void)data;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const uint32_t r = (uint32_t)((x * 255 + (w - 1) / 2) / (w - 1));
            const uint32_t g = (uint32_t)((y * 255 + (h - 1) / 2) / (h - 1));
            pixels[y * w + x] = 0xff000000u | r << 16 | g << 8 | marker;
        }
}

int main(int argc, char** argv) {
    const char* app_id = argc > 1 ? argv[1] : "coordinates";
    if (argc > 2 && sscanf(argv[2], "%dx%d", &width, &height) != 2) return 2;
    if (argc > 3) marker = (uint32_t)atoi(argv[3]) & 0xff;
    if (argc > 4) csd = atoi(argv[4]);
    if (width < 2 || height < 2 || width > 4096 || height > 4096) return 2;
    struct wl_display* display = wl_display_connect(NULL);
    if (!display) return 1;
    struct wl_compositor* compositor = bind_global(display, &wl_compositor_interface, 4);
    shm = bind_global(display, &wl_shm_interface, 1);
    struct xdg_wm_base* wm_base = bind_global(display, &xdg_wm_base_interface, 1);
    seat = bind_global(display, &wl_seat_interface, 1);
    if (!compositor || !shm || !wm_base) return 1;
    xdg_wm_base_add_listener(wm_base, &wm_base_listener, NULL);
    struct wl_pointer* pointer = NULL;
    if (seat) wl_seat_add_listener(seat, &seat_listener, &pointer);
    struct wl_surface* surface = wl_compositor_create_surface(compositor);
    struct xdg_surface* xdg = xdg_wm_base_get_xdg_surface(wm_base, surface);
    xdg_surface_add_listener(xdg, &surface_listener, NULL);
    toplevel = xdg_surface_get_toplevel(xdg);
    xdg_toplevel_add_listener(toplevel, &toplevel_listener, NULL);
    xdg_toplevel_set_app_id(toplevel, app_id);
    xdg_toplevel_set_title(toplevel, app_id);
    wl_surface_commit(surface);
    struct wl_buffer* buffer = NULL;
    while (wl_display_dispatch(display) >= 0) {
        if (!configure_pending) continue;
        configure_pending = 0;
        if (pending_width > 1 && pending_height > 1 && pending_width <= 4096 &&
            pending_height <= 4096) {
            width = pending_width;
            height = pending_height;
        }
        xdg_surface_ack_configure(xdg, pending_serial);
        if (width != drawn_width || height != drawn_height) {
            /* The old buffer is kept, not destroyed: the compositor may still show it until
             * this commit takes effect, and a test resizes a few times at most. */
            buffer = painted_buffer(shm, width, height, paint_coordinates, NULL);
            wl_surface_attach(surface, buffer, 0, 0);
            wl_surface_damage(surface, 0, 0, width, height);
            drawn_width = width;
            drawn_height = height;
            wl_surface_commit(surface);
            printf("drawn %dx%d\n", width, height);
            fflush(stdout);
        } else {
            wl_surface_commit(surface);
        }
    }
    return 0;
}
