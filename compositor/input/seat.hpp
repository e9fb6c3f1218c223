// The seat: pointer, keyboard and touch, real (libinput) and virtual. Every pointer and
// touch point runs the bubble's mapping backwards (table → pose⁻¹ → M⁻¹ → surface), so an
// app inside a warped bubble gets the coordinates of what is drawn under the pointer.
#pragma once

#include "compositor/bubble/bubble.hpp"
#include "compositor/input/edge_scroll.hpp"
#include "compositor/input/pointer_gestures.hpp"
#include "compositor/input/pointer_grab.hpp"
#include "compositor/util/listener.hpp"
#include "compositor/wlr.hpp"

#include <chrono>
#include <list>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace bubbles {

class Server;
class ShortcutsInhibitors;
class InputMethodRelay;
class Tablets;

// Where an input point lands.
struct InputTarget {
    Bubble* bubble = nullptr; // null for layer surfaces
    wlr_surface* surface = nullptr;
    double sx = 0, sy = 0; // surface-local
    ContentHit hit;        // where on the bubble, when there is one
    bool on_popup = false; // the surface is one of the bubble's popups (hit says nothing)
};

class Seat {
public:
    explicit Seat(Server& server);
    ~Seat();

    // Keyboard focus to a bubble's content (null: nobody); focus follows click.
    void focus(Bubble* bubble);
    Bubble* focused() const { return focused_; }
    // A layer surface takes the keyboard (a launcher mapped, a panel clicked); null: it went,
    // and the keyboard goes back to the focused bubble.
    void focus_layer(wlr_surface* surface);
    wlr_surface* layer_focus() const { return layer_focus_; }
    // A bubble is about to be destroyed: forget it.
    void bubble_going(Bubble& bubble);
    void apply_keyboard_config();
    // The configuration's `input` lines to every pointer and touch device (on reload).
    void apply_input_config();

    // What takes input at a table point; nothing but the inhibiting client's surfaces while
    // one inhibits input.
    InputTarget target_at(const warp::Vec2& table) const;
    // A client holds wlr-input-inhibitor, or the session is locked (a lock screen is up).
    bool inhibited() const;
    // The session was locked or unlocked, or its locker's surfaces changed: the pointer and
    // the keyboard go to a lock surface, or back to the session.
    void lock_changed();
    // Whether a key may go to the surface with the keyboard now (not while locked, unless
    // it is the locker's).
    bool keyboard_may_reach() const;
    // Whether input may reach the surface now.
    bool allowed(wlr_surface* surface) const;
    // A client's title bar or border was pressed and it asks for its window to follow the
    // pointer (move) or to be resized by it (edges as wlr_edges). Honoured when the press
    // is the one of the serial (none for Xwayland, whose requests carry none: a button must
    // be down) and was on the content's bubble; false otherwise.
    bool request_move(const Content& content, std::optional<uint32_t> serial);
    bool request_resize(const Content& content, std::optional<uint32_t> serial, uint32_t edges);
    // The content committed a new size (an interactive resize places its bubble again).
    void content_resized(Bubble& bubble);
    // What the pointer is doing with a bubble ("move", "resize"), or null; the keyboard's
    // modifiers (wlr_keyboard_modifier bits). bubblectl stats shows both.
    const char* grab_name() const;
    // What edge scrolling is doing ("idle", "dwelling", "scrolling").
    const char* edge_scroll_state() const;
    // What the window under the last pen gets it as ("tablet", "pointer"), null: none near.
    const char* pen_path() const;
    const InputMethodRelay& input_method() const { return *input_method_; }
    uint32_t modifiers() const;
    // The icon of a drag and drop under way, drawn at the pointer (null when there is none),
    // and the table point its surface's corner goes to.
    wlr_drag_icon* drag_icon() const { return drag_icon_; }
    warp::Vec2 drag_icon_origin() const;
    // An output has this scale now: the cursor theme is loaded at it, so that the pointer
    // shows there, sharp.
    void output_scale(float scale);
    // The configuration's cursor theme and size (at start and on reload), Xwayland's
    // default cursor with it.
    void apply_cursor_theme();
    // An image of the theme at scale 1 (null when the theme has none of that name).
    const wlr_xcursor_image* theme_image(const char* name) const;
    // A device of the seat's: from the backend, a virtual-pointer client, or the compositor's
    // own making (a laser).
    void add_input(wlr_input_device* device);

    wlr_seat* const wlr;
    wlr_cursor* const cursor;

private:
    struct Keyboard;
    void add_keyboard(wlr_input_device* device, bool virtual_device);
    // The seat's keyboard now (null: none), and whether a device is a virtual keyboard.
    wlr_input_device* current_keyboard_device() const;
    bool is_virtual(const wlr_input_device* device) const;
    void pointer_moved(wlr_input_device* device, uint32_t time_msec);
    // A button of any pointing device (a pen's tip too): grabs, modes, focus, the client.
    void pointer_button(wlr_input_device* device, uint32_t time_msec, uint32_t button,
                        wlr_button_state state);
    // Focus follows click: the bubble clicked comes to the front with the keyboard.
    void focus_clicked(const InputTarget& target);
    void update_capabilities();
    bool handle_binding(xkb_keysym_t sym, uint32_t modifiers);
    void activate_constraint();

