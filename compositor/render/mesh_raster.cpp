#include "mesh_raster.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

// Whether the triangle shows the source unscaled and unfiltered: content = P · output + a whole
// number of pixels at each vertex (P as the mesh's copy_map). Gives that offset, less the
// source's place.
bool is_whole_pixel_copy(const Vertex& p0, const Vertex& p1, const Vertex& p2,
                         const MeshSource& source, const std::array<int, 4>& p,
                         std::array<int, 2>& offset) {
    if (source.scale_x != 1 || source.scale_y != 1) return false;
    const auto off = [&](const Vertex& v) {
        return std::array<double, 2>{v.s - source.x - (p[0] * v.x + p[1] * v.y),
                                     v.t - source.y - (p[2] * v.x + p[3] * v.y)};
    };
    const auto o = off(p0);
    const double dx = std::round(o[0]), dy = std::round(o[1]);
    constexpr double eps = whole_pixel_eps;
    if (std::abs(o[0] - dx) > eps || std::abs(o[1] - dy) > eps) return false;
    for (const Vertex* v : {&p1, &p2}) {
        const auto q = off(*v);
        if (std::abs(q[0] - dx) > eps || std::abs(q[1] - dy) > eps) return false;
    }
    offset = {static_cast<int>(dx), static_cast<int>(dy)};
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
    // Where all four taps lie inside the image: no clamping. This is most of the context
    // ring, so it is written for SSE2 where there is SSE2: the four channels of two
    // neighbouring pixels are filtered at once in 16-bit lanes.
    inline uint32_t bilinear_inside(int32_t s, int32_t t) const {
        const uint32_t fx = static_cast<uint32_t>(s >> 8) & 0xffu,
                       fy = static_cast<uint32_t>(t >> 8) & 0xffu;
        const uint32_t* p =
            data + static_cast<ptrdiff_t>(t >> frac_bits) * stride + (s >> frac_bits);
#if defined(__SSE2__)
        const __m128i zero = _mm_setzero_si128();
        const __m128i top =
            _mm_unpacklo_epi8(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p)), zero);
        const __m128i bottom =
            _mm_unpacklo_epi8(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p + stride)), zero);
        const __m128i all256 = _mm_set1_epi16(256);
        const __m128i wy = _mm_set1_epi16(static_cast<short>(fy));
        const __m128i wy1 = _mm_sub_epi16(all256, wy);
        // Products stay below 2^16 because the two weights of a lane add up to 256.
        const __m128i column = _mm_srli_epi16(
            _mm_add_epi16(_mm_mullo_epi16(top, wy1), _mm_mullo_epi16(bottom, wy)), 8);
        const __m128i gx = _mm_set1_epi16(static_cast<short>(fx));
        const __m128i wx = _mm_unpacklo_epi64(_mm_sub_epi16(all256, gx), gx);
        const __m128i weighted = _mm_mullo_epi16(column, wx);
        const __m128i sum = _mm_srli_epi16(_mm_add_epi16(weighted, _mm_srli_si128(weighted, 8)), 8);
        return static_cast<uint32_t>(_mm_cvtsi128_si32(_mm_packus_epi16(sum, sum))) | alpha_or;
#else
        const uint32_t top = lerp_pixel(p[0], p[1], fx);
        const uint32_t bottom = lerp_pixel(p[stride], p[stride + 1], fx);
        return lerp_pixel(top, bottom, fy) | alpha_or;
#endif
    }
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

// A run of pixels shown unchanged: stored when opaque, blended otherwise. Stats count it.
inline void copy_span(uint32_t* row, const uint32_t* in, int x0, int x1, bool opaque,
                      RasterStats& stats) {
    if (opaque) {
        for (int x = x0; x < x1; ++x) row[x] = in[x] | 0xff000000u;
    } else {
        for (int x = x0; x < x1; ++x) row[x] = over(in[x], row[x]);
    }
    stats.copied_pixels += x1 - x0;
    stats.pixels += x1 - x0;
}

