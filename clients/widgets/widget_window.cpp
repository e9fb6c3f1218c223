#include "clients/widgets/widget_window.hpp"

#include <cstdio>

namespace bubbles::widgets {

WidgetWindow::WidgetWindow(const std::string& app_id, const std::string& title, int width,
                           int height, std::chrono::milliseconds period,
                           std::function<void(cairo_t*, int, int)> draw, std::function<bool()> tick)
    : window_(app_id, title, *this)
    , width_(width)
    , height_(height)
    , period_(period)
    , draw_(std::move(draw))
    , tick_(std::move(tick)) {
    window_.set_fixed_size(width, height);
}

int WidgetWindow::run() {
    using clock = std::chrono::system_clock;
    auto next = clock::now();
    while (running_) {
        const auto now = clock::now();
        if (now >= next) {
            if (!tick_ || tick_()) dirty_ = true;
            // The next whole period of the wall clock: a clock's second hand moves on time.
            const auto since = now.time_since_epoch();
            next = clock::time_point(since - since % period_ + period_);
        }
        draw();
        const auto wait =
            std::chrono::duration_cast<std::chrono::milliseconds>(next - clock::now());
        if (!window_.wait({}, int(std::max<long>(wait.count(), 0) + 1))) {
            std::fprintf(stderr, "widget: the compositor closed the connection\n");
            return 1;
        }
    }
    return 0;
}

void WidgetWindow::draw() {
    if (!dirty_ || !window_.configured() || window_.frame_pending()) return;
    client::ShmBuffer* buffer = window_.free_buffer(width_, height_);
    if (!buffer) return;
    cairo_surface_t* surface = buffer->cairo_surface();
    cairo_t* cr = cairo_create(surface);
    draw_(cr, width_, height_);
    cairo_destroy(cr);
    cairo_surface_flush(surface);
    window_.present(*buffer, {});
    dirty_ = false;
}

} // namespace bubbles::widgets
