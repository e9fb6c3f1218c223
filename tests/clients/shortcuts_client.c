/* shortcuts-client: a window (app_id "shortcuts") that asks, with keyboard-shortcuts-inhibit,
 * for every key while it has the keyboard, as a VNC viewer or a virtual machine does. It
 * prints "inhibitor active" and "inhibitor inactive" as the compositor says, "key NAME
 * pressed|released" (the keysym's name in the keymap it was sent: wtype makes a keymap of
 * its own for each run) for the keys it gets, and on Escape destroys the inhibitor
 * ("inhibitor destroyed"). It stays until killed. */
#include "client_util.h"
#include "keyboard-shortcuts-inhibit-unstable-v1-client-protocol.h"
#include "keymap_util.h"
#include "simple_window.h"
#include "xdg-shell-client-protocol.h"

#include <stdio.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>
#include <wayland-client.h>
#include <xkbcommon/xkbcommon.h>

static struct zwp_keyboard_shortcuts_inhibitor_v1* inhibitor;
static struct xkb_context* xkb;
static struct xkb_state* xkb_state;

static void on_active(void* data, struct zwp_keyboard_shortcuts_inhibitor_v1* i) {
    (void)data;
    (void)i;
    printf("inhibitor active\n");
    fflush(stdout);
}

static void on_inactive(void* data, struct zwp_keyboard_shortcuts_inhibitor_v1* i) {
    (void)data;
    (void)i;
    printf("inhibitor inactive\n");
    fflush(stdout);
}

static const struct zwp_keyboard_shortcuts_inhibitor_v1_listener inhibitor_listener = {on_active,
                                                                                       on_inactive};

static void on_keymap(void* data, struct wl_keyboard* kb, uint32_t format, int32_t fd,
                      uint32_t size) {
    (void)data;
    (void)kb;
    struct xkb_state* state = keymap_state(xkb, format, fd, size);
    if (!state) return;
    if (xkb_state) xkb_state_unref(xkb_state);
    xkb_state = state;
}

static void on_enter(void* data, struct wl_keyboard* kb, uint32_t serial, struct wl_surface* s,
                     struct wl_array* keys) {
    (void)data;
    (void)kb;
    (void)serial;
    (void)s;
    (void)keys;
}

static void on_leave(void* data, struct wl_keyboard* kb, uint32_t serial, struct wl_surface* s) {
    (void)data;
    (void)kb;
    (void)serial;
    (void)s;
}

static void on_key(void* data, struct wl_keyboard* kb, uint32_t serial, uint32_t time, uint32_t key,
                   uint32_t state) {
    (void)data;
    (void)kb;
    (void)serial;
    (void)time;
    const xkb_keysym_t sym = xkb_state ? xkb_state_key_get_one_sym(xkb_state, key + 8) : 0;
    char name[64] = "unknown";
    if (sym) xkb_keysym_get_name(sym, name, sizeof name);
    printf("key %s %s\n", name, state == WL_KEYBOARD_KEY_STATE_PRESSED ? "pressed" : "released");
    if (sym == XKB_KEY_Escape && state == WL_KEYBOARD_KEY_STATE_PRESSED && inhibitor) {
        zwp_keyboard_shortcuts_inhibitor_v1_destroy(inhibitor);
        inhibitor = NULL;
        printf("inhibitor destroyed\n");
    }
    fflush(stdout);
}

static void on_modifiers(void* data, struct wl_keyboard* kb, uint32_t serial, uint32_t depressed,
                         uint32_t latched, uint32_t locked, uint32_t group) {
    (void)data;
    (void)kb;
    (void)serial;
    (void)depressed;
    (void)latched;
    (void)locked;
    (void)group;
}

/* The seat is bound at version 1: these are the keyboard's events there. */
static const struct wl_keyboard_listener keyboard_listener = {
    .keymap = on_keymap,
    .enter = on_enter,
    .leave = on_leave,
    .key = on_key,
    .modifiers = on_modifiers,
};

int main(void) {
    struct wl_display* display = wl_display_connect(NULL);
    if (!display) return 1;
    xkb = xkb_context_new(XKB_CONTEXT_NO_FLAGS);
    struct wl_compositor* compositor = bind_global(display, &wl_compositor_interface, 4);
    struct wl_shm* shm = bind_global(display, &wl_shm_interface, 1);
    struct xdg_wm_base* wm_base = bind_global(display, &xdg_wm_base_interface, 1);
    struct wl_seat* seat = bind_global(display, &wl_seat_interface, 1);
    struct zwp_keyboard_shortcuts_inhibit_manager_v1* manager =
        bind_global(display, &zwp_keyboard_shortcuts_inhibit_manager_v1_interface, 1);
    if (!compositor || !shm || !wm_base || !seat) return 1;
    if (!manager) {
        fprintf(stderr, "shortcuts-client: no keyboard-shortcuts-inhibit manager\n");
        return 1;
    }
    struct simple_window window;
    simple_window_create(&window, display, compositor, wm_base, "shortcuts");
    struct wl_surface* surface = window.surface;
    /* bubbles always offers a keyboard (its capability came, unheard, while binding). */
    wl_keyboard_add_listener(wl_seat_get_keyboard(seat), &keyboard_listener, NULL);
    wl_surface_attach(surface, solid_buffer(shm, 400, 300, 0x446688), 0, 0);
    wl_surface_commit(surface);
    inhibitor = zwp_keyboard_shortcuts_inhibit_manager_v1_inhibit_shortcuts(manager, surface, seat);
    zwp_keyboard_shortcuts_inhibitor_v1_add_listener(inhibitor, &inhibitor_listener, NULL);
    printf("mapped\n");
    fflush(stdout);
    while (wl_display_dispatch(display) >= 0) {
    }
    return 0;
}
