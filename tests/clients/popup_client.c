/* popup-client [WIDTHxHEIGHT]: a grey window (app_id "popups", 600 × 400 by default) that
 * opens a 240 × 180 xdg popup at the pointer on a right press, as a context menu does, with
 * a grab. Every pixel of the popup tells where in the popup it is: red is x, green y, blue
 * 200, so that a screenshot says whether it shows one to one. It prints "popup X Y" where
 * the compositor placed it (relative to the window), "popup press X Y" for each press on
 * it (surface coordinates), "window press X Y" for presses on the window, and
 * "popup done" when the compositor dismisses it, and "key N" for each key it is sent. */
#include "client_util.h"
#include "simple_window.h"
#include "xdg-shell-client-protocol.h"

#include <stdio.h>
#include <wayland-client.h>

enum { popup_width = 240, popup_height = 180 };

static struct wl_compositor* compositor;
static struct wl_shm* shm;
static struct xdg_wm_base* wm_base;
static struct wl_seat* seat;
static struct simple_window window;
static struct wl_surface* popup_surface;
static struct xdg_surface* popup_xdg;
static struct xdg_popup* popup;
static struct wl_surface* pointer_surface;
static double pointer_x, pointer_y;

static void paint_popup(uint32_t* pixels, int w, int h, void* data) {
    (void)data;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            pixels[y * w + x] = 0xff000000u | (uint32_t)x << 16 | (uint32_t)y << 8 | 200u;
}

static void on_popup_configure(void* data, struct xdg_popup* p, int32_t x, int32_t y, int32_t w,
                               int32_t h) {
    (void)data;
    (void)p;
    (void)w;
    (void)h;
    printf("popup %d %d\n", x, y);
    fflush(stdout);
}

static void close_popup(void) {
    if (!popup) return;
    xdg_popup_destroy(popup);
    xdg_surface_destroy(popup_xdg);
    wl_surface_destroy(popup_surface);
    popup = NULL;
}

static void on_popup_done(void* data, struct xdg_popup* p) {
    (void)data;
    (void)p;
    printf("popup done\n");
    fflush(stdout);
    close_popup();
}

static void on_popup_repositioned(void* data, struct xdg_popup* p, uint32_t token) {
    (void)data;
    (void)p;
    (void)token;
}

/* Bound at version 1, repositioned never comes. */
static const struct xdg_popup_listener popup_listener = {on_popup_configure, on_popup_done,
                                                         on_popup_repositioned};

static void on_popup_surface_configure(void* data, struct xdg_surface* xdg, uint32_t serial) {
    (void)data;
    xdg_surface_ack_configure(xdg, serial);
    wl_surface_attach(popup_surface,
                      painted_buffer(shm, popup_width, popup_height, paint_popup, NULL), 0, 0);
    wl_surface_damage(popup_surface, 0, 0, popup_width, popup_height);
    wl_surface_commit(popup_surface);
}

static const struct xdg_surface_listener popup_surface_listener = {on_popup_surface_configure};

static void open_popup(uint32_t serial) {
    close_popup();
    struct xdg_positioner* positioner = xdg_wm_base_create_positioner(wm_base);
    xdg_positioner_set_size(positioner, popup_width, popup_height);
    xdg_positioner_set_anchor_rect(positioner, (int32_t)pointer_x, (int32_t)pointer_y, 1, 1);
    xdg_positioner_set_anchor(positioner, XDG_POSITIONER_ANCHOR_BOTTOM_RIGHT);
    xdg_positioner_set_gravity(positioner, XDG_POSITIONER_GRAVITY_BOTTOM_RIGHT);
    xdg_positioner_set_constraint_adjustment(positioner,
                                             XDG_POSITIONER_CONSTRAINT_ADJUSTMENT_FLIP_X |
                                                 XDG_POSITIONER_CONSTRAINT_ADJUSTMENT_FLIP_Y |
                                                 XDG_POSITIONER_CONSTRAINT_ADJUSTMENT_SLIDE_X |
                                                 XDG_POSITIONER_CONSTRAINT_ADJUSTMENT_SLIDE_Y);
    popup_surface = wl_compositor_create_surface(compositor);
    popup_xdg = xdg_wm_base_get_xdg_surface(wm_base, popup_surface);
    xdg_surface_add_listener(popup_xdg, &popup_surface_listener, NULL);
    popup = xdg_surface_get_popup(popup_xdg, window.xdg, positioner);
    xdg_popup_add_listener(popup, &popup_listener, NULL);
    xdg_popup_grab(popup, seat, serial);
    xdg_positioner_destroy(positioner);
    wl_surface_commit(popup_surface);
}

static void on_pointer_enter(void* data, struct wl_pointer* pointer, uint32_t serial,
                             struct wl_surface* surface, wl_fixed_t x, wl_fixed_t y) {
    (void)data;
    (void)pointer;
    (void)serial;
    pointer_surface = surface;
    pointer_x = wl_fixed_to_double(x);
    pointer_y = wl_fixed_to_double(y);
}

static void on_pointer_motion(void* data, struct wl_pointer* pointer, uint32_t time, wl_fixed_t x,
                              wl_fixed_t y) {
    (void)data;
    (void)pointer;
    (void)time;
    pointer_x = wl_fixed_to_double(x);
    pointer_y = wl_fixed_to_double(y);
}

static void on_pointer_button(void* data, struct wl_pointer* pointer, uint32_t serial,
                              uint32_t time, uint32_t button, uint32_t state) {
    (void)data;
    (void)pointer;
    (void)time;
    if (state != WL_POINTER_BUTTON_STATE_PRESSED) return;
    const int on_popup = popup && pointer_surface == popup_surface;
    printf("%s press %.0f %.0f\n", on_popup ? "popup" : "window", pointer_x, pointer_y);
    fflush(stdout);
    if (!on_popup && button == 0x111 /* BTN_RIGHT */) open_popup(serial);
}

static const struct wl_pointer_listener pointer_listener = {
    .enter = on_pointer_enter,
    .leave = ignore_pointer_leave,
    .motion = on_pointer_motion,
    .button = on_pointer_button,
    .axis = ignore_pointer_axis,
};

int main(int argc, char** argv) {
    int width = 600, height = 400;
    if (argc > 1 && (sscanf(argv[1], "%dx%d", &width, &height) != 2 || width < 1 || height < 1))
        return 2;
    struct wl_display* display = wl_display_connect(NULL);
    if (!display) return 1;
    compositor = bind_global(display, &wl_compositor_interface, 4);
    shm = bind_global(display, &wl_shm_interface, 1);
    wm_base = bind_global(display, &xdg_wm_base_interface, 1);
    seat = bind_global(display, &wl_seat_interface, 1);
    if (!compositor || !shm || !wm_base || !seat) return 1;
    struct wl_pointer* pointer = wl_seat_get_pointer(seat);
    wl_pointer_add_listener(pointer, &pointer_listener, NULL);
    print_keys(seat);
    simple_window_create(&window, display, compositor, wm_base, "popups");
    wl_surface_attach(window.surface, solid_buffer(shm, width, height, 0x808080), 0, 0);
    wl_surface_damage(window.surface, 0, 0, width, height);
    wl_surface_commit(window.surface);
    printf("mapped\n");
    fflush(stdout);
    while (wl_display_dispatch(display) >= 0) {
    }
    return 0;
}
