/* An input method of input-method-v2, as fcitx5 or a virtual keyboard's word list is:
 *   input-method TEXT [--popup]
 * It prints "activate" and "deactivate" as windows with a text input gain and lose the
 * keyboard, and grabs the keyboard: each key pressed is printed by its keysym ("key a")
 * and, while it is active, commits TEXT to the window ("committed"; Return sends a
 * newline). It prints "unavailable" and exits 1 when another input method has the seat.
 * With --popup it shows a candidate window, 120×40 of #c040c0, and prints the text cursor's
 * rectangle it is told ("rectangle X Y W H", from its own corner). */
#include "client_util.h"
#include "input-method-unstable-v2-client-protocol.h"
#include "keymap_util.h"

#include <stdio.h>
#include <string.h>

struct state {
    struct zwp_input_method_v2* im;
    const char* text;
    int pending_active, active;
    uint32_t serial; /* done events received: what a commit names */
    int gone;
    struct xkb_context* xkb;
    struct xkb_state* keys; /* the grabbed keyboard's keymap */
};

static void im_activate(void* data, struct zwp_input_method_v2* im) {
    (void)im;
    ((struct state*)data)->pending_active = 1;
}
static void im_deactivate(void* data, struct zwp_input_method_v2* im) {
    (void)im;
    ((struct state*)data)->pending_active = 0;
}
static void im_surrounding(void* data, struct zwp_input_method_v2* im, const char* text,
                           uint32_t cursor, uint32_t anchor) {
    (void)data, (void)im, (void)text, (void)cursor, (void)anchor;
}
static void im_cause(void* data, struct zwp_input_method_v2* im, uint32_t cause) {
    (void)data, (void)im, (void)cause;
}
static void im_content_type(void* data, struct zwp_input_method_v2* im, uint32_t hint,
                            uint32_t purpose) {
    (void)data, (void)im, (void)hint, (void)purpose;
}
static void im_done(void* data, struct zwp_input_method_v2* im) {
    (void)im;
    struct state* st = data;
    ++st->serial;
    if (st->pending_active != st->active) {
        st->active = st->pending_active;
        printf("%s\n", st->active ? "activate" : "deactivate");
        fflush(stdout);
    }
}
static void im_unavailable(void* data, struct zwp_input_method_v2* im) {
    (void)im;
    ((struct state*)data)->gone = 1;
    printf("unavailable\n");
    fflush(stdout);
}
static const struct zwp_input_method_v2_listener im_listener = {
    .activate = im_activate,
    .deactivate = im_deactivate,
    .surrounding_text = im_surrounding,
    .text_change_cause = im_cause,
    .content_type = im_content_type,
    .done = im_done,
    .unavailable = im_unavailable,
};

static void grab_keymap(void* data, struct zwp_input_method_keyboard_grab_v2* grab, uint32_t format,
                        int32_t fd, uint32_t size) {
    (void)grab;
    struct state* st = data;
    struct xkb_state* keys = keymap_state(st->xkb, format, fd, size);
    if (!keys) return;
    if (st->keys) xkb_state_unref(st->keys);
    st->keys = keys;
}
static void grab_key(void* data, struct zwp_input_method_keyboard_grab_v2* grab, uint32_t serial,
                     uint32_t time, uint32_t key, uint32_t state) {
    (void)grab, (void)serial, (void)time;
    struct state* st = data;
    const xkb_keysym_t sym = st->keys ? xkb_state_key_get_one_sym(st->keys, key + 8) : 0;
    const int enter = sym == XKB_KEY_Return;
    const char* text = enter ? "\n" : st->text;
    if (state != 1) return;
    char name[64] = "?";
    if (sym) xkb_keysym_get_name(sym, name, sizeof name);
    printf("key %s\n", name);
    if (st->active) {
        zwp_input_method_v2_commit_string(st->im, text);
        zwp_input_method_v2_commit(st->im, st->serial);
        printf("committed\n");
    }
    fflush(stdout);
}
static void grab_modifiers(void* data, struct zwp_input_method_keyboard_grab_v2* grab,
                           uint32_t serial, uint32_t depressed, uint32_t latched, uint32_t locked,
                           uint32_t group) {
    (void)data, (void)grab, (void)serial, (void)depressed, (void)latched, (void)locked, (void)group;
}
static void grab_repeat(void* data, struct zwp_input_method_keyboard_grab_v2* grab, int32_t rate,
                        int32_t delay) {
    (void)data, (void)grab, (void)rate, (void)delay;
}
static void popup_rectangle(void* data, struct zwp_input_popup_surface_v2* popup, int32_t x,
                            int32_t y, int32_t width, int32_t height) {
    (void)data, (void)popup;
    printf("rectangle %d %d %d %d\n", x, y, width, height);
    fflush(stdout);
}
static const struct zwp_input_popup_surface_v2_listener popup_listener = {
    .text_input_rectangle = popup_rectangle,
};

static const struct zwp_input_method_keyboard_grab_v2_listener grab_listener = {
    .keymap = grab_keymap,
    .key = grab_key,
    .modifiers = grab_modifiers,
    .repeat_info = grab_repeat,
};

int main(int argc, char** argv) {
    if (argc < 2) {
        fprintf(stderr, "usage: input-method TEXT\n");
        return 2;
    }
    struct wl_display* display = wl_display_connect(NULL);
    if (!display) {
        fprintf(stderr, "input-method: no Wayland display\n");
        return 1;
    }
    struct wl_seat* seat = bind_global(display, &wl_seat_interface, 1);
    struct zwp_input_method_manager_v2* manager =
        bind_global(display, &zwp_input_method_manager_v2_interface, 1);
    if (!seat || !manager) {
        fprintf(stderr, "input-method: no seat or no input method manager\n");
        return 1;
    }
    struct state st = {.text = argv[1], .xkb = xkb_context_new(XKB_CONTEXT_NO_FLAGS)};
    st.im = zwp_input_method_manager_v2_get_input_method(manager, seat);
    zwp_input_method_v2_add_listener(st.im, &im_listener, &st);
    if (argc > 2 && strcmp(argv[2], "--popup") == 0) {
        struct wl_compositor* compositor = bind_global(display, &wl_compositor_interface, 4);
        struct wl_shm* shm = bind_global(display, &wl_shm_interface, 1);
        if (!compositor || !shm) {
            fprintf(stderr, "input-method: no compositor or shm for the popup\n");
            return 1;
        }
        struct wl_surface* surface = wl_compositor_create_surface(compositor);
        struct zwp_input_popup_surface_v2* popup =
            zwp_input_method_v2_get_input_popup_surface(st.im, surface);
        zwp_input_popup_surface_v2_add_listener(popup, &popup_listener, &st);
        wl_surface_attach(surface, solid_buffer(shm, 120, 40, 0xc040c0), 0, 0);
        wl_surface_damage(surface, 0, 0, 120, 40);
        wl_surface_commit(surface);
    }
    struct zwp_input_method_keyboard_grab_v2* grab = zwp_input_method_v2_grab_keyboard(st.im);
    zwp_input_method_keyboard_grab_v2_add_listener(grab, &grab_listener, &st);
    printf("ready\n");
    fflush(stdout);
    while (!st.gone && wl_display_dispatch(display) >= 0) {
    }
    return st.gone ? 1 : 0;
}
