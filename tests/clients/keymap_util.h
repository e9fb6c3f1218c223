/* A keymap the compositor sends (wl_keyboard.keymap, or an input method's grab), read into
 * an xkb state, so that a test client tells keys by their keysyms: wtype makes a keymap of
 * its own for every run, where keycodes mean nothing by themselves. */
#pragma once

#include <stdint.h>
#include <xkbcommon/xkbcommon.h>

/* The state of the keymap in fd (closed here), or NULL when it is not an xkb keymap. */
struct xkb_state* keymap_state(struct xkb_context* xkb, uint32_t format, int fd, uint32_t size);