    // Handlers, named after the signals they handle: the seat's own here (seat.cpp), the
    // keyboards' (seat_keyboard.cpp), the cursor's (seat_cursor.cpp), touch (seat_touch.cpp),
    // selections and drags (seat_drag.cpp).
    void handle_new_virtual_pointer(wlr_virtual_pointer_v1_new_pointer_event* event);
    void handle_new_virtual_keyboard(wlr_virtual_keyboard_v1* keyboard);
    void handle_inhibit_activate();
    void handle_inhibit_deactivate();
    void handle_cursor_motion(wlr_event_pointer_motion* event);
    void handle_cursor_motion_absolute(wlr_event_pointer_motion_absolute* event);
    void handle_cursor_button(wlr_event_pointer_button* event);
    void handle_cursor_axis(wlr_event_pointer_axis* event);
    void handle_touch_down(wlr_event_touch_down* event);
    void handle_touch_motion(wlr_event_touch_motion* event);
    void handle_touch_up(wlr_event_touch_up* event);
    void handle_touch_cancel();
    void handle_request_set_cursor(wlr_seat_pointer_request_set_cursor_event* event);
    void handle_request_set_selection(wlr_seat_request_set_selection_event* event);
    void handle_request_set_primary_selection(wlr_seat_request_set_primary_selection_event* event);
    void handle_request_start_drag(wlr_seat_request_start_drag_event* event);
    void handle_start_drag(wlr_drag* drag);

    Server& server_;
    wlr_xcursor_manager* xcursor_ = nullptr;
    std::string cursor_theme_;
    int cursor_size_ = 0;
    std::set<float> cursor_scales_; // the output scales the theme is loaded at
    std::optional<std::pair<std::string, int>> started_env_; // XCURSOR_THEME, _SIZE at start
    // The theme's image shown now (null while a client's surface is the cursor): set again
    // when a scale is loaded.
    const char* cursor_image_ = nullptr;
    void show_cursor(const char* name);
    wlr_relative_pointer_manager_v1* relative_;
    wlr_pointer_constraints_v1* constraints_;
    wlr_pointer_constraint_v1* active_constraint_ = nullptr;
    Bubble* focused_ = nullptr;
    wlr_surface* layer_focus_ = nullptr;
    bool layer_exclusive() const;
    // Keyboard focus to a surface, once there is a keyboard with a keymap to send first.
    void keyboard_enter(wlr_surface* surface);
    void keyboard_ready();
    // A lock (either kind) went: the keyboard and the pointer go back to the session.
    void give_keyboard_back();
    wlr_surface* keyboard_target_ = nullptr;
    Listener keyboard_target_destroy_;
    InputTarget unfiltered_target_at(const warp::Vec2& table) const;
    wlr_input_inhibit_manager* inhibit_ = nullptr;
    Listener inhibit_activate_, inhibit_deactivate_;
    std::unique_ptr<ShortcutsInhibitors> shortcuts_inhibitors_;
    std::unique_ptr<PointerGestures> gestures_;
    std::unique_ptr<InputMethodRelay> input_method_;
    std::unique_ptr<Tablets> tablets_;
    Bubble* pointer_bubble_ = nullptr;
    wlr_drag_icon* drag_icon_ = nullptr;
    Listener drag_icon_destroy_, drag_icon_commit_;
    warp::Rect drag_icon_box_{}; // where it was last drawn, to be drawn over when it moves
    void damage_drag_icon();
    std::optional<PointerGrab> grab_;
    // A resize let go before the client drew the size asked last: its commits still place
    // the bubble (for a second at most: a client may never take that size).
    std::optional<PointerGrab> settling_;
    std::chrono::steady_clock::time_point settle_until_;
    EdgeScroll edge_scroll_;
    // Super and a button on a bubble: left moves it, right resizes it.
    bool start_modifier_grab(const InputTarget& target, uint32_t button);
    // The bubble a client's request is about: the one under the pointer that shows it.
    Bubble* requesting_bubble(const Content& content, std::optional<uint32_t> serial) const;
    void begin_grab(PointerGrab grab);
    void end_grab();
    std::map<int32_t, Bubble*> touch_bubbles_;
    std::set<int32_t> touch_taken_; // fingers the interaction took when they went down
    std::list<std::unique_ptr<Keyboard>> keyboards_;
    int pointers_ = 0;
    std::vector<wlr_input_device*> pointing_devices_; // pointers and touch screens
    bool has_touch_ = false;
    Listener new_input_, new_virtual_pointer_, new_virtual_keyboard_, new_constraint_;
    Listener motion_, motion_absolute_, button_, axis_, frame_;
    Listener touch_down_, touch_up_, touch_motion_, touch_frame_, touch_cancel_;
    Listener request_cursor_, request_selection_, request_primary_, request_drag_, start_drag_;
    Listener constraint_destroy_;
    std::list<std::unique_ptr<Listener>> device_destroy_;
};

} // namespace bubbles
