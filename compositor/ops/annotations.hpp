// Annotation strokes of paper 6.4: stored in the content's own coordinates, so that every
// bubble showing the content draws them, warped with it (a clone mirrors them). They are
// drawn into one transparent layer the size of the content, which the painters draw over
// the client's surfaces through the same mesh.
#pragma once

#include "compositor/wlr.hpp"
#include "warp/geometry.hpp"

#include <cairo.h>
#include <vector>

namespace bubbles {

class Annotations {
public:
    struct Stroke {
        warp::Polygon points;
        uint32_t rgb;
        double width;
    };
    const std::vector<Stroke>& strokes() const { return strokes_; }

    Annotations() = default;
    ~Annotations();
    Annotations(const Annotations&) = delete;
    Annotations& operator=(const Annotations&) = delete;

    // A stroke in content (texture) coordinates, drawn with the colour (RGB) and width.
    void add(warp::Polygon stroke, uint32_t rgb, double width);
    void clear();
    bool empty() const { return strokes_.empty(); }
    size_t size() const { return strokes_.size(); }

    // Redraws the layer for a content of the given size when strokes or size changed. Not
    // between wlr_renderer_begin and end: textures cannot be made while rendering.
    void prepare(wlr_renderer* renderer, int width, int height);
    // The layer as last prepared (null without strokes).
    wlr_texture* texture() const { return strokes_.empty() ? nullptr : texture_; }

private:
    std::vector<Stroke> strokes_;
    wlr_texture* texture_ = nullptr;
    // The pixels the texture was made from. wlroots 0.15's pixman renderer keeps pointing at
    // them rather than copying, so they live as long as the texture.
    cairo_surface_t* pixels_ = nullptr;
    int width_ = 0, height_ = 0;
    bool dirty_ = true;
};

} // namespace bubbles
