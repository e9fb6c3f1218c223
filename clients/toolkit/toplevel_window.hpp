// One xdg-shell toplevel of a plain Wayland client, with shared-memory buffers and the seat's
// pointer and keyboard: what bubble-vnc and the widgets are built on, so that each of them
// only draws and reacts.
#pragma once

#include "clients/toolkit/clipboard.hpp"
#include "clients/toolkit/shm_buffer.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <poll.h>
#include <span>
#include <string>
#include <vector>

struct wl_display;
struct wl_registry;
struct wl_compositor;
struct wl_shm;
struct wl_seat;
struct wl_pointer;
struct wl_keyboard;
struct wl_surface;
struct wl_callback;
struct wl_data_device_manager;
struct xdg_wm_base;
struct xdg_surface;
struct xdg_toplevel;
struct xkb_context;
struct xkb_keymap;
struct xkb_state;

namespace bubbles::client {

// What the window reports; every handler may be left out.
class WindowEvents {
public:
    virtual ~WindowEvents() = default;
    // The compositor's suggested size (0 where the client chooses).
    virtual void configured(int /*width*/, int /*height*/) {}
    virtual void close_requested() {}
    virtual void frame_done() {}
    virtual void pointer_motion(double /*x*/, double /*y*/) {}
    virtual void pointer_button(uint32_t /*evdev_button*/, bool /*pressed*/) {}
    // WL_POINTER_AXIS_*; value in the compositor's scroll units (10 a wheel click).
    virtual void pointer_axis(uint32_t /*axis*/, double /*value*/) {}
    // keysym as the keymap gives it with the modifiers held; physical tells whether the
    // keymap is an evdev one, where keycodes name places on a real keyboard.
    virtual void key(uint32_t /*evdev_code*/, uint32_t /*keysym*/, bool /*pressed*/,
                     bool /*physical*/) {}
    // Another client made this text the selection (offered while the window has focus).
    virtual void selection(const std::string& /*text*/) {}
};

class ToplevelWindow {
public:
    // Connects to the compositor in WAYLAND_DISPLAY; throws std::runtime_error when it cannot.
    ToplevelWindow(const std::string& app_id, const std::string& title, WindowEvents& events);
    ~ToplevelWindow();
    ToplevelWindow(const ToplevelWindow&) = delete;
    ToplevelWindow& operator=(const ToplevelWindow&) = delete;

    void set_title(const std::string& title);
    // Fixes the window's size (the remote desktop's, a widget's own).
    void set_fixed_size(int width, int height);
    bool configured() const { return configured_; }
    // Makes text the seat's selection (once the window has had an input event).
    void set_selection(const std::string& text);

    // A buffer the compositor does not hold, of that size; null when all are busy.
    ShmBuffer* free_buffer(int width, int height);
    // Shows the buffer, damaged where given (all of it when empty). shown is called with the
    // time of the compositor's repaint that drew it (CLOCK_MONOTONIC nanoseconds, to the
    // millisecond): the frame callback's, since wlroots' headless outputs of this version
    // answer no presentation feedback.
    struct Rect {
        int x, y, width, height;
    };
    void present(ShmBuffer& buffer, std::span<const Rect> damage,
                 std::function<void(uint64_t)> shown = {});
    bool frame_pending() const { return frame_callback_ != nullptr; }

    // Flushes requests, waits for the compositor or one of the extra descriptors (their revents
    // are filled in) at most timeout_ms, and dispatches. False when the connection is lost.
    bool wait(std::span<pollfd> extra, int timeout_ms);

    // Listener entry points (called from the C callbacks).
    void on_global(wl_registry* registry, uint32_t name, const char* interface, uint32_t version);
    void on_configure(int width, int height);
    void on_surface_configure(uint32_t serial);
    void on_seat_capabilities(uint32_t caps);
    void on_keymap(int fd, uint32_t size);
    void on_key(uint32_t key, bool pressed);
    void on_modifiers(uint32_t depressed, uint32_t latched, uint32_t locked, uint32_t group);
    void on_frame_done(uint32_t ms);
    void note_serial(uint32_t serial) { last_serial_ = serial; }
    WindowEvents& events;

private:
    wl_display* display_ = nullptr;
    wl_registry* registry_ = nullptr;
    wl_compositor* compositor_ = nullptr;
    wl_shm* shm_ = nullptr;
    wl_seat* seat_ = nullptr;
    wl_pointer* pointer_ = nullptr;
    wl_keyboard* keyboard_ = nullptr;
    xdg_wm_base* wm_base_ = nullptr;
    wl_surface* surface_ = nullptr;
    xdg_surface* xdg_surface_ = nullptr;
    xdg_toplevel* toplevel_ = nullptr;
    wl_callback* frame_callback_ = nullptr;
    std::function<void(uint64_t)> shown_;
    xkb_context* xkb_ = nullptr;
    xkb_keymap* keymap_ = nullptr;
    xkb_state* xkb_state_ = nullptr;
    bool physical_keymap_ = false;
    wl_data_device_manager* data_device_manager_ = nullptr;
    std::unique_ptr<Clipboard> clipboard_;
    uint32_t last_serial_ = 0;
    bool configured_ = false;
    int pending_width_ = 0, pending_height_ = 0;
    std::vector<std::unique_ptr<ShmBuffer>> buffers_;
};

} // namespace bubbles::client
