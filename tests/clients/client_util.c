#define _GNU_SOURCE
#include "client_util.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

struct wanted {
    const struct wl_interface* interface;
    uint32_t version;
    int skip; /* globals of the interface passed over before the one bound */
    void* bound;
};

static void on_global(void* data, struct wl_registry* registry, uint32_t name,
                      const char* interface, uint32_t version) {
    struct wanted* w = data;
    if (w->bound || strcmp(interface, w->interface->name) != 0) return;
    if (w->skip-- > 0) return;
    w->bound =
        wl_registry_bind(registry, name, w->interface, version < w->version ? version : w->version);
}

static void on_global_remove(void* data, struct wl_registry* registry, uint32_t name) {
    (void)data;
    (void)registry;
    (void)name;
}

static const struct wl_registry_listener registry_listener = {on_global, on_global_remove};

void* bind_global(struct wl_display* display, const struct wl_interface* interface,
                  uint32_t version) {
    return bind_nth_global(display, interface, version, 0);
}

void* bind_nth_global(struct wl_display* display, const struct wl_interface* interface,
                      uint32_t version, int index) {
    struct wanted w = {interface, version, index, NULL};
    struct wl_registry* registry = wl_display_get_registry(display);
    wl_registry_add_listener(registry, &registry_listener, &w);
    wl_display_roundtrip(display);
    wl_registry_destroy(registry);
    return w.bound;
}

struct wl_buffer* solid_buffer(struct wl_shm* shm, int width, int height, uint32_t rgb) {
    return banded_buffer(shm, width, height, height, rgb);
}

struct wl_buffer* painted_buffer(struct wl_shm* shm, int width, int height,
                                 void (*paint)(uint32_t* pixels, int width, int height, void* data),
                                 void* data) {
    const int stride = width * 4, size = stride * height;
    const int fd = memfd_create("test-client", MFD_CLOEXEC);
    if (fd < 0 || ftruncate(fd, size) < 0) {
        perror("test client: memfd");
        exit(1);
    }
    uint32_t* pixels = mmap(NULL, (size_t)size, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
    if (pixels == MAP_FAILED) {
        perror("test client: mmap");
        exit(1);
    }
    paint(pixels, width, height, data);
    munmap(pixels, (size_t)size);
    struct wl_shm_pool* pool = wl_shm_create_pool(shm, fd, size);
    struct wl_buffer* buffer =
        wl_shm_pool_create_buffer(pool, 0, width, height, stride, WL_SHM_FORMAT_XRGB8888);
    wl_shm_pool_destroy(pool);
    close(fd);
    return buffer;
}

struct band {
    int rows;
    uint32_t rgb;
};

static void paint_band(uint32_t* pixels, int width, int height, void* data) {
    const struct band* b = data;
    (void)height;
    for (int i = 0; i < width * b->rows; ++i) pixels[i] = 0xff000000u | b->rgb;
}

struct wl_buffer* banded_buffer(struct wl_shm* shm, int width, int height, int rows, uint32_t rgb) {
    struct band b = {rows, rgb};
    return painted_buffer(shm, width, height, paint_band, &b);
}

void ignore_pointer_enter(void* data, struct wl_pointer* pointer, uint32_t serial,
                          struct wl_surface* surface, wl_fixed_t x, wl_fixed_t y) {
    (void)data;
    (void)pointer;
    (void)serial;
    (void)surface;
    (void)x;
    (void)y;
}

void ignore_pointer_leave(void* data, struct wl_pointer* pointer, uint32_t serial,
                          struct wl_surface* surface) {
    (void)data;
    (void)pointer;
    (void)serial;
    (void)surface;
}

void ignore_pointer_motion(void* data, struct wl_pointer* pointer, uint32_t time, wl_fixed_t x,
                           wl_fixed_t y) {
    (void)data;
    (void)pointer;
    (void)time;
    (void)x;
    (void)y;
}

void ignore_pointer_axis(void* data, struct wl_pointer* pointer, uint32_t time, uint32_t axis,
                         wl_fixed_t value) {
    (void)data;
    (void)pointer;
    (void)time;
    (void)axis;
    (void)value;
}

static void on_keymap(void* data, struct wl_keyboard* keyboard, uint32_t format, int32_t fd,
                      uint32_t size) {
    (void)data;
    (void)keyboard;
    (void)format;
    (void)size;
    close(fd);
}

static void on_keyboard_enter(void* data, struct wl_keyboard* keyboard, uint32_t serial,
                              struct wl_surface* surface, struct wl_array* keys) {
    (void)data;
    (void)keyboard;
    (void)serial;
    (void)surface;
    (void)keys;
}

static void on_keyboard_leave(void* data, struct wl_keyboard* keyboard, uint32_t serial,
                              struct wl_surface* surface) {
    (void)data;
    (void)keyboard;
    (void)serial;
    (void)surface;
}

static void on_key(void* data, struct wl_keyboard* keyboard, uint32_t serial, uint32_t time,
                   uint32_t key, uint32_t state) {
    (void)data;
    (void)keyboard;
    (void)serial;
    (void)time;
    if (state != WL_KEYBOARD_KEY_STATE_PRESSED) return;
    printf("key %u\n", key);
    fflush(stdout);
}

static void on_modifiers(void* data, struct wl_keyboard* keyboard, uint32_t serial,
                         uint32_t depressed, uint32_t latched, uint32_t locked, uint32_t group) {
    (void)data;
    (void)keyboard;
    (void)serial;
    (void)depressed;
    (void)latched;
    (void)locked;
    (void)group;
}

/* Bound at version 1, the seat's keyboard sends these events (no repeat_info). */
static const struct wl_keyboard_listener key_printer = {
    .keymap = on_keymap,
    .enter = on_keyboard_enter,
    .leave = on_keyboard_leave,
    .key = on_key,
    .modifiers = on_modifiers,
};

void print_keys(struct wl_seat* seat) {
    wl_keyboard_add_listener(wl_seat_get_keyboard(seat), &key_printer, NULL);
}
