#include "pie_menu.hpp"

#include "compositor/render/overlay.hpp"

#include <cairo.h>
#include <pango/pangocairo.h>

#include <cmath>

namespace bubbles {

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr int margin = 4; // pixels of texture around the outer ring

} // namespace

const std::vector<PieItem>& PieMenu::modes_menu() {
    // Eight sectors at most on a level (45°, wide enough to mark without looking); the
    // first four keep the places they had before the menu grew.
    static const std::vector<PieItem> menu = {
        {"Navigate", Mode::navigate, {}},
        {"Transform",
         std::nullopt,
         {{"Move", Mode::move, {}},
          {"Rotate", Mode::rotate, {}},
          {"Scale", Mode::scale, {}},
          {"Push", Mode::push, {}}}},
        {"Delete", Mode::remove, {}},
        {"Clone", Mode::clone, {}},
        {"View",
         std::nullopt,
         {{"Focus", Mode::focus, {}},
          {"Potential", Mode::potential, {}},
          {"Align", Mode::align, {}}}},
        {"Shape", std::nullopt, {{"Trace", Mode::trace, {}}, {"Freeform", Mode::freeform, {}}}},
        {"Group", Mode::group, {}},
        {"Content",
         std::nullopt,
         {{"Cut", Mode::cut, {}},
          {"Paste", Mode::paste, {}},
          {"Cycle", Mode::cycle, {}},
          {"Annotate", Mode::annotate, {}}}},
    };
    return menu;
}

PieMenu::PieMenu(const warp::Vec2& centre, double up)
    : centre_(centre)
    , up_(up)
    , level_(&modes_menu()) {}

PieMenu::~PieMenu() {
    if (texture_) wlr_texture_destroy(texture_);
}

int PieMenu::item_toward(const warp::Vec2& at) const {
    const warp::Vec2 d = at - centre_;
    if (d.norm() < inner_radius || level_->empty()) return -1;
    const int n = int(level_->size());
    const double step = 2 * pi / n;
    double rel = std::atan2(d.y(), d.x()) - up_ + step / 2;
    rel = std::fmod(rel, 2 * pi);
    if (rel < 0) rel += 2 * pi;
    return std::min(n - 1, int(rel / step));
}

bool PieMenu::contains(const warp::Vec2& at) const {
    return (at - centre_).norm() <= outer_radius;
}

bool PieMenu::enter(int item) {
    if (item < 0 || item >= int(level_->size()) || (*level_)[size_t(item)].submenu.empty())
        return false;
    path_ += (path_.empty() ? "" : "/") + (*level_)[size_t(item)].label;
    level_ = &(*level_)[size_t(item)].submenu;
    highlighted_ = -1;
    stale_ = true;
    return true;
}

bool PieMenu::enter(int item, const warp::Vec2& centre) {
    if (!enter(item)) return false;
    centre_ = centre;
    return true;
}

bool PieMenu::highlight(int item) {
    if (item == highlighted_) return false;
    highlighted_ = item;
    stale_ = true;
    return true;
}

warp::Rect PieMenu::bounds() const {
    const double r = outer_radius + margin;
    return {centre_.x() - r, centre_.y() - r, centre_.x() + r, centre_.y() + r};
}

void PieMenu::prepare(wlr_renderer* renderer) {
    if (!stale_ && texture_) return;
    stale_ = false;
    const int size = int(2 * (outer_radius + margin));
    cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, size, size);
    cairo_t* cr = cairo_create(surface);
    // The menu's own frame: the person it faces looks "up" along -y, so every label is
    // upright for them, whichever edge of the table they stand at.
    cairo_translate(cr, size / 2.0, size / 2.0);
    cairo_rotate(cr, up_ + pi / 2);
    const int n = int(level_->size());
    const double step = 2 * pi / n;
    PangoLayout* layout = pango_cairo_create_layout(cr);
    // 12 pt: the longest label fits its 45° sector, upright, even on the diagonals.
    PangoFontDescription* font = pango_font_description_from_string("DejaVu Sans Bold 12");
    pango_layout_set_font_description(layout, font);
    for (int k = 0; k < n; ++k) {
        const double a = -pi / 2 + k * step;
        cairo_new_path(cr);
        cairo_arc(cr, 0, 0, outer_radius, a - step / 2, a + step / 2);
        cairo_arc_negative(cr, 0, 0, inner_radius, a + step / 2, a - step / 2);
        cairo_close_path(cr);
        if (k == highlighted_)
            cairo_set_source_rgba(cr, 0.16, 0.45, 0.78, 0.95);
        else
            cairo_set_source_rgba(cr, 0.09, 0.11, 0.14, 0.92);
        cairo_fill_preserve(cr);
        cairo_set_source_rgba(cr, 0.85, 0.88, 0.92, 0.9);
        cairo_set_line_width(cr, 2);
        cairo_stroke(cr);
        const PieItem& item = (*level_)[size_t(k)];
        pango_layout_set_text(layout, item.label.c_str(), -1);
        int tw = 0, th = 0;
        pango_layout_get_pixel_size(layout, &tw, &th);
        const double r = (inner_radius + outer_radius) / 2 + 6;
        cairo_move_to(cr, r * std::cos(a) - tw / 2.0, r * std::sin(a) - th / 2.0);
        cairo_set_source_rgb(cr, 1, 1, 1);
        pango_cairo_show_layout(cr, layout);
        if (!item.submenu.empty()) {
            // A submenu: a small arrowhead at the rim, pointing on outward.
            const double tip = outer_radius - 8, base = outer_radius - 20, half = 0.06;
            cairo_new_path(cr);
            cairo_move_to(cr, tip * std::cos(a), tip * std::sin(a));
            cairo_line_to(cr, base * std::cos(a - half), base * std::sin(a - half));
            cairo_line_to(cr, base * std::cos(a + half), base * std::sin(a + half));
            cairo_close_path(cr);
            cairo_set_source_rgba(cr, 0.85, 0.88, 0.92, 0.9);
            cairo_fill(cr);
        }
    }
    // The centre: the level's path, or a cross that dismisses.
    cairo_new_path(cr);
    cairo_arc(cr, 0, 0, inner_radius - 3, 0, 2 * pi);
    cairo_set_source_rgba(cr, 0.05, 0.06, 0.08, 0.92);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0.85, 0.88, 0.92);
    cairo_set_line_width(cr, 2.5);
    cairo_move_to(cr, -8, -8);
    cairo_line_to(cr, 8, 8);
    cairo_move_to(cr, 8, -8);
    cairo_line_to(cr, -8, 8);
    cairo_stroke(cr);
    pango_font_description_free(font);
    g_object_unref(layout);
    cairo_destroy(cr);
    if (texture_) wlr_texture_destroy(texture_);
    texture_ = render::texture_from_cairo(renderer, surface);
    cairo_surface_destroy(surface);
}

} // namespace bubbles
