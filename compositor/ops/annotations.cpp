#include "annotations.hpp"

#include <cairo.h>
#include <drm_fourcc.h>

namespace bubbles {

Annotations::~Annotations() {
    if (texture_) wlr_texture_destroy(texture_);
    if (pixels_) cairo_surface_destroy(pixels_);
}

void Annotations::add(warp::Polygon stroke, uint32_t rgb, double width) {
    strokes_.push_back({std::move(stroke), rgb, width});
    dirty_ = true;
}

void Annotations::clear() {
    strokes_.clear();
    dirty_ = true;
}

void Annotations::prepare(wlr_renderer* renderer, int width, int height) {
    if (strokes_.empty() || width <= 0 || height <= 0) return;
    if (!dirty_ && texture_ && width == width_ && height == height_) return;
    cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
    cairo_t* cr = cairo_create(surface);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    for (const Stroke& s : strokes_) {
        cairo_set_source_rgb(cr, ((s.rgb >> 16) & 0xff) / 255.0, ((s.rgb >> 8) & 0xff) / 255.0,
                             (s.rgb & 0xff) / 255.0);
        cairo_set_line_width(cr, s.width);
        cairo_move_to(cr, s.points.front().x(), s.points.front().y());
        for (size_t k = 1; k < s.points.size(); ++k)
            cairo_line_to(cr, s.points[k].x(), s.points[k].y());
        cairo_stroke(cr);
    }
    cairo_destroy(cr);
    cairo_surface_flush(surface);
    if (texture_) wlr_texture_destroy(texture_);
    if (pixels_) cairo_surface_destroy(pixels_);
    // Cairo's ARGB32 is premultiplied native-endian ARGB: DRM's ARGB8888 on little endian.
    texture_ =
        wlr_texture_from_pixels(renderer, DRM_FORMAT_ARGB8888,
                                static_cast<uint32_t>(cairo_image_surface_get_stride(surface)),
                                static_cast<uint32_t>(width), static_cast<uint32_t>(height),
                                cairo_image_surface_get_data(surface));
    pixels_ = surface;
    width_ = width;
    height_ = height;
    dirty_ = false;
}

} // namespace bubbles
