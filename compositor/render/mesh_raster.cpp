#include "mesh_raster.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace bubbles::render {

namespace {

constexpr int frac_bits = 16;
constexpr double fixed_one = 1 << frac_bits;

// Two channels at a time (0x00RR00BB and 0x00AA00GG lanes): a + (b - a) * f / 256.
inline uint32_t lerp_pixel(uint32_t a, uint32_t b, uint32_t f) {
    const uint32_t g = 256 - f;
    const uint32_t rb = (((a & 0xff00ffu) * g + (b & 0xff00ffu) * f) >> 8) & 0xff00ffu;
    const uint32_t ag = (((a >> 8) & 0xff00ffu) * g + ((b >> 8) & 0xff00ffu) * f) & 0xff00ff00u;
    return rb | ag;
}

// Premultiplied OVER.
inline uint32_t over(uint32_t src, uint32_t dst) {
    const uint32_t a = src >> 24;
    if (a == 255) return src;
    if (a == 0 && src == 0) return dst;
    const uint32_t k = 255 - a;
    uint32_t rb = (dst & 0xff00ffu) * k + 0x800080u;
    rb = ((rb + ((rb >> 8) & 0xff00ffu)) >> 8) & 0xff00ffu;
    uint32_t ag = ((dst >> 8) & 0xff00ffu) * k + 0x800080u;
    ag = (ag + ((ag >> 8) & 0xff00ffu)) & 0xff00ff00u;
    return src + (rb | ag);
}

// Vertices are stored as floats for the GPU; the rasteriser computes in double.
struct Vertex {
    double x, y, s, t;
};

inline Vertex widen(const MeshVertex& v) {
    return {static_cast<double>(v.x), static_cast<double>(v.y), static_cast<double>(v.s),
            static_cast<double>(v.t)};
}

struct Affine {
    double a, b, c; // s = a x + b y + c
    double d, e, f; // t = d x + e y + f
};

// The map from output to source pixels of one triangle; false when it is degenerate.
bool triangle_affine(const Vertex& p0, const Vertex& p1, const Vertex& p2, const MeshSource& source,
                     Affine& m) {
    const double ux = p1.x - p0.x, uy = p1.y - p0.y, vx = p2.x - p0.x, vy = p2.y - p0.y;
    const double det = ux * vy - uy * vx;
    if (std::abs(det) < 1e-9) return false;
    const double kx = source.scale_x, ky = source.scale_y;
    const double ds1 = (p1.s - p0.s) * kx, ds2 = (p2.s - p0.s) * kx;
    const double dt1 = (p1.t - p0.t) * ky, dt2 = (p2.t - p0.t) * ky;
    m.a = (ds1 * vy - ds2 * uy) / det;
    m.b = (ds2 * ux - ds1 * vx) / det;
    m.d = (dt1 * vy - dt2 * uy) / det;
    m.e = (dt2 * ux - dt1 * vx) / det;
    m.c = (p0.s - source.x) * kx - m.a * p0.x - m.b * p0.y;
    m.f = (p0.t - source.y) * ky - m.d * p0.x - m.e * p0.y;
    return true;
}

// Where the edge from a to b crosses the row centre yc. Both triangles that share an edge
// order its ends the same way, so they compute the same crossing to the last bit.
inline bool edge_crossing(const Vertex& p, const Vertex& q, double yc, double& x) {
    const Vertex* a = &p;
    const Vertex* b = &q;
    if (a->y > b->y || (a->y == b->y && a->x > b->x)) std::swap(a, b);
    if (!(yc >= a->y && yc < b->y)) return false;
    x = a->x + (yc - a->y) * (b->x - a->x) / (b->y - a->y);
    return true;
}

struct Sampler {
    const uint32_t* data;
    int w, h, stride;
    uint32_t alpha_or; // forces opaque alpha for x8r8g8b8 sources

    inline uint32_t at(int x, int y) const {
        return data[static_cast<ptrdiff_t>(y) * stride + x] | alpha_or;
    }
    // s, t: 16.16 texel-centre coordinates
    inline uint32_t bilinear(int32_t s, int32_t t) const {
        int x = s >> frac_bits, y = t >> frac_bits;
        uint32_t fx = static_cast<uint32_t>(s >> 8) & 0xffu,
                 fy = static_cast<uint32_t>(t >> 8) & 0xffu;
        int x1 = x + 1, y1 = y + 1;
        if (x < 0)
            x = x1 = 0, fx = 0;
        else if (x1 >= w)
            x = x1 = w - 1, fx = 0;
        if (y < 0)
            y = y1 = 0, fy = 0;
        else if (y1 >= h)
            y = y1 = h - 1, fy = 0;
        if ((fx | fy) == 0) return at(x, y);
        const uint32_t top = lerp_pixel(at(x, y), at(x1, y), fx);
        const uint32_t bottom = lerp_pixel(at(x, y1), at(x1, y1), fx);
        return lerp_pixel(top, bottom, fy);
    }
};

} // namespace

