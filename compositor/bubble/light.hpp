// A bubble whose content is light (paper 4.2, lighting components): a plain colour at an
// intensity, no client behind it. Shaped, moved, cloned and laid out like any bubble, so a
// user can steer light across the table.
#pragma once

#include "content.hpp"

#include <cstdint>
#include <functional>
#include <vector>

namespace bubbles {

class Light : public Content {
public:
    // Colour as 0xRRGGBB, intensity from 0 (dark) to 1 (full). put_out is how it goes when
    // it is closed (its owner takes it off the table).
    Light(uint32_t number, uint32_t rgb, double intensity, std::function<void(Light&)> put_out);
    ~Light() override;

    const char* kind() const override { return "light"; }
    std::string app_id() const override { return "light"; }
    std::string title() const override;
    wlr_surface* surface() const override { return nullptr; }
    wlr_box geometry() const override { return {0, 0, width, height}; }
    void for_each_surface(const SurfaceVisitor&) const override {}
    wlr_surface* surface_at(double, double, double&, double&) const override { return nullptr; }
    void set_activated(bool) override {}
    // A light has nobody to ask: it goes out, and its bubbles with it.
    void close() override;
    void configure(int, int) override {}
    wlr_texture* own_texture() const override { return texture_; }
    bool opaque() const override { return true; }
    bool keeps_without_bubble() const override { return false; }
    void prepare(wlr_renderer* renderer) override;

    uint32_t rgb() const { return rgb_; }
    double intensity() const { return intensity_; }
    void set(uint32_t rgb, double intensity);

    static constexpr int width = 320, height = 240;

private:
    std::function<void(Light&)> put_out_;
    uint32_t number_;
    uint32_t rgb_;
    double intensity_;
    // The pixman renderer's textures read the pixels they were made from: they live as long.
    std::vector<uint32_t> pixels_;
    wlr_texture* texture_ = nullptr;
    bool stale_ = true; // the texture does not show the colour yet
};

} // namespace bubbles
