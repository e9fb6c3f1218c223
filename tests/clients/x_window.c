/* x-window: a plain X11 window (400 × 300, class "x-window", filled with #3366cc) that sets
 * no cursor of its own, as many X programs do: it shows whatever cursor its parent, the X
 * root, has. Prints "mapped" once X has mapped it, and stays until killed. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <xcb/xcb.h>

int main(void) {
    xcb_connection_t* x = xcb_connect(NULL, NULL);
    if (xcb_connection_has_error(x)) return 1;
    xcb_screen_t* screen = xcb_setup_roots_iterator(xcb_get_setup(x)).data;
    const xcb_window_t window = xcb_generate_id(x);
    const uint32_t values[] = {0x3366cc, XCB_EVENT_MASK_STRUCTURE_NOTIFY};
    xcb_create_window(x, XCB_COPY_FROM_PARENT, window, screen->root, 0, 0, 400, 300, 0,
                      XCB_WINDOW_CLASS_INPUT_OUTPUT, screen->root_visual,
                      XCB_CW_BACK_PIXEL | XCB_CW_EVENT_MASK, values);
    const char class_name[] = "x-window\0x-window";
    xcb_change_property(x, XCB_PROP_MODE_REPLACE, window, XCB_ATOM_WM_CLASS, XCB_ATOM_STRING, 8,
                        sizeof class_name, class_name);
    xcb_change_property(x, XCB_PROP_MODE_REPLACE, window, XCB_ATOM_WM_NAME, XCB_ATOM_STRING, 8,
                        (uint32_t)strlen("x-window"), "x-window");
    xcb_map_window(x, window);
    xcb_flush(x);
    xcb_generic_event_t* event;
    while ((event = xcb_wait_for_event(x))) {
        if ((event->response_type & 0x7f) == XCB_MAP_NOTIFY) {
            printf("mapped\n");
            fflush(stdout);
        }
        free(event);
    }
    return 0;
}
