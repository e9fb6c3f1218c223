#include "clients/vnc/vnc_window.hpp"

#include "clients/vnc/key_codes.hpp"

#include <cairo.h>
#include <pango/pangocairo.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <linux/input-event-codes.h>
#include <wayland-client-protocol.h>

namespace bubbles::vnc {

namespace {

// Before the first connection there is no desktop to take the size of.
constexpr int waiting_width = 640, waiting_height = 360;
// One wheel click in the compositor's axis units.
constexpr double scroll_step = 10;
constexpr size_t max_stale_rects = 64;

void add_rect(std::optional<std::vector<Rect>>& list, const Rect& r) {
    if (!list) return;
    list->push_back(r);
    if (list->size() > max_stale_rects) list.reset(); // all of it, then
}

} // namespace

VncWindow::VncWindow(VncConnection& connection, Options options)
    : connection_(connection)
    , options_(std::move(options))
    , window_("bubble-vnc", options_.title + " (connecting)", *this) {}

int VncWindow::run() {
    pollfd extra[1] = {{connection_.notify_fd(), POLLIN, 0}};
    while (running_) {
        // A frame waits for its buffer only briefly: the compositor releases them in a frame.
        if (!window_.wait(extra, needs_draw_ && !window_.frame_pending() ? 8 : 1000)) {
            std::fprintf(stderr, "bubble-vnc: the compositor closed the connection\n");
            return 1;
        }
        if (extra[0].revents & POLLIN) take_changes();
        draw();
    }
    return 0;
}

void VncWindow::configured(int, int) {
    // The window keeps the remote desktop's size, one remote pixel per surface pixel.
    needs_draw_ = true;
}

void VncWindow::take_changes() {
    ScreenChanges c = connection_.take_changes();
    if (c.resized && c.width > 0) {
        width_ = c.width;
        height_ = c.height;
        window_.set_fixed_size(width_, height_);
        stale_.clear();
        unpresented_.clear();
        unpresented_all_ = true;
        needs_draw_ = true;
    }
    for (const Rect& r : c.damage) {
        for (auto& [buffer, stale] : stale_) add_rect(stale, r);
        unpresented_.push_back(r);
        needs_draw_ = true;
    }
    if (c.cut_text) window_.set_selection(*c.cut_text);
    if (c.state_changed) {
        state_ = c.state;
        message_ = c.message;
        retry_in_ = c.retry_in;
        needs_draw_ = true;
        if (state_ == LinkState::connected)
            window_.set_title(message_.empty() ? options_.title
                                               : message_ + " (" + options_.title + ")");
        else
            window_.set_title(options_.title + (state_ == LinkState::connecting
                                                    ? " (connecting)"
                                                    : " (disconnected)"));
    }
}

void VncWindow::draw() {
    if (!needs_draw_ || !window_.configured() || window_.frame_pending()) return;
    const bool have_desktop = width_ > 0;
    const int w = have_desktop ? width_ : waiting_width;
    const int h = have_desktop ? height_ : waiting_height;
    client::ShmBuffer* buffer = window_.free_buffer(w, h);
    if (!buffer) return;
    if (have_desktop) {
        auto found = stale_.find(buffer);
        const std::optional<std::vector<Rect>> missing =
            found == stale_.end() ? std::nullopt : found->second;
        bool copied = false;
        connection_.with_screen([&](const uint32_t* pixels, int sw, int sh) {
            if (sw != w || sh != h) return; // resized meanwhile: the next changes say so
            uint32_t* out = buffer->pixels();
            if (!missing) {
                std::memcpy(out, pixels, size_t(w) * size_t(h) * 4);
            } else {
                for (const Rect& r : *missing)
                    for (int row = r.y; row < r.y + r.height; ++row) {
                        const size_t at = size_t(row) * size_t(w) + size_t(r.x);
                        std::memcpy(out + at, pixels + at, size_t(r.width) * 4);
                    }
            }
            copied = true;
        });
        if (!copied) return;
        stale_[buffer] = std::vector<Rect>{};
    } else {
        std::fill_n(buffer->pixels(), size_t(w) * size_t(h), 0xff303030u);
    }
    if (state_ != LinkState::connected) {
        draw_note(*buffer);
        stale_[buffer] = std::nullopt; // the note covers the picture
        note_shown_ = true;
        unpresented_all_ = true;
    } else if (note_shown_) {
        note_shown_ = false;
        unpresented_all_ = true;
    }
    std::vector<client::ToplevelWindow::Rect> damage;
    if (!unpresented_all_)
        for (const Rect& r : unpresented_) damage.push_back({r.x, r.y, r.width, r.height});
    if (!unpresented_all_ && damage.empty()) damage.push_back({0, 0, 0, 0});
    std::function<void(uint64_t)> shown;
    if (options_.trace_pixel) {
        const int px = std::clamp(options_.trace_pixel->first, 0, w - 1);
        const int py = std::clamp(options_.trace_pixel->second, 0, h - 1);
        const uint32_t colour = buffer->pixels()[size_t(py) * size_t(w) + size_t(px)] & 0xffffff;
        shown = [colour](uint64_t ns) {
            std::printf("presented %llu 0x%06x\n", static_cast<unsigned long long>(ns), colour);
            std::fflush(stdout);
        };
    }
    window_.present(*buffer, damage, std::move(shown));
    unpresented_.clear();
    unpresented_all_ = false;
    needs_draw_ = false;
}

std::string VncWindow::note() const {
    if (state_ == LinkState::connecting) return "Connecting to " + options_.title;
    char retry[64];
    std::snprintf(retry, sizeof retry, "trying again in %.0f s", std::ceil(retry_in_));
    return "Disconnected from " + options_.title + "\n" + message_ + "\n" + retry;
}

void VncWindow::draw_note(client::ShmBuffer& buffer) {
    // The last picture stays, dimmed, so that one sees what was there.
    uint32_t* p = buffer.pixels();
    for (size_t i = 0, n = size_t(buffer.width()) * size_t(buffer.height()); i < n; ++i)
        p[i] = 0xff000000u | ((p[i] >> 2) & 0x3f3f3fu);
    cairo_surface_t* surface = buffer.cairo_surface();
    cairo_surface_mark_dirty(surface);
    cairo_t* cr = cairo_create(surface);
    PangoLayout* layout = pango_cairo_create_layout(cr);
    PangoFontDescription* font = pango_font_description_from_string("Sans Bold 18");
    pango_layout_set_font_description(layout, font);
    pango_font_description_free(font);
    pango_layout_set_alignment(layout, PANGO_ALIGN_CENTER);
    pango_layout_set_width(layout, (buffer.width() - 40) * PANGO_SCALE);
    pango_layout_set_wrap(layout, PANGO_WRAP_WORD_CHAR);
    const std::string text = note();
    pango_layout_set_text(layout, text.c_str(), int(text.size()));
    PangoRectangle ink{}, text_box{};
    pango_layout_get_pixel_extents(layout, &ink, &text_box);
    const double x = 20, y = (buffer.height() - text_box.height) / 2.0;
    cairo_set_source_rgba(cr, 0.55, 0.08, 0.08, 0.9);
    cairo_rectangle(cr, x + text_box.x - 16, y - 12, text_box.width + 32, text_box.height + 24);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_move_to(cr, x, y);
    pango_cairo_show_layout(cr, layout);
    g_object_unref(layout);
    cairo_destroy(cr);
    cairo_surface_flush(surface);
}

void VncWindow::pointer_motion(double x, double y) {
    pointer_x_ = int(std::floor(x));
    pointer_y_ = int(std::floor(y));
    if (state_ == LinkState::connected) connection_.pointer(pointer_x_, pointer_y_, button_mask_);
}

void VncWindow::pointer_button(uint32_t button, bool pressed) {
    const int bit = rfb_button_bit(button);
    if (!bit) return;
    button_mask_ = pressed ? (button_mask_ | bit) : (button_mask_ & ~bit);
    if (state_ == LinkState::connected) connection_.pointer(pointer_x_, pointer_y_, button_mask_);
}

void VncWindow::pointer_axis(uint32_t axis, double value) {
    // RFB scrolls with buttons 4 and 5 (up, down) and 6 and 7 (left, right), one press and
    // release a wheel click.
    const int i = axis == WL_POINTER_AXIS_VERTICAL_SCROLL ? 0 : 1;
    scroll_[i] += value;
    while (std::abs(scroll_[i]) >= scroll_step) {
        const bool forward = scroll_[i] > 0;
        const int bit = i == 0 ? (forward ? 1 << 4 : 1 << 3) : (forward ? 1 << 6 : 1 << 5);
        scroll_[i] -= forward ? scroll_step : -scroll_step;
        if (state_ != LinkState::connected) continue;
        connection_.pointer(pointer_x_, pointer_y_, button_mask_ | bit);
        connection_.pointer(pointer_x_, pointer_y_, button_mask_);
    }
}

void VncWindow::selection(const std::string& text) {
    if (state_ == LinkState::connected) connection_.cut_text(text);
}

void VncWindow::key(uint32_t evdev_code, uint32_t keysym, bool pressed, bool physical) {
    if (pressed) {
        pressed_keys_[evdev_code] = keysym;
    } else if (auto it = pressed_keys_.find(evdev_code); it != pressed_keys_.end()) {
        keysym = it->second; // released as it was pressed, whatever the modifiers are now
        pressed_keys_.erase(it);
    }
    if (state_ != LinkState::connected || keysym == 0) return;
    connection_.key(keysym, physical ? xt_keycode(evdev_code) : 0, pressed);
}

} // namespace bubbles::vnc
