/* session-locker RRGGBB [UNLOCK_AFTER_MS]: a locker of ext-session-lock-v1, as swaylock is,
 * that needs no password. It asks to lock, prints "locked" or "finished" (refused), shows a
 * surface of that colour on every output, printing "shown WxH" for each configure it
 * answers, and "key N" for each key it is sent; after UNLOCK_AFTER_MS (default: never) it
 * unlocks, makes sure the compositor has seen it, prints "unlocked" and exits. */
#include "client_util.h"
#include "ext-session-lock-v1-client-protocol.h"

#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include <wayland-client.h>

enum { most_outputs = 8 };

static struct wl_shm* shm;
static struct wl_compositor* compositor;
static uint32_t colour;
static int locked = -1; /* -1: no answer yet, 0: finished, 1: locked */

struct lock_surface {
    struct wl_surface* surface;
    struct ext_session_lock_surface_v1* lock_surface;
};

static void on_configure(void* data, struct ext_session_lock_surface_v1* lock_surface,
                         uint32_t serial, uint32_t width, uint32_t height) {
    struct lock_surface* s = data;
    ext_session_lock_surface_v1_ack_configure(lock_surface, serial);
    wl_surface_attach(s->surface, solid_buffer(shm, (int)width, (int)height, colour), 0, 0);
    wl_surface_damage(s->surface, 0, 0, (int32_t)width, (int32_t)height);
    wl_surface_commit(s->surface);
    printf("shown %ux%u\n", width, height);
    fflush(stdout);
}

static const struct ext_session_lock_surface_v1_listener surface_listener = {on_configure};

static void on_locked(void* data, struct ext_session_lock_v1* lock) {
    (void)data;
    (void)lock;
    locked = 1;
    printf("locked\n");
    fflush(stdout);
}

static void on_finished(void* data, struct ext_session_lock_v1* lock) {
    (void)data;
    (void)lock;
    locked = 0;
    printf("finished\n");
    fflush(stdout);
}

static const struct ext_session_lock_v1_listener lock_listener = {on_locked, on_finished};

static long now_ms(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec * 1000 + t.tv_nsec / 1000000;
}

int main(int argc, char** argv) {
    if (argc < 2) {
        fprintf(stderr, "usage: session-locker RRGGBB [UNLOCK_AFTER_MS]\n");
        return 2;
    }
    colour = (uint32_t)strtoul(argv[1], NULL, 16);
    const long unlock_after = argc > 2 ? atol(argv[2]) : -1;
    struct wl_display* display = wl_display_connect(NULL);
    if (!display) return 1;
    compositor = bind_global(display, &wl_compositor_interface, 4);
    shm = bind_global(display, &wl_shm_interface, 1);
    struct ext_session_lock_manager_v1* manager =
        bind_global(display, &ext_session_lock_manager_v1_interface, 1);
    struct wl_seat* seat = bind_global(display, &wl_seat_interface, 1);
    if (seat) print_keys(seat);
    if (!compositor || !shm || !manager) {
        fprintf(stderr, "session-locker: no ext-session-lock-v1\n");
        return 1;
    }
    struct ext_session_lock_v1* lock = ext_session_lock_manager_v1_lock(manager);
    ext_session_lock_v1_add_listener(lock, &lock_listener, NULL);
    wl_display_roundtrip(display);
    if (locked != 1) return 3;
    static struct lock_surface surfaces[most_outputs];
    for (int i = 0; i < most_outputs; ++i) {
        struct wl_output* output = bind_nth_global(display, &wl_output_interface, 1, i);
        if (!output) break;
        surfaces[i].surface = wl_compositor_create_surface(compositor);
        surfaces[i].lock_surface =
            ext_session_lock_v1_get_lock_surface(lock, surfaces[i].surface, output);
        ext_session_lock_surface_v1_add_listener(surfaces[i].lock_surface, &surface_listener,
                                                 &surfaces[i]);
    }
    const long start = now_ms();
    struct pollfd fd = {.fd = wl_display_get_fd(display), .events = POLLIN};
    for (;;) {
        wl_display_flush(display);
        const long left = unlock_after < 0 ? -1 : unlock_after - (now_ms() - start);
        if (unlock_after >= 0 && left <= 0) break;
        if (poll(&fd, 1, left < 0 ? -1 : (int)left) > 0 && wl_display_dispatch(display) < 0)
            return 1;
    }
    ext_session_lock_v1_unlock_and_destroy(lock);
    wl_display_roundtrip(display);
    printf("unlocked\n");
    fflush(stdout);
    return 0;
}
