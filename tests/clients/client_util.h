/* What the test clients share: binding a global, and a buffer of one colour. */
#pragma once

#include <stdint.h>
#include <wayland-client.h>

/* The first global of the interface, bound at most at the version; NULL when there is none. */
void* bind_global(struct wl_display* display, const struct wl_interface* interface,
                  uint32_t version);
/* The same for the global of the interface at that index in the order they are announced
 * (0 the first). */
void* bind_nth_global(struct wl_display* display, const struct wl_interface* interface,
                      uint32_t version, int index);

/* A width×height XRGB buffer whose pixels paint() writes (row after row, width to a row);
 * exits on failure. */
struct wl_buffer* painted_buffer(struct wl_shm* shm, int width, int height,
                                 void (*paint)(uint32_t* pixels, int width, int height, void* data),
                                 void* data);
/* A width×height XRGB buffer filled with one colour (0xRRGGBB); exits on failure. */
struct wl_buffer* solid_buffer(struct wl_shm* shm, int width, int height, uint32_t rgb);
/* The same with only the first `rows` rows coloured: the rest is never touched, so a huge
 * buffer costs the client next to no memory. */
struct wl_buffer* banded_buffer(struct wl_shm* shm, int width, int height, int rows, uint32_t rgb);

/* The seat's keyboard, printing "key N" (N as the client is sent it) for each key pressed:
 * for the tests that read where keys went. */
void print_keys(struct wl_seat* seat);

/* Pointer events a test client may have no use for. */
void ignore_pointer_enter(void* data, struct wl_pointer* pointer, uint32_t serial,
                          struct wl_surface* surface, wl_fixed_t x, wl_fixed_t y);
void ignore_pointer_leave(void* data, struct wl_pointer* pointer, uint32_t serial,
                          struct wl_surface* surface);
void ignore_pointer_motion(void* data, struct wl_pointer* pointer, uint32_t time, wl_fixed_t x,
                           wl_fixed_t y);
void ignore_pointer_axis(void* data, struct wl_pointer* pointer, uint32_t time, uint32_t axis,
                         wl_fixed_t value);
