// A widget: a fixed-size window redrawn with cairo on a period and when asked, its content
// drawn by the widget itself. Widgets are plain Wayland clients, so any widget a user writes
// with any toolkit becomes a bubble the same way.
#pragma once

#include "clients/toolkit/toplevel_window.hpp"

#include <cairo.h>

#include <chrono>
#include <functional>
#include <string>

namespace bubbles::widgets {

class WidgetWindow : public client::WindowEvents {
public:
    // draw paints the whole widget. Every period (aligned to the wall clock's whole periods)
    // tick says whether to draw again (no tick: always).
    WidgetWindow(const std::string& app_id, const std::string& title, int width, int height,
                 std::chrono::milliseconds period, std::function<void(cairo_t*, int, int)> draw,
                 std::function<bool()> tick = {});

    // Until the window is closed; the exit status.
    int run();
    void set_title(const std::string& title) { window_.set_title(title); }
    void redraw() { dirty_ = true; }

    void close_requested() override { running_ = false; }
    void configured(int, int) override { dirty_ = true; }
    void frame_done() override {}

private:
    void draw();
    client::ToplevelWindow window_;
    int width_, height_;
    std::chrono::milliseconds period_;
    std::function<void(cairo_t*, int, int)> draw_;
    std::function<bool()> tick_;
    bool running_ = true, dirty_ = true;
};

} // namespace bubbles::widgets