RasterStats draw_mesh(const DrawMesh& mesh, const MeshSource& source, Image32& dst,
                      const PixelBox& clip_in) {
    RasterStats stats;
    const Image32& src = *source.image;
    if (src.width <= 0 || src.height <= 0 || !src.data) return stats;
    const PixelBox clip = clip_in.intersect({0, 0, dst.width, dst.height}).intersect(mesh.bounds);
    if (clip.empty()) return stats;
    const Sampler sampler{src.data, src.width, src.height, src.stride,
                          src.opaque ? 0xff000000u : 0u};
    const double sw = src.width, sh = src.height;

    for (const auto& tri : mesh.triangles) {
        const Vertex p0 = widen(mesh.vertices[static_cast<size_t>(tri[0])]);
        const Vertex p1 = widen(mesh.vertices[static_cast<size_t>(tri[1])]);
        const Vertex p2 = widen(mesh.vertices[static_cast<size_t>(tri[2])]);
        // Source culling: a triangle that samples nothing of this image.
        const double smin = (std::min({p0.s, p1.s, p2.s}) - source.x) * source.scale_x;
        const double smax = (std::max({p0.s, p1.s, p2.s}) - source.x) * source.scale_x;
        const double tmin = (std::min({p0.t, p1.t, p2.t}) - source.y) * source.scale_y;
        const double tmax = (std::max({p0.t, p1.t, p2.t}) - source.y) * source.scale_y;
        if (smax <= 0 || tmax <= 0 || smin >= sw || tmin >= sh) continue;
        const double ymin = std::min({p0.y, p1.y, p2.y}), ymax = std::max({p0.y, p1.y, p2.y});
        int row0 = std::max(static_cast<int>(std::ceil(ymin - 0.5)), clip.y0);
        int row1 = std::min(static_cast<int>(std::ceil(ymax - 0.5)), clip.y1);
        if (row0 >= row1) continue;
        const double xmin = std::min({p0.x, p1.x, p2.x}), xmax = std::max({p0.x, p1.x, p2.x});
        if (xmax < clip.x0 || xmin > clip.x1) continue;
        Affine m;
        if (!triangle_affine(p0, p1, p2, source, m)) continue;
        // The undistorted inside of S: a whole-pixel translation needs no filtering.
        const double cs = m.c, ct = m.f;
        const bool translation = std::abs(m.a - 1) < 1e-6 && std::abs(m.e - 1) < 1e-6 &&
                                 std::abs(m.b) < 1e-6 && std::abs(m.d) < 1e-6 &&
                                 std::abs(cs - std::round(cs)) < 1e-4 &&
                                 std::abs(ct - std::round(ct)) < 1e-4;
        bool any = false;
        for (int y = row0; y < row1; ++y) {
            const double yc = y + 0.5;
            double xs[3];
            int n = 0;
            if (edge_crossing(p0, p1, yc, xs[n])) ++n;
            if (edge_crossing(p1, p2, yc, xs[n])) ++n;
            if (n < 2 && edge_crossing(p2, p0, yc, xs[n])) ++n;
            if (n < 2) continue;
            double xl = std::min(xs[0], xs[1]), xr = std::max(xs[0], xs[1]);
            int x0 = std::max(static_cast<int>(std::ceil(xl - 0.5)), clip.x0);
            int x1 = std::min(static_cast<int>(std::ceil(xr - 0.5)), clip.x1);
            if (x0 >= x1) continue;
            uint32_t* row = dst.data + static_cast<ptrdiff_t>(y) * dst.stride;
            if (translation) {
                const int sy = y + static_cast<int>(std::round(ct));
                if (sy < 0 || sy >= src.height) continue;
                const int dx = static_cast<int>(std::round(cs));
                x0 = std::max(x0, -dx);
                x1 = std::min(x1, src.width - dx);
                if (x0 >= x1) continue;
                const uint32_t* in = src.data + static_cast<ptrdiff_t>(sy) * src.stride + dx;
                if (src.opaque) {
                    for (int x = x0; x < x1; ++x) row[x] = in[x] | 0xff000000u;
                } else {
                    for (int x = x0; x < x1; ++x) row[x] = over(in[x], row[x]);
                }
                stats.copied_pixels += x1 - x0;
                stats.pixels += x1 - x0;
                any = true;
                continue;
            }
            // Texel-centre source coordinates of the first pixel, and their step along x.
            const double s0 = m.a * (x0 + 0.5) + m.b * yc + m.c;
            const double t0 = m.d * (x0 + 0.5) + m.e * yc + m.f;
            int32_t s = static_cast<int32_t>(std::lround((s0 - 0.5) * fixed_one));
            int32_t t = static_cast<int32_t>(std::lround((t0 - 0.5) * fixed_one));
            const int32_t ds = static_cast<int32_t>(std::lround(m.a * fixed_one));
            const int32_t dt = static_cast<int32_t>(std::lround(m.d * fixed_one));
            // Content outside the image (half a pixel of slack at its border) is skipped.
            constexpr int32_t lo = -static_cast<int32_t>(fixed_one);
            const int32_t shi = static_cast<int32_t>(sw * fixed_one);
            const int32_t thi = static_cast<int32_t>(sh * fixed_one);
            for (int x = x0; x < x1; ++x, s += ds, t += dt) {
                if (s < lo || t < lo || s >= shi || t >= thi) continue;
                const uint32_t p = sampler.bilinear(s, t);
                row[x] = src.opaque ? p : over(p, row[x]);
                ++stats.pixels;
            }
            any = true;
        }
        if (any) ++stats.triangles;
    }
    return stats;
}

void fill_box(Image32& dst, const PixelBox& box_in, uint32_t argb) {
    const PixelBox box = box_in.intersect({0, 0, dst.width, dst.height});
    if (box.empty()) return;
    for (int y = box.y0; y < box.y1; ++y) {
        uint32_t* row = dst.data + static_cast<ptrdiff_t>(y) * dst.stride;
        std::fill(row + box.x0, row + box.x1, argb);
    }
}

} // namespace bubbles::render
