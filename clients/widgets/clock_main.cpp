// bubble-clock [--size PX]: a clock widget, a face with hands and the time and date in words
// under it, redrawn every second.
#include "clients/widgets/widget_window.hpp"

#include <pango/pangocairo.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <numbers>
#include <string>

using namespace bubbles::widgets;

namespace {

void hand(cairo_t* cr, double cx, double cy, double turns, double length, double width) {
    const double a = turns * 2 * std::numbers::pi - std::numbers::pi / 2;
    cairo_set_line_width(cr, width);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_move_to(cr, cx, cy);
    cairo_line_to(cr, cx + length * std::cos(a), cy + length * std::sin(a));
    cairo_stroke(cr);
}

void text(cairo_t* cr, const std::string& s, const char* font, double cx, double y) {
    PangoLayout* layout = pango_cairo_create_layout(cr);
    PangoFontDescription* desc = pango_font_description_from_string(font);
    pango_layout_set_font_description(layout, desc);
    pango_font_description_free(desc);
    pango_layout_set_text(layout, s.c_str(), int(s.size()));
    int w = 0, h = 0;
    pango_layout_get_pixel_size(layout, &w, &h);
    cairo_move_to(cr, cx - w / 2.0, y);
    pango_cairo_show_layout(cr, layout);
    g_object_unref(layout);
}

void draw_clock(cairo_t* cr, int width, int height) {
    const std::time_t now = std::time(nullptr);
    std::tm local{};
    localtime_r(&now, &local);
    cairo_set_source_rgb(cr, 0.96, 0.95, 0.90);
    cairo_paint(cr);
    const double cx = width / 2.0, r = std::min(width, height) * 0.36, cy = r + width * 0.08;
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_arc(cr, cx, cy, r, 0, 2 * std::numbers::pi);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.15, 0.15, 0.2);
    cairo_set_line_width(cr, r * 0.04);
    cairo_stroke(cr);
    for (int i = 0; i < 12; ++i) {
        const double a = i * std::numbers::pi / 6;
        const double inner = i % 3 == 0 ? 0.78 : 0.86;
        cairo_set_line_width(cr, i % 3 == 0 ? r * 0.05 : r * 0.025);
        cairo_move_to(cr, cx + inner * r * std::cos(a), cy + inner * r * std::sin(a));
        cairo_line_to(cr, cx + 0.94 * r * std::cos(a), cy + 0.94 * r * std::sin(a));
        cairo_stroke(cr);
    }
    const double seconds = local.tm_sec, minutes = local.tm_min + seconds / 60;
    const double hours = local.tm_hour % 12 + minutes / 60;
    hand(cr, cx, cy, hours / 12, r * 0.5, r * 0.07);
    hand(cr, cx, cy, minutes / 60, r * 0.75, r * 0.045);
    cairo_set_source_rgb(cr, 0.8, 0.1, 0.1);
    hand(cr, cx, cy, seconds / 60, r * 0.85, r * 0.02);
    char time_text[32], date_text[64];
    std::strftime(time_text, sizeof time_text, "%H:%M:%S", &local);
    std::strftime(date_text, sizeof date_text, "%A %e %B %Y", &local);
    cairo_set_source_rgb(cr, 0.15, 0.15, 0.2);
    const std::string big = "Sans Bold " + std::to_string(std::max(8, int(r * 0.22)));
    const std::string small = "Sans " + std::to_string(std::max(6, int(r * 0.12)));
    text(cr, time_text, big.c_str(), cx, cy + r + r * 0.12);
    text(cr, date_text, small.c_str(), cx, cy + r + r * 0.5);
}

} // namespace

int main(int argc, char** argv) {
    int size = 240;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--help" || a == "-h") {
            std::printf("usage: bubble-clock [--size PX]\n");
            return 0;
        }
        if (a == "--size" && i + 1 < argc) {
            size = std::atoi(argv[++i]);
            if (size < 64 || size > 4096) {
                std::fprintf(stderr, "bubble-clock: --size takes 64 to 4096 pixels\n");
                return 2;
            }
        } else {
            std::fprintf(stderr,
                         "bubble-clock: unexpected argument '%s'\nusage: bubble-clock "
                         "[--size PX]\n",
                         a.c_str());
            return 2;
        }
    }
    try {
        WidgetWindow w("bubble-clock", "Clock", size, int(size * 1.25), std::chrono::seconds(1),
                       draw_clock);
        return w.run();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bubble-clock: %s\n", e.what());
        return 1;
    }
}
