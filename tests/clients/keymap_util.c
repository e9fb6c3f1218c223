#include "keymap_util.h"

#include <string.h>
#include <sys/mman.h>
#include <unistd.h>
#include <wayland-client-protocol.h>

struct xkb_state* keymap_state(struct xkb_context* xkb, uint32_t format, int fd, uint32_t size) {
    char* text = mmap(NULL, size, PROT_READ, MAP_PRIVATE, fd, 0);
    close(fd);
    if (text == MAP_FAILED) return NULL;
    struct xkb_keymap* keymap = NULL;
    if (format == WL_KEYBOARD_KEYMAP_FORMAT_XKB_V1)
        keymap = xkb_keymap_new_from_buffer(xkb, text, strnlen(text, size),
                                            XKB_KEYMAP_FORMAT_TEXT_V1, XKB_KEYMAP_COMPILE_NO_FLAGS);
    munmap(text, size);
    if (!keymap) return NULL;
    struct xkb_state* state = xkb_state_new(keymap);
    xkb_keymap_unref(keymap);
    return state;
}
