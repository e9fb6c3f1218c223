// bubble-vnc's window: the remote desktop at one remote pixel per surface pixel, the seat's
// input sent back, and a dimmed picture with a note while the link is down.
#pragma once

#include "clients/toolkit/toplevel_window.hpp"
#include "clients/vnc/vnc_connection.hpp"

#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace bubbles::vnc {

class VncWindow : public client::WindowEvents {
public:
    struct Options {
        std::string title;
        // Prints "presented NS 0xRRGGBB" for every frame the compositor draws, with that
        // pixel's colour and the repaint's time: how the benchmark times a change from the
        // server to the table.
        std::optional<std::pair<int, int>> trace_pixel;
    };
    VncWindow(VncConnection& connection, Options options);

    // Runs until the window is closed or the compositor goes; the exit status.
    int run();

    void configured(int width, int height) override;
    void close_requested() override { running_ = false; }
    void frame_done() override { draw(); }
    void pointer_motion(double x, double y) override;
    void pointer_button(uint32_t button, bool pressed) override;
    void pointer_axis(uint32_t axis, double value) override;
    void key(uint32_t evdev_code, uint32_t keysym, bool pressed, bool physical) override;
    void selection(const std::string& text) override;

private:
    void take_changes();
    void draw();
    void draw_note(client::ShmBuffer& buffer);
    void mark_all_stale();
    std::string note() const;

    VncConnection& connection_;
    Options options_;
    client::ToplevelWindow window_;
    bool running_ = true;
    bool needs_draw_ = true;
    int width_ = 0, height_ = 0; // the remote desktop; 0 before the first connection
    LinkState state_ = LinkState::connecting;
    std::string message_;
    double retry_in_ = 0;
    // What each buffer still lacks of the remote desktop (nullopt: all of it), and what changed
    // since the last frame the compositor was given.
    std::map<const client::ShmBuffer*, std::optional<std::vector<Rect>>> stale_;
    std::vector<Rect> unpresented_;
    bool unpresented_all_ = true;
    bool note_shown_ = false;
    int button_mask_ = 0;
    int pointer_x_ = 0, pointer_y_ = 0;
    double scroll_[2] = {0, 0};
    std::map<uint32_t, uint32_t> pressed_keys_; // evdev code -> keysym sent at its press
};

} // namespace bubbles::vnc
