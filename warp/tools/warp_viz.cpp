// warp-viz: pictures of the warp in the manner of the paper's figures 4, 6 and 12.
//   potential.png    the colour-coded potential field with field lines, S and ∂C₂
//   checkerboard.png a checkerboard with text, warped (the bubble as drawn)
//   vdelta.png       the same for a series of V_Δ, from a clip to S towards the rectangle
//   modes.png        potential difference, constrained width and the convex special case
#include "cli_support.hpp"

#include <cairo.h>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

using namespace bubbles::warp;
using namespace bubbles::warp::tools;

namespace {

using SurfacePtr = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using ContextPtr = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

SurfacePtr make_surface(int w, int h) {
    return SurfacePtr(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h), cairo_surface_destroy);
}
ContextPtr make_context(cairo_surface_t* s) {
    return ContextPtr(cairo_create(s), cairo_destroy);
}

void write_png(cairo_surface_t* s, const std::filesystem::path& path) {
    if (cairo_surface_write_to_png(s, path.c_str()) != CAIRO_STATUS_SUCCESS)
        throw UsageError("cannot write " + path.string());
}

// A content picture: checkerboard, a grid of labels, and a paragraph of text.
SurfacePtr make_content(int w, int h) {
    SurfacePtr s = make_surface(w, h);
    ContextPtr cr = make_context(s.get());
    const int cell = 40;
    for (int y = 0; y < h; y += cell) {
        for (int x = 0; x < w; x += cell) {
            const bool dark = ((x / cell) + (y / cell)) % 2;
            cairo_set_source_rgb(cr.get(), dark ? 0.20 : 0.93, dark ? 0.33 : 0.93,
                                 dark ? 0.55 : 0.88);
            cairo_rectangle(cr.get(), x, y, cell, cell);
            cairo_fill(cr.get());
        }
    }
    cairo_select_font_face(cr.get(), "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
    cairo_set_font_size(cr.get(), 13);
    for (int y = 0; y < h; y += 2 * cell) {
        for (int x = 0; x < w; x += 2 * cell) {
            char label[32];
            std::snprintf(label, sizeof label, "%c%d", 'A' + (x / (2 * cell)) % 26, y / (2 * cell));
            cairo_set_source_rgb(cr.get(), 0.8, 0.1, 0.1);
            cairo_move_to(cr.get(), x + 6, y + 25);
            cairo_show_text(cr.get(), label);
        }
    }
    cairo_set_source_rgba(cr.get(), 1, 1, 1, 0.85);
    cairo_rectangle(cr.get(), w * 0.3, h * 0.38, w * 0.4, h * 0.24);
    cairo_fill(cr.get());
    cairo_set_source_rgb(cr.get(), 0, 0, 0);
    cairo_set_font_size(cr.get(), 15);
    const char* lines[] = {"Interactive Environment-Aware", "Display Bubbles: the focus S",
                           "shows this text undistorted;", "the rest is compressed into C."};
    for (int k = 0; k < 4; ++k) {
        cairo_move_to(cr.get(), w * 0.31, h * 0.38 + 24 + k * 22);
        cairo_show_text(cr.get(), lines[k]);
    }
    cairo_surface_flush(s.get());
    return s;
}

uint32_t sample_bilinear(cairo_surface_t* src, const Vec2& p) {
    const int w = cairo_image_surface_get_width(src), h = cairo_image_surface_get_height(src);
    const int stride = cairo_image_surface_get_stride(src) / 4;
    const auto* px = reinterpret_cast<const uint32_t*>(cairo_image_surface_get_data(src));
    const double fx = std::clamp(p.x() - 0.5, 0.0, w - 1.0),
                 fy = std::clamp(p.y() - 0.5, 0.0, h - 1.0);
    const int x0 = std::min(static_cast<int>(fx), w - 2),
              y0 = std::min(static_cast<int>(fy), h - 2);
    const double tx = fx - x0, ty = fy - y0;
    uint32_t out = 0;
    for (int c = 0; c < 32; c += 8) {
        auto ch = [&](int x, int y) {
            return static_cast<double>((px[y * stride + x] >> c) & 0xff);
        };
        const double v = (1 - ty) * ((1 - tx) * ch(x0, y0) + tx * ch(x0 + 1, y0)) +
                         ty * ((1 - tx) * ch(x0, y0 + 1) + tx * ch(x0 + 1, y0 + 1));
        out |= static_cast<uint32_t>(std::lround(v)) << c;
    }
    return out;
}

// Draws the content through the mesh: every output pixel asks M⁻¹ for its content point,
// exactly as input is mapped.
void draw_warped(cairo_surface_t* content, const WarpMesh& mesh, cairo_surface_t* out, int ox,
                 int oy) {
    cairo_surface_flush(out);
    const InverseLookup inverse(mesh);
    const int W = static_cast<int>(mesh.rect().width()), H = static_cast<int>(mesh.rect().height());
    const int stride = cairo_image_surface_get_stride(out) / 4;
    auto* px = reinterpret_cast<uint32_t*>(cairo_image_surface_get_data(out));
    for (int y = 0; y < H; ++y) {
        for (int x = 0; x < W; ++x) {
            const auto xy = inverse.content_at({x + 0.5, y + 0.5});
            if (xy) px[(y + oy) * stride + x + ox] = sample_bilinear(content, *xy);
        }
    }
    cairo_surface_mark_dirty(out);
}

void stroke_polygon(cairo_t* cr, const Polygon& p, double r, double g, double b, double width,
                    double ox = 0, double oy = 0) {
    if (p.empty()) return;
    cairo_set_source_rgb(cr, r, g, b);
    cairo_set_line_width(cr, width);
    cairo_move_to(cr, p[0].x() + ox, p[0].y() + oy);
    for (const Vec2& q : p) cairo_line_to(cr, q.x() + ox, q.y() + oy);
    cairo_close_path(cr);
    cairo_stroke(cr);
}

void label(cairo_t* cr, const std::string& text, double x, double y) {
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
    cairo_set_font_size(cr, 22);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_move_to(cr, x, y);
    cairo_show_text(cr, text.c_str());
}

void colour_map(double t, double& r, double& g, double& b) {
    // A perceptual ramp from deep blue (V_R) through teal and green to yellow (V_S).
    static const double stops[5][3] = {{0.27, 0.00, 0.33},
                                       {0.23, 0.32, 0.55},
                                       {0.13, 0.57, 0.55},
                                       {0.37, 0.79, 0.38},
                                       {0.99, 0.91, 0.14}};
    t = std::clamp(t, 0.0, 1.0) * 4;
    const int k = std::min(3, static_cast<int>(t));
    const double f = t - k;
    r = stops[k][0] + f * (stops[k + 1][0] - stops[k][0]);
    g = stops[k][1] + f * (stops[k + 1][1] - stops[k][1]);
    b = stops[k][2] + f * (stops[k + 1][2] - stops[k][2]);
}

Warp must(Result<Warp> w) {
    if (!w) throw UsageError(w.error().message);
    return std::move(w).value();
}

void potential_picture(const ShapeFile& f, const WarpParams& params,
                       const std::filesystem::path& path) {
    Warper warper;
    const Warp w = must(warper.compute(f.S, f.R, params));
    const int W = static_cast<int>(f.R.width()), H = static_cast<int>(f.R.height());
    SurfacePtr s = make_surface(W, H);
    {
        auto* px = reinterpret_cast<uint32_t*>(cairo_image_surface_get_data(s.get()));
        const int stride = cairo_image_surface_get_stride(s.get()) / 4;
        for (int y = 0; y < H; ++y) {
            for (int x = 0; x < W; ++x) {
                const double V = (w.field->potential({x + 0.5, y + 0.5}) - V_R) / (V_S - V_R);
                double r, g, b;
                colour_map(V, r, g, b);
                // Iso-potential lines every 5% of the range make the field's shape readable.
                const double band = std::abs(std::remainder(V, 0.05));
                const double shade = V < 0.999 && band < 0.003 ? 0.75 : 1.0;
                px[y * stride + x] = 0xff000000u | (static_cast<uint32_t>(r * shade * 255) << 16) |
                                     (static_cast<uint32_t>(g * shade * 255) << 8) |
                                     static_cast<uint32_t>(b * shade * 255);
            }
        }
        cairo_surface_mark_dirty(s.get());
    }
    ContextPtr cr = make_context(s.get());
    FieldLineTracer tracer(*w.field, params.trace);
    std::vector<PathPoint> line;
    const Polygon border = {{f.R.x0, f.R.y0}, {f.R.x1, f.R.y0}, {f.R.x1, f.R.y1}, {f.R.x0, f.R.y1}};
    const double perimeter = 2 * (f.R.width() + f.R.height());
    const int seeds = 96;
    cairo_set_source_rgba(cr.get(), 1, 1, 1, 0.8);
    cairo_set_line_width(cr.get(), 1.2);
    for (int k = 0; k < seeds; ++k) {
        double s_along = perimeter * (k + 0.5) / seeds;
        Vec2 p = border[0];
        for (int e = 0; e < 4; ++e) {
            const Vec2 a = border[e], b = border[(e + 1) % 4];
            const double len = (b - a).norm();
            if (s_along <= len) {
                p = a + (b - a) * (s_along / len);
                break;
            }
            s_along -= len;
        }
        tracer.to_focus(p, line);
        cairo_move_to(cr.get(), line[0].x.x(), line[0].x.y());
        for (double t = 0; t <= line.back().s; t += 2) {
            const Vec2 q = FieldLineTracer::point_at(line, t);
            cairo_line_to(cr.get(), q.x(), q.y());
        }
        cairo_stroke(cr.get());
    }
    stroke_polygon(cr.get(), f.S.points(), 0.9, 0.1, 0.5, 3);
    stroke_polygon(cr.get(), w.mesh.outline(), 1, 1, 1, 2.5);
    write_png(s.get(), path);
}

void warped_picture(cairo_surface_t* content, const ShapeFile& f, const WarpParams& params,
                    const std::filesystem::path& path) {
    Warper warper;
    const Warp w = must(warper.compute(f.S, f.R, params));
    const int W = static_cast<int>(f.R.width()), H = static_cast<int>(f.R.height());
    SurfacePtr s = make_surface(W, H);
    ContextPtr cr = make_context(s.get());
    cairo_set_source_rgb(cr.get(), 0.12, 0.12, 0.12);
    cairo_paint(cr.get());
    draw_warped(content, w.mesh, s.get(), 0, 0);
    stroke_polygon(cr.get(), f.S.points(), 0.9, 0.1, 0.5, 1.5);
    write_png(s.get(), path);
}

// Several warps side by side, each with its caption.
void series_picture(cairo_surface_t* content, const ShapeFile& f,
                    const std::vector<std::pair<std::string, WarpParams>>& panels, int columns,
                    const std::filesystem::path& path) {
    const int W = static_cast<int>(f.R.width()), H = static_cast<int>(f.R.height());
    const int caption = 36, gap = 10;
    const int rows = (static_cast<int>(panels.size()) + columns - 1) / columns;
    SurfacePtr s = make_surface(columns * (W + gap) + gap, rows * (H + caption + gap) + gap);
    ContextPtr cr = make_context(s.get());
    cairo_set_source_rgb(cr.get(), 1, 1, 1);
    cairo_paint(cr.get());
    Warper warper;
    for (size_t k = 0; k < panels.size(); ++k) {
        const int ox = gap + static_cast<int>(k % columns) * (W + gap);
        const int oy = gap + static_cast<int>(k / columns) * (H + caption + gap);
        const Warp w = must(warper.compute(f.S, f.R, panels[k].second));
        cairo_set_source_rgb(cr.get(), 0.12, 0.12, 0.12);
        cairo_rectangle(cr.get(), ox, oy + caption, W, H);
        cairo_fill(cr.get());
        draw_warped(content, w.mesh, s.get(), ox, oy + caption);
        stroke_polygon(cr.get(), f.S.points(), 0.9, 0.1, 0.5, 1.5, ox, oy + caption);
        label(cr.get(), panels[k].first, ox + 4, oy + caption - 10);
    }
    write_png(s.get(), path);
}

int run(int argc, char** argv) {
    const Options opts(argc, argv, 1,
                       {"--shape", "--demo", "--out", "--field", "--grid", "--vdelta", "--ddelta",
                        "--mode", "--solver"},
                       {"--help"});
    if (opts.has("--help")) {
        std::puts("usage: warp-viz [--shape FILE.json | --demo blob|kidney|star] [--out DIR] [warp "
                  "options]\n"
                  "  Writes potential.png, checkerboard.png, vdelta.png and modes.png into DIR\n"
                  "  (default out/warp-viz). Warp options as for warp-tool.");
        return 0;
    }
    ShapeFile f{Rect::from_size(800, 600),
                demo_shape(opts.get("--demo").value_or("kidney"), Rect::from_size(800, 600))};
    if (auto shape = opts.get("--shape")) f = load_shape_file(*shape);
    const std::filesystem::path dir = opts.get("--out").value_or("out/warp-viz");
    std::filesystem::create_directories(dir);
    const WarpParams params = warp_params_from(opts);
    SurfacePtr content =
        make_content(static_cast<int>(f.R.width()), static_cast<int>(f.R.height()));

    WarpParams field_params = params;
    if (field_params.mode == ContextMode::convex) field_params.mode = ContextMode::potential;
    potential_picture(f, field_params, dir / "potential.png");
    warped_picture(content.get(), f, params, dir / "checkerboard.png");

    std::vector<std::pair<std::string, WarpParams>> series;
    for (double v : {0.002, 0.01, 0.05, 0.12, 0.5, 1e6}) {
        WarpParams p = params;
        p.mode = ContextMode::potential;
        p.V_delta = v;
        char text[64];
        std::snprintf(text, sizeof text, "V_delta = %g", v);
        series.emplace_back(text, p);
    }
    series_picture(content.get(), f, series, 3, dir / "vdelta.png");

    std::vector<std::pair<std::string, WarpParams>> modes;
    for (ContextMode m : {ContextMode::potential, ContextMode::distance, ContextMode::convex}) {
        WarpParams p = params;
        p.mode = m;
        modes.emplace_back(
            std::string(context_mode_name(m)) +
                (m == ContextMode::potential ? " (V_delta " : " (D_delta ") +
                std::to_string(m == ContextMode::potential ? p.V_delta : p.D_delta).substr(0, 5) +
                ")",
            p);
    }
    series_picture(content.get(), f, modes, 3, dir / "modes.png");
    std::printf("warp-viz: pictures in %s: potential.png checkerboard.png vdelta.png modes.png\n",
                std::filesystem::absolute(dir).c_str());
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "warp-viz: %s\n", e.what());
        return 2;
    }
}
