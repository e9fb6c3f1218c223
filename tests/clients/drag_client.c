/* drag-client: a window (app_id "dragger", 400 × 300, grey) that starts a drag and drop with a
 * 40 × 40 magenta icon when the left button goes down on it, as a file manager does with
 * a file. Prints "mapped" once shown, "dragging" once it has asked, and "dropped" or
 * "cancelled" when the drag ends. */
#include "client_util.h"
#include "simple_window.h"
#include "xdg-shell-client-protocol.h"

#include <stdio.h>
#include <unistd.h>
#include <wayland-client.h>

static struct wl_compositor* compositor;
static struct wl_shm* shm;
static struct wl_data_device_manager* data_manager;
static struct wl_data_device* data_device;
static struct wl_surface* window_surface;
static struct wl_data_source* source;

static void say(const char* what) {
    printf("%s\n", what);
    fflush(stdout);
}

static void on_target(void* data, struct wl_data_source* s, const char* mime) {
    (void)data;
    (void)s;
    (void)mime;
}

static void on_send(void* data, struct wl_data_source* s, const char* mime, int32_t fd) {
    (void)data;
    (void)s;
    (void)mime;
    (void)!write(fd, "dragged", 7);
    close(fd);
}

static void on_cancelled(void* data, struct wl_data_source* s) {
    (void)data;
    wl_data_source_destroy(s);
    source = NULL;
    say("cancelled");
}

static void on_dnd_drop_performed(void* data, struct wl_data_source* s) {
    (void)data;
    (void)s;
    say("dropped");
}

static void on_dnd_finished(void* data, struct wl_data_source* s) {
    (void)data;
    (void)s;
}

static void on_action(void* data, struct wl_data_source* s, uint32_t action) {
    (void)data;
    (void)s;
    (void)action;
}

static const struct wl_data_source_listener source_listener = {
    .target = on_target,
    .send = on_send,
    .cancelled = on_cancelled,
    .dnd_drop_performed = on_dnd_drop_performed,
    .dnd_finished = on_dnd_finished,
    .action = on_action,
};

static void on_pointer_button(void* data, struct wl_pointer* pointer, uint32_t serial,
                              uint32_t time, uint32_t button, uint32_t state) {
    (void)data;
    (void)pointer;
    (void)time;
    if (button != 0x110 /* BTN_LEFT */ || state != WL_POINTER_BUTTON_STATE_PRESSED || source)
        return;
    source = wl_data_device_manager_create_data_source(data_manager);
    wl_data_source_add_listener(source, &source_listener, NULL);
    wl_data_source_offer(source, "text/plain");
    struct wl_surface* icon = wl_compositor_create_surface(compositor);
    wl_surface_attach(icon, solid_buffer(shm, 40, 40, 0xcc33cc), 0, 0);
    wl_surface_damage(icon, 0, 0, 40, 40);
    wl_data_device_start_drag(data_device, source, window_surface, icon, serial);
    wl_surface_commit(icon);
    say("dragging");
}

/* Bound at version 1: only these events come. */
static const struct wl_pointer_listener pointer_listener = {
    .enter = ignore_pointer_enter,
    .leave = ignore_pointer_leave,
    .motion = ignore_pointer_motion,
    .button = on_pointer_button,
    .axis = ignore_pointer_axis,
};

int main(void) {
    struct wl_display* display = wl_display_connect(NULL);
    if (!display) return 1;
    compositor = bind_global(display, &wl_compositor_interface, 4);
    shm = bind_global(display, &wl_shm_interface, 1);
    struct xdg_wm_base* wm_base = bind_global(display, &xdg_wm_base_interface, 1);
    struct wl_seat* seat = bind_global(display, &wl_seat_interface, 1);
    data_manager = bind_global(display, &wl_data_device_manager_interface, 3);
    if (!compositor || !shm || !wm_base || !seat || !data_manager) return 1;
    data_device = wl_data_device_manager_get_data_device(data_manager, seat);
    struct simple_window window;
    simple_window_create(&window, display, compositor, wm_base, "dragger");
    window_surface = window.surface;
    /* bubbles always offers a pointer (its capability came, unheard, while binding). */
    wl_pointer_add_listener(wl_seat_get_pointer(seat), &pointer_listener, NULL);
    wl_surface_attach(window_surface, solid_buffer(shm, 400, 300, 0x808080), 0, 0);
    wl_surface_commit(window_surface);
    say("mapped");
    while (wl_display_dispatch(display) >= 0) {
    }
    return 0;
}
