// A wl_buffer in its own shared-memory file, drawn by the client and read by the compositor:
// busy from the commit that shows it until the compositor releases it.
#pragma once

#include <cstdint>

struct wl_buffer;
struct wl_shm;
typedef struct _cairo_surface cairo_surface_t;

namespace bubbles::client {

class ShmBuffer {
public:
    // Throws std::runtime_error when the memory cannot be had.
    ShmBuffer(wl_shm* shm, int width, int height);
    ~ShmBuffer();
    ShmBuffer(const ShmBuffer&) = delete;
    ShmBuffer& operator=(const ShmBuffer&) = delete;

    int width() const { return width_; }
    int height() const { return height_; }
    int stride() const { return width_ * 4; } // in bytes
    // XRGB8888 pixels, row by row.
    uint32_t* pixels() const { return pixels_; }
    wl_buffer* buffer() const { return buffer_; }
    // A cairo surface over the same pixels, made on first use.
    cairo_surface_t* cairo_surface();

    bool busy = false;

private:
    int width_, height_;
    uint32_t* pixels_ = nullptr;
    wl_buffer* buffer_ = nullptr;
    cairo_surface_t* cairo_ = nullptr;
};

} // namespace bubbles::client