// The undistorted cells' copy: output pixel (x, y) shows source texel P · (x, y) + q. With
// P the identity (a normal output) a row is one run of the source row; turned or mirrored,
// the source is walked backwards or down a column.
class PixelCopy {
public:
    PixelCopy(const std::array<int, 4>& p, const std::array<int, 2>& offset, int sx0, int sy0)
        : p_(p) {
        // Pixel centres: content = P · (x + ½, y + ½) + offset, texel = content − ½ − source
        // corner; P · (½, ½) − ½ is 0 or −1 in each row, since each row of P is one ±1.
        q_[0] = offset[0] - sx0 + (p[0] + p[1] - 1) / 2;
        q_[1] = offset[1] - sy0 + (p[2] + p[3] - 1) / 2;
    }
    // The output pixels whose texel lies inside the source.
    PixelBox output_of_source(const Image32& src) const {
        const auto output = [&](int sx, int sy) { // P is a signed permutation: P⁻¹ = Pᵀ
            const int u = sx - q_[0], v = sy - q_[1];
            return std::array<int, 2>{p_[0] * u + p_[2] * v, p_[1] * u + p_[3] * v};
        };
        const auto a = output(0, 0), b = output(src.width - 1, src.height - 1);
        return {std::min(a[0], b[0]), std::min(a[1], b[1]), std::max(a[0], b[0]) + 1,
                std::max(a[1], b[1]) + 1};
    }
    void row(Image32& dst, const Image32& src, int y, int x0, int x1, RasterStats& stats) const {
        uint32_t* out = dst.data + static_cast<ptrdiff_t>(y) * dst.stride;
        const int sx = p_[0] * x0 + p_[1] * y + q_[0], sy = p_[2] * x0 + p_[3] * y + q_[1];
        const uint32_t* in = src.data + static_cast<ptrdiff_t>(sy) * src.stride + sx;
        const ptrdiff_t step = p_[0] + static_cast<ptrdiff_t>(p_[2]) * src.stride;
        if (step == 1) {
            copy_span(out, in - x0, x0, x1, src.opaque, stats);
            return;
        }
        if (step == -1 && src.opaque) { // a mirror: a fixed step the compiler vectorises
            const int n = x1 - x0;
            for (int k = 0; k < n; ++k) out[x0 + k] = in[-k] | 0xff000000u;
            stats.copied_pixels += n;
            stats.pixels += n;
            return;
        }
        if (src.opaque) {
            for (int x = x0; x < x1; ++x, in += step) out[x] = *in | 0xff000000u;
        } else {
            for (int x = x0; x < x1; ++x, in += step) out[x] = over(*in, out[x]);
        }
        stats.copied_pixels += x1 - x0;
        stats.pixels += x1 - x0;
    }

private:
    std::array<int, 4> p_;
    std::array<int, 2> q_{};
};

struct SpanLimits {
    int32_t lo, shi, thi;    // the image with half a pixel of slack, 16.16
    uint32_t s_safe, t_safe; // where all four bilinear taps are inside it
    bool has_inside;         // there is such a place
};

