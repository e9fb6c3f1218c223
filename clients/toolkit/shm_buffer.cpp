#include "clients/toolkit/shm_buffer.hpp"

#include <cairo.h>
#include <wayland-client.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <sys/mman.h>
#include <unistd.h>

namespace bubbles::client {

namespace {

const wl_buffer_listener release_listener = {
    .release = [](void* data, wl_buffer*) { static_cast<ShmBuffer*>(data)->busy = false; },
};

} // namespace

ShmBuffer::ShmBuffer(wl_shm* shm, int width, int height)
    : width_(width)
    , height_(height) {
    if (width <= 0 || height <= 0) throw std::runtime_error("a buffer needs a size");
    const size_t size = size_t(stride()) * size_t(height);
    const int fd = memfd_create("bubbles-client", MFD_CLOEXEC);
    if (fd < 0 || ftruncate(fd, off_t(size)) < 0) {
        const std::string why = std::strerror(errno);
        if (fd >= 0) close(fd);
        throw std::runtime_error("cannot make shared memory for a buffer: " + why);
    }
    void* map = mmap(nullptr, size, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
    if (map == MAP_FAILED) {
        const std::string why = std::strerror(errno);
        close(fd);
        throw std::runtime_error("cannot map a buffer: " + why);
    }
    pixels_ = static_cast<uint32_t*>(map);
    wl_shm_pool* pool = wl_shm_create_pool(shm, fd, int32_t(size));
    buffer_ = wl_shm_pool_create_buffer(pool, 0, width, height, stride(), WL_SHM_FORMAT_XRGB8888);
    wl_shm_pool_destroy(pool);
    close(fd);
    wl_buffer_add_listener(buffer_, &release_listener, this);
}

ShmBuffer::~ShmBuffer() {
    if (cairo_) cairo_surface_destroy(cairo_);
    if (buffer_) wl_buffer_destroy(buffer_);
    if (pixels_) munmap(pixels_, size_t(stride()) * size_t(height_));
}

cairo_surface_t* ShmBuffer::cairo_surface() {
    if (!cairo_)
        cairo_ = cairo_image_surface_create_for_data(reinterpret_cast<unsigned char*>(pixels_),
                                                     CAIRO_FORMAT_RGB24, width_, height_, stride());
    return cairo_;
}

} // namespace bubbles::client
