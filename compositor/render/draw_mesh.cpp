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

void DrawMesh::build(const warp::WarpMesh& mesh, const warp::Similarity& local_to_output) {
    const int W = mesh.width(), H = mesh.height();
    vertices.resize(static_cast<size_t>(W) * H);
    BoundsAccumulator acc;
    for (int j = 0; j < H; ++j) {
        for (int i = 0; i < W; ++i) {
            const warp::Vec2 out = local_to_output.apply(mesh.warped(i, j));
            const warp::Vec2 content = mesh.content(i, j);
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
}

PixelBox damage_through_warp(const warp::WarpMesh& mesh, const warp::Similarity& local_to_output,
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
