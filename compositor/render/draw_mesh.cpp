#include "draw_mesh.hpp"

#include <algorithm>
#include <cmath>

namespace bubbles::render {

PixelBox PixelBox::intersect(const PixelBox& o) const {
    return {std::max(x0, o.x0), std::max(y0, o.y0), std::min(x1, o.x1), std::min(y1, o.y1)};
}

PixelBox PixelBox::unite(const PixelBox& o) const {
    if (empty()) return o;
    if (o.empty()) return *this;
    return {std::min(x0, o.x0), std::min(y0, o.y0), std::max(x1, o.x1), std::max(y1, o.y1)};
}

namespace {

struct BoundsAccumulator {
    double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
    void add(const warp::Vec2& p) {
        x0 = std::min(x0, p.x());
        y0 = std::min(y0, p.y());
        x1 = std::max(x1, p.x());
        y1 = std::max(y1, p.y());
    }
    PixelBox pixels() const {
        if (!(x1 >= x0)) return {};
        return {static_cast<int>(std::floor(x0)), static_cast<int>(std::floor(y0)),
                static_cast<int>(std::ceil(x1)) + 1, static_cast<int>(std::ceil(y1)) + 1};
    }
};

} // namespace

void DrawMesh::build(const warp::WarpMesh& mesh, const warp::Affine& local_to_output,
                     const warp::Vec2& texture_offset) {
    const int W = mesh.width(), H = mesh.height();
    vertices.resize(static_cast<size_t>(W) * H);
    BoundsAccumulator acc;
    for (int j = 0; j < H; ++j) {
        for (int i = 0; i < W; ++i) {
            const warp::Vec2 out = local_to_output.apply(mesh.warped(i, j));
            const warp::Vec2 content = mesh.content(i, j) - texture_offset;
            acc.add(out);
            vertices[static_cast<size_t>(j) * W + i] = {
                static_cast<float>(out.x()), static_cast<float>(out.y()),
                static_cast<float>(content.x()), static_cast<float>(content.y())};
        }
    }
    if (triangles.size() != mesh.triangles().size() || grid_w != W || grid_h != H)
        triangles = mesh.triangles();
    grid_w = W;
    grid_h = H;
    bounds = acc.pixels();
    copy_map = whole_pixel_map(local_to_output);
    classify_cells();
}

PixelBox DrawMesh::cell_pixels(int i0, int j0, int i1, int j1) const {
    const MeshVertex& a = vertices[static_cast<size_t>(j0 * grid_w + i0)];
    const MeshVertex& c = vertices[static_cast<size_t>(j1 * grid_w + i1)];
    const auto first_centre = [](float v) {
        return static_cast<int>(std::ceil(static_cast<double>(v) - 0.5));
    };
    return {first_centre(std::min(a.x, c.x)), first_centre(std::min(a.y, c.y)),
            first_centre(std::max(a.x, c.x)), first_centre(std::max(a.y, c.y))};
}

std::array<int, 4> DrawMesh::whole_pixel_map(const warp::Affine& local_to_output) {
    // A quarter turn, a half turn or a mirror, unscaled: its matrix holds only 0 and ±1, and
    // its inverse (content from output) is its transpose.
    const Eigen::Matrix2d& l = local_to_output.linear;
    std::array<int, 4> p{};
    for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 2; ++c) {
            const double v = l(c, r);
            const double whole = std::round(v);
            if (std::abs(v - whole) > 1e-9 || std::abs(whole) > 1) return {1, 0, 0, 1};
            p[static_cast<size_t>(r * 2 + c)] = static_cast<int>(whole);
        }
    if (std::abs(p[0] * p[3] - p[1] * p[2]) != 1) return {1, 0, 0, 1};
    return p;
}

void DrawMesh::classify_cells() {
    const int cells = std::max(0, grid_w - 1) * std::max(0, grid_h - 1);
    undistorted.assign(static_cast<size_t>(cells), 0);
    cell_offset.assign(static_cast<size_t>(cells), {0, 0});
    const auto offset = [&](int i, int j) {
        const MeshVertex& v = vertices[static_cast<size_t>(j * grid_w + i)];
        const double x = static_cast<double>(v.x), y = static_cast<double>(v.y);
        return warp::Vec2(static_cast<double>(v.s) - (copy_map[0] * x + copy_map[1] * y),
                          static_cast<double>(v.t) - (copy_map[2] * x + copy_map[3] * y));
    };
    for (int j = 0; j + 1 < grid_h; ++j) {
        for (int i = 0; i + 1 < grid_w; ++i) {
            const warp::Vec2 o = offset(i, j);
            const warp::Vec2 r(std::round(o.x()), std::round(o.y()));
            if ((o - r).cwiseAbs().maxCoeff() > whole_pixel_eps) continue;
            if ((offset(i + 1, j) - r).cwiseAbs().maxCoeff() > whole_pixel_eps ||
                (offset(i, j + 1) - r).cwiseAbs().maxCoeff() > whole_pixel_eps ||
                (offset(i + 1, j + 1) - r).cwiseAbs().maxCoeff() > whole_pixel_eps)
                continue;
            const size_t cell = static_cast<size_t>(j * (grid_w - 1) + i);
            undistorted[cell] = 1;
            cell_offset[cell] = {static_cast<int>(r.x()), static_cast<int>(r.y())};
        }
    }
}

PixelBox damage_through_warp(const warp::WarpMesh& mesh, const warp::Affine& local_to_output,
                             const warp::Rect& content_damage) {
    const int W = mesh.width(), H = mesh.height();
    if (W < 2 || H < 2) return {};
    const warp::Rect& R = mesh.rect();
    const double cw = R.width() / (W - 1), ch = R.height() / (H - 1);
    const auto cell = [](double v, double size, int cells) {
        return std::clamp(static_cast<int>(std::floor(v / size)), 0, cells - 1);
    };
    const int i0 = cell(content_damage.x0 - R.x0, cw, W - 1);
    const int i1 = cell(content_damage.x1 - R.x0, cw, W - 1);
    const int j0 = cell(content_damage.y0 - R.y0, ch, H - 1);
    const int j1 = cell(content_damage.y1 - R.y0, ch, H - 1);
    BoundsAccumulator acc;
    for (int j = j0; j <= j1 + 1; ++j)
        for (int i = i0; i <= i1 + 1; ++i) acc.add(local_to_output.apply(mesh.warped(i, j)));
    return acc.pixels();
}

} // namespace bubbles::render
