// A window without a client for the control fuzz target: a buffer of its own pixels, drawn
// as a window's surfaces are, that takes the size it is configured to on its next commit (as
// a client does) and leaves the table when asked to close. It reaches what lights do not:
// configure, fullscreen and maximize, a content hidden with its last bubble.
#pragma once

#include "compositor/bubble/content.hpp"

#include <cstdint>
#include <vector>

namespace bubbles {
class Server;
}

namespace bubbles::fuzz {

class TestWindow final : public Content {
public:
    TestWindow(Server& server, int width, int height);
    ~TestWindow() override;
    TestWindow(const TestWindow&) = delete;
    TestWindow& operator=(const TestWindow&) = delete;

    const char* kind() const override { return "window"; }
    std::string app_id() const override { return "fuzz-window"; }
    std::string title() const override { return "a window of the fuzz target"; }
    wlr_surface* surface() const override { return nullptr; }
    wlr_box geometry() const override { return {0, 0, width_, height_}; }
    void for_each_surface(const SurfaceVisitor&) const override {}
    wlr_surface* surface_at(double, double, double&, double&) const override { return nullptr; }
    void set_activated(bool activated) override { activated_ = activated; }
    // The client would destroy its window: its bubbles go.
    void close() override;
    void configure(int width, int height) override;
    void set_window_state(bool fullscreen, bool maximized) override;
    wlr_texture* own_texture() const override { return texture_; }
    void prepare(wlr_renderer* renderer) override;

    // The client's next commit: a configured size is taken, as a window redrawn at it.
    void commit();
    // Back to its first size and state, for the next input.
    void reset(int width, int height);

private:
    Server& server_;
    int width_, height_;
    int pending_width_ = 0, pending_height_ = 0;
    bool activated_ = false, fullscreen_ = false, maximized_ = false;
    // The pixman renderer's textures read the pixels they were made from: they live as long.
    std::vector<uint32_t> pixels_;
    wlr_texture* texture_ = nullptr;
};

} // namespace bubbles::fuzz
