// The interaction layer (paper 6): every pointer (the mouse, whatever moves the main seat's
// cursor; each laser) has a mode of its own and a pie menu of its own, so two people in two
// modes never share state. A mode turns one pointer's press, motion and release into calls
// of existing operations (Operations); in navigate mode, and outside gestures and menus,
// input goes to the apps as before. Policy only: it reaches the rest of the compositor
// through Operations and the seat.
//
// The menu opens at empty table: a right click (mouse), the trigger (laser), Super+m. A
// press moved beyond the inner ring and released chooses the item in that direction (a
// marking gesture; the menu is drawn only if the press is held for a moment); a click opens
// it for pointing; a click outside it or on its centre closes it and does nothing else. Where
// a laser could trace (a bare table, or trace mode) its trigger moved beyond the inner ring
// traces instead of marking, since a laser has no other button to trace with.
#pragma once

#include "compositor/interact/mode.hpp"
#include "compositor/interact/pie_menu.hpp"
#include "compositor/util/timer.hpp"
#include "warp/geometry.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <vector>

struct wlr_input_device;
struct wlr_texture;
typedef struct pixman_region32 pixman_region32_t;

namespace bubbles {

class Server;
class Output;
class Bubble;

class Interaction {
public:
    explicit Interaction(Server& server);
    ~Interaction();
    Interaction(const Interaction&) = delete;
    Interaction& operator=(const Interaction&) = delete;

    // A button of a pointer device at table point `at`: true when the interaction took it
    // (the apps get nothing of it, nor of its release).
    bool button(wlr_input_device* device, const warp::Vec2& at, uint32_t button, bool pressed,
                uint32_t time_msec);
    // The pointer moved to `at`: true while a gesture or a menu has it (the apps get nothing).
    bool motion(wlr_input_device* device, const warp::Vec2& at, uint32_t time_msec);
    // A touch point (each finger its own pointer, "touch-N"): true when the interaction
    // took it. A long touch at empty table opens the menu.
    bool touch_down(int32_t id, const warp::Vec2& at, uint32_t time_msec);
    bool touch_motion(int32_t id, const warp::Vec2& at, uint32_t time_msec);
    bool touch_up(int32_t id, uint32_t time_msec);
    // Super+m: the menu at the pointer, open for pointing.
    void open_menu(wlr_input_device* device, const warp::Vec2& at);
    nlohmann::json status() const;
    // Before a frame is rendered: the textures of open menus and badges.
    void prepare();
    void render(Output& output, const pixman_region32_t& damage);
    void device_going(wlr_input_device* device);

private:
    struct Gesture {
        uint32_t bubble = 0;
        warp::Vec2 start{0, 0}, last{0, 0}, centre{0, 0}, start_translation{0, 0};
        double start_vdelta = 0;
        bool about_centre = false; // align: taken in the ring, R turns and zooms about S
        std::deque<std::pair<double, warp::Vec2>> trail; // seconds, point: for a flick
    };
    struct Pointer {
        Mode mode = Mode::navigate;
        warp::Vec2 at{0, 0};
        std::unique_ptr<PieMenu> menu;
        bool menu_shown = false;             // drawn (marking gestures need not be)
        std::optional<uint32_t> menu_button; // the press that opened it is still held
        std::unique_ptr<Timer> show_timer;   // a held press shows the menu
        std::optional<Gesture> gesture;
        std::optional<std::vector<warp::Vec2>> stroke; // the curve being traced or drawn
        // A laser's press that opened the menu where it could also trace (a bare table, trace
        // mode): where it has gone so far, a trace once it leaves the marking radius.
        std::optional<std::vector<warp::Vec2>> pending_trace;
        uint32_t stroke_on = 0;       // the bubble an annotation is drawn on; 0: a traced curve
        std::vector<uint32_t> marked; // group mode: the bubbles of the group being made
        std::set<uint32_t> swallowed; // buttons whose release is not the apps'
        std::string label;            // who, for the status
        std::optional<warp::Vec2> touch_start; // a finger down, not moved away yet
        std::optional<bool> touching;          // a finger's pointer: whether it is down
        std::unique_ptr<Timer> long_touch;     // held, it opens the menu
    };
    // The mouse is one pointer whatever device moves the cursor; each laser is one.
    const void* key_of(wlr_input_device* device) const;
    Pointer& pointer(wlr_input_device* device);
    Pointer& touch_point(int32_t id);
    // A press or release of any pointer: the menu button (none for touch) at empty table opens
    // the menu; on a bare table in navigate mode the mouse's left button traces, and so does a
    // laser's trigger once it moves beyond the marking radius (held still, it is the menu's).
    bool handle_button(Pointer& p, std::optional<uint32_t> menu_button, bool is_mouse,
                       const warp::Vec2& at, uint32_t button, bool pressed, uint32_t time_msec);
    bool handle_motion(Pointer& p, const warp::Vec2& at, uint32_t time_msec);
    void open(Pointer& p, const warp::Vec2& at, std::optional<uint32_t> held);
    void close(Pointer& p);
    // Shows the menu if the press that opened it is still held a moment from now.
    void arm_show(Pointer& p);
    // The item chosen: a mode, or a submenu opened in place.
    void choose(Pointer& p, int item);
    bool start_gesture(Pointer& p, const warp::Vec2& at, double t);
    void continue_gesture(Pointer& p, const warp::Vec2& at, double t);
    void end_gesture(Pointer& p, const warp::Vec2& at, double t);
    void damage_badge(const Pointer& p);
    void damage_trace(const std::vector<warp::Vec2>& points, size_t from);
    // Group mode: a click on a bubble marks it (with the group it is in, when nothing is
    // marked yet) or unmarks it; the marked bubbles are bonded at once.
    void toggle_mark(Pointer& p, uint32_t bubble);
    void clear_marks(Pointer& p);
    void damage_marks(const Pointer& p);
    void end_stroke(Pointer& p);
    void set_mode(Pointer& p, Mode mode);
    // The direction that is up for someone at the table's edge nearest `at`.
    double up_at(const warp::Vec2& at) const;

    Server& server_;
    std::map<const void*, Pointer> pointers_;
    std::map<int32_t, char> touch_keys_; // a stable address per finger, its pointer's key
    std::map<Mode, wlr_texture*> badges_;
    uint64_t menus_opened_ = 0, menus_drawn_ = 0, marks_ = 0;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

} // namespace bubbles
