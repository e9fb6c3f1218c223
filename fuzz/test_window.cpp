#include "test_window.hpp"

#include "compositor/server.hpp"
#include "compositor/wlr.hpp"

#include <drm_fourcc.h>

namespace bubbles::fuzz {

TestWindow::TestWindow(Server& server, int width, int height)
    : server_(server)
    , width_(width)
    , height_(height) {}

TestWindow::~TestWindow() {
    if (texture_) wlr_texture_destroy(texture_);
}

void TestWindow::close() {
    server_.remove_bubbles_of(*this);
}

void TestWindow::configure(int width, int height) {
    // 0 lets the client choose: it keeps its size.
    pending_width_ = width > 0 ? width : width_;
    pending_height_ = height > 0 ? height : height_;
}

void TestWindow::set_window_state(bool fullscreen, bool maximized) {
    fullscreen_ = fullscreen;
    maximized_ = maximized;
}

void TestWindow::commit() {
    if (!pending_width_ || (pending_width_ == width_ && pending_height_ == height_)) return;
    width_ = pending_width_;
    height_ = pending_height_;
    pending_width_ = pending_height_ = 0;
    if (texture_) wlr_texture_destroy(texture_);
    texture_ = nullptr;
    server_.content_committed(*this, nullptr);
}

void TestWindow::reset(int width, int height) {
    width_ = width;
    height_ = height;
    pending_width_ = pending_height_ = 0;
    fullscreen_ = maximized_ = activated_ = false;
    if (texture_) wlr_texture_destroy(texture_);
    texture_ = nullptr;
}

void TestWindow::prepare(wlr_renderer* renderer) {
    if (texture_) return;
    // A checkerboard of 8-pixel squares: detail everywhere, as text is.
    pixels_.resize(static_cast<size_t>(width_) * height_);
    for (int y = 0; y < height_; ++y)
        for (int x = 0; x < width_; ++x)
            pixels_[static_cast<size_t>(y) * width_ + x] =
                ((x / 8 + y / 8) % 2) ? 0xff3a6ea5u : 0xffe8e0d0u;
    texture_ = wlr_texture_from_pixels(renderer, DRM_FORMAT_ARGB8888, width_ * 4, width_, height_,
                                       pixels_.data());
}

} // namespace bubbles::fuzz
