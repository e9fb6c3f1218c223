// Input methods (fcitx5, ibus, a virtual keyboard's word list) typing into windows, as in
// sway: text-input-v3 is what a window offers (foot, GTK, Qt), input-method-v2 what the
// input method speaks, and the relay passes between the two for the surface with the
// keyboard. The window's state (surrounding text, content type) goes to the input method;
// its preedit, commits and deletions go to the window. While the input method grabs the
// keyboard it gets the keys instead of the window, except those of its own virtual keyboard
// (what it types through it reaches the window). Its candidate window (an input popup
// surface) shows unwarped just below the text cursor, wherever the warp puts that.
#pragma once

#include "compositor/util/listener.hpp"
#include "compositor/wlr.hpp"
#include "warp/geometry.hpp"

#include <functional>
#include <list>
#include <memory>
#include <optional>

namespace bubbles {

class InputMethodRelay {
public:
    struct Hooks {
        // A point of a window's surface on the table; none where it does not show.
        std::function<std::optional<warp::Vec2>(wlr_surface*, double x, double y)> to_table;
        // What the candidate windows show, or where, changed.
        std::function<void()> damage;
    };
    InputMethodRelay(wl_display* display, wlr_seat* seat, Hooks hooks);
    ~InputMethodRelay();
    InputMethodRelay(const InputMethodRelay&) = delete;
    InputMethodRelay& operator=(const InputMethodRelay&) = delete;

    // Where a key of this keyboard goes instead of the focused window: the input method's
    // grab, or null.
    wlr_input_method_keyboard_grab_v2* grab_for(wlr_input_device* keyboard) const;
    // The candidate windows that show, each with the table point of its top-left corner.
    void for_each_popup(const std::function<void(wlr_surface*, const warp::Vec2&)>& visit) const;
    // The text cursor of the window composed for (surface-local), if any: bubblectl stats.
    std::optional<wlr_box> text_cursor() const;
    // The input method takes the keys (it composes them): bubblectl stats.
    bool grabs_keyboard() const { return grab_ && input_method_; }
    // Where the candidate windows go on the table: below the text cursor.
    std::optional<warp::Vec2> popup_origin() const;

private:
    struct TextInput {
        wlr_text_input_v3* wlr;
        Listener enable, commit, disable, destroy;
    };
    struct Popup {
        wlr_input_popup_surface_v2* wlr;
        Listener map, unmap, commit, destroy;
    };
    void add_popup(wlr_input_popup_surface_v2* popup);
    // The text cursor, as the candidate windows see it (from their own corner).
    void send_rectangle(wlr_input_popup_surface_v2* popup);
    void add_text_input(wlr_text_input_v3* text_input);
    void add_input_method(wlr_input_method_v2* input_method);
    void focus_changed(wlr_surface* surface);
    // The enabled text input of the surface with the keyboard, if any.
    wlr_text_input_v3* active() const;
    // The input method told it composes for this window (once), and the window's state.
    void activate(wlr_text_input_v3* text_input);
    // The window's state to the input method, and done.
    void send_state(wlr_text_input_v3* text_input);
    void deactivate();
    // The input method's commit to the window.
    void deliver();

    wlr_seat* seat_;
    Hooks hooks_;
    wlr_text_input_manager_v3* text_inputs_;
    wlr_input_method_manager_v2* input_methods_;
    wlr_input_method_v2* input_method_ = nullptr;
    bool activated_ = false; // what the input method was last told
    wlr_input_method_keyboard_grab_v2* grab_ = nullptr;
    std::list<std::unique_ptr<TextInput>> inputs_;
    std::list<std::unique_ptr<Popup>> popups_;
    Listener new_text_input_, new_input_method_, focus_change_;
    Listener im_commit_, im_grab_, im_destroy_, im_new_popup_, grab_destroy_;
};

} // namespace bubbles
