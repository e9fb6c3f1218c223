#include "light.hpp"

#include "compositor/wlr.hpp"

#include <algorithm>
#include <cstdio>
#include <drm_fourcc.h>

namespace bubbles {

Light::Light(uint32_t number, uint32_t rgb, double intensity, std::function<void(Light&)> put_out)
    : put_out_(std::move(put_out))
    , number_(number)
    , rgb_(rgb & 0xffffff)
    , intensity_(std::clamp(intensity, 0.0, 1.0)) {}

Light::~Light() {
    if (texture_) wlr_texture_destroy(texture_);
}

std::string Light::title() const {
    char text[48];
    std::snprintf(text, sizeof text, "light %u #%06x %.2f", number_, rgb_, intensity_);
    return text;
}

void Light::set(uint32_t rgb, double intensity) {
    rgb_ = rgb & 0xffffff;
    intensity_ = std::clamp(intensity, 0.0, 1.0);
    stale_ = true;
}

void Light::prepare(wlr_renderer* renderer) {
    if (!stale_ && texture_) return;
    const auto channel = [&](int shift) {
        return static_cast<uint32_t>(std::lround(((rgb_ >> shift) & 0xff) * intensity_));
    };
    const uint32_t pixel = 0xff000000u | channel(16) << 16 | channel(8) << 8 | channel(0);
    if (texture_) wlr_texture_destroy(texture_);
    pixels_.assign(static_cast<size_t>(width) * height, pixel);
    texture_ = wlr_texture_from_pixels(renderer, DRM_FORMAT_ARGB8888, width * 4, width, height,
                                       pixels_.data());
    stale_ = false;
}

void Light::close() {
    // The owner destroys this light: the function is moved out first.
    auto put_out = std::move(put_out_);
    if (put_out) put_out(*this);
}

} // namespace bubbles