// One row of a filtered triangle; returns the pixels written. Opaque content is stored,
// translucent content blended, decided once per row rather than per pixel.
template <bool Opaque>
long filter_span(const Sampler& sampler, const SpanLimits& l, uint32_t* row, int x0, int x1,
                 int32_t si, int32_t ti, int32_t ds, int32_t dt) {
    long written = 0;
    for (int x = x0; x < x1; ++x, si += ds, ti += dt) {
        uint32_t p;
        if (l.has_inside && static_cast<uint32_t>(si) <= l.s_safe &&
            static_cast<uint32_t>(ti) <= l.t_safe) {
            p = sampler.bilinear_inside(si, ti);
        } else {
            if (si < l.lo || ti < l.lo || si >= l.shi || ti >= l.thi) continue;
            p = sampler.bilinear(si, ti);
        }
        row[x] = Opaque ? p : over(p, row[x]);
        ++written;
    }
    return written;
}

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

    // Grid cells that are a whole-pixel translation of the content (the inside of S) are
    // copied as rectangles, a run of neighbouring cells at a time; only the other cells go
    // through the triangle rasteriser. Most of S is copied with no per-triangle work.
    const int gw = mesh.grid_w, gh = mesh.grid_h;
    const int cells_w = gw - 1;
    // Cells can be copied when the source sits at a whole-pixel place of the content frame
    // and is not scaled; the mesh knows which cells are undistorted.
    const int sx0 = static_cast<int>(std::lround(source.x)),
              sy0 = static_cast<int>(std::lround(source.y));
    const bool grid =
        gw >= 2 && gh >= 2 && mesh.undistorted.size() == static_cast<size_t>(cells_w * (gh - 1)) &&
        mesh.triangles.size() == 2 * mesh.undistorted.size() && source.scale_x == 1 &&
        source.scale_y == 1 && std::abs(source.x - sx0) < 1e-9 && std::abs(source.y - sy0) < 1e-9;
    if (grid) {
        for (int j = 0; j + 1 < gh; ++j) {
            const size_t row_cells = static_cast<size_t>(j * cells_w);
            for (int i = 0; i < cells_w;) {
                if (!mesh.undistorted[row_cells + static_cast<size_t>(i)]) {
                    ++i;
                    continue;
                }
                const auto offset = mesh.cell_offset[row_cells + static_cast<size_t>(i)];
                // The run of cells i..k-1 with the same offset.
                int k = i + 1;
                while (k < cells_w && mesh.undistorted[row_cells + static_cast<size_t>(k)] &&
                       mesh.cell_offset[row_cells + static_cast<size_t>(k)] == offset)
                    ++k;
                const PixelCopy copy(mesh.copy_map, offset, sx0, sy0);
                const PixelBox run = mesh.cell_pixels(i, j, k, j + 1)
                                         .intersect(clip)
                                         .intersect(copy.output_of_source(src));
                for (int y = run.y0; y < run.y1 && run.x0 < run.x1; ++y)
                    copy.row(dst, src, y, run.x0, run.x1, stats);
                stats.triangles += 2 * (k - i);
                i = k;
            }
        }
    }

    for (size_t index = 0; index < mesh.triangles.size(); ++index) {
        if (grid && mesh.undistorted[index / 2]) continue;
        const auto& tri = mesh.triangles[index];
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
        // The undistorted inside of S: a whole-pixel copy needs no filtering. It is recognised
        // on the vertices (each moved by the same whole number of pixels, up to the rounding
        // of float vertices), not on the affine map, whose coefficients carry that rounding
        // divided by the triangle's size.
        std::array<int, 2> whole_offset{};
        const bool translation =
            is_whole_pixel_copy(p0, p1, p2, source, mesh.copy_map, whole_offset);
        const PixelCopy copy(mesh.copy_map, whole_offset, 0, 0);
        const PixelBox copy_box = translation ? copy.output_of_source(src) : PixelBox{};
        // Vertices from top to bottom (ties by x). An edge's crossing with a row is computed
        // from its upper end with its own slope, so the two triangles that share an edge
        // compute the same crossing to the last bit: no seam, no pixel drawn twice.
        const Vertex* v[3] = {&p0, &p1, &p2};
        const auto above = [](const Vertex* a, const Vertex* b) {
            return a->y < b->y || (a->y == b->y && a->x < b->x);
        };
        if (above(v[1], v[0])) std::swap(v[0], v[1]);
        if (above(v[2], v[1])) std::swap(v[1], v[2]);
        if (above(v[1], v[0])) std::swap(v[0], v[1]);
        const auto slope = [](const Vertex* a, const Vertex* b) {
            return b->y > a->y ? (b->x - a->x) / (b->y - a->y) : 0.0;
        };
        const double slope02 = slope(v[0], v[2]), slope01 = slope(v[0], v[1]),
                     slope12 = slope(v[1], v[2]);
        const int32_t ds = static_cast<int32_t>(std::lrint(m.a * fixed_one));
        const int32_t dt = static_cast<int32_t>(std::lrint(m.d * fixed_one));
        // Content outside the image (half a pixel of slack at its border) is skipped; the
        // four taps of the fast sampler must lie inside it.
        constexpr int32_t lo = -static_cast<int32_t>(fixed_one);
        const int32_t shi = static_cast<int32_t>(sw * fixed_one);
        const int32_t thi = static_cast<int32_t>(sh * fixed_one);
        // An image one pixel wide or high has no place where all four taps are inside it
        // (the limit would wrap round to everywhere, and the fast sampler read past it).
        const bool has_inside = src.width > 1 && src.height > 1;
        const uint32_t s_safe =
            has_inside ? static_cast<uint32_t>((src.width - 1) * (1 << frac_bits) - 1) : 0;
        const uint32_t t_safe =
            has_inside ? static_cast<uint32_t>((src.height - 1) * (1 << frac_bits) - 1) : 0;
        bool any = false;
        for (int y = row0; y < row1; ++y) {
            const double yc = y + 0.5;
            if (yc < v[0]->y || yc >= v[2]->y) continue;
            const double x_long = v[0]->x + (yc - v[0]->y) * slope02;
            const double x_short = yc < v[1]->y ? v[0]->x + (yc - v[0]->y) * slope01
                                                : v[1]->x + (yc - v[1]->y) * slope12;
            const double xl = std::min(x_long, x_short), xr = std::max(x_long, x_short);
            int x0 = std::max(static_cast<int>(std::ceil(xl - 0.5)), clip.x0);
            int x1 = std::min(static_cast<int>(std::ceil(xr - 0.5)), clip.x1);
            if (x0 >= x1) continue;
            uint32_t* row = dst.data + static_cast<ptrdiff_t>(y) * dst.stride;
            if (translation) {
                if (y < copy_box.y0 || y >= copy_box.y1) continue;
                x0 = std::max(x0, copy_box.x0);
                x1 = std::min(x1, copy_box.x1);
                if (x0 >= x1) continue;
                copy.row(dst, src, y, x0, x1, stats);
                any = true;
                continue;
            }
            // Texel-centre source coordinates of the first pixel; they step by (ds, dt).
            int32_t si = static_cast<int32_t>(
                std::lrint((m.a * (x0 + 0.5) + m.b * yc + m.c - 0.5) * fixed_one));
            int32_t ti = static_cast<int32_t>(
                std::lrint((m.d * (x0 + 0.5) + m.e * yc + m.f - 0.5) * fixed_one));
            const SpanLimits limits{lo, shi, thi, s_safe, t_safe, has_inside};
            stats.pixels += src.opaque
                                ? filter_span<true>(sampler, limits, row, x0, x1, si, ti, ds, dt)
                                : filter_span<false>(sampler, limits, row, x0, x1, si, ti, ds, dt);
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
