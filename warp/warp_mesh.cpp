#include "warp_mesh.hpp"

#include <cmath>

namespace bubbles::warp {

std::vector<Triangle> grid_triangles(int W, int H) {
    std::vector<Triangle> t;
    t.reserve(static_cast<size_t>(std::max(0, W - 1) * std::max(0, H - 1) * 2));
    for (int j = 0; j + 1 < H; ++j) {
        for (int i = 0; i + 1 < W; ++i) {
            const int a = j * W + i, b = a + 1, c = a + W + 1, d = a + W;
            t.push_back({a, b, c});
            t.push_back({a, c, d});
        }
    }
    return t;
}

double fold_threshold(int W, int H, const Rect& R) {
    return 1e-9 * R.width() / (W - 1) * R.height() / (H - 1);
}

int folded_grid_triangles(int W, int H, const Rect& R, const std::vector<Vec2>& warped) {
    if (W < 2 || H < 2 || warped.size() != static_cast<size_t>(W) * H) return 0;
    const double fold = fold_threshold(W, H, R);
    const auto folded = [&](int a, int b, int c) {
        return cross(warped[b] - warped[a], warped[c] - warped[a]) < -fold;
    };
    int n = 0;
    for (int j = 0; j + 1 < H; ++j)
        for (int i = 0; i + 1 < W; ++i) {
            // The same split as grid_triangles.
            const int a = j * W + i, b = a + 1, c = a + W + 1, d = a + W;
            n += folded(a, b, c);
            n += folded(a, c, d);
        }
    return n;
}

WarpMesh::WarpMesh(int W, int H, const Rect& R, std::vector<Vec2> warped)
    : W_(W)
    , H_(H)
    , R_(R)
    , warped_(std::move(warped))
    , triangles_(grid_triangles(W, H)) {}

Vec2 WarpMesh::content(int i, int j) const {
    return {R_.x0 + R_.width() * i / (W_ - 1), R_.y0 + R_.height() * j / (H_ - 1)};
}

std::vector<Vec2> WarpMesh::content_points() const {
    std::vector<Vec2> pts;
    pts.reserve(warped_.size());
    for (int j = 0; j < H_; ++j)
        for (int i = 0; i < W_; ++i) pts.push_back(content(i, j));
    return pts;
}

Polygon WarpMesh::outline() const {
    Polygon out;
    if (W_ < 2 || H_ < 2) return out;
    for (int i = 0; i < W_ - 1; ++i) out.push_back(warped(i, 0));
    for (int j = 0; j < H_ - 1; ++j) out.push_back(warped(W_ - 1, j));
    for (int i = W_ - 1; i > 0; --i) out.push_back(warped(i, H_ - 1));
    for (int j = H_ - 1; j > 0; --j) out.push_back(warped(0, j));
    return out;
}

int WarpMesh::flipped_triangles() const {
    return folded_grid_triangles(W_, H_, R_, warped_);
}

std::optional<Vec2> WarpMesh::forward(const Vec2& xy) const {
    if (!is_finite(xy) || !R_.contains(xy) || W_ < 2 || H_ < 2) return std::nullopt;
    const double fx = (xy.x() - R_.x0) / R_.width() * (W_ - 1);
    const double fy = (xy.y() - R_.y0) / R_.height() * (H_ - 1);
    const int i = std::clamp(static_cast<int>(fx), 0, W_ - 2);
    const int j = std::clamp(static_cast<int>(fy), 0, H_ - 2);
    const double tx = fx - i, ty = fy - j;
    const Vec2& a = warped(i, j);
    const Vec2& b = warped(i + 1, j);
    const Vec2& c = warped(i + 1, j + 1);
    const Vec2& d = warped(i, j + 1);
    // The same split as grid_triangles: (a, b, c) below the diagonal, (a, c, d) above.
    if (tx >= ty) return a + tx * (b - a) + ty * (c - b);
    return a + ty * (d - a) + tx * (c - d);
}

InverseLookup::InverseLookup(const WarpMesh& mesh)
    : mesh_(&mesh) {
    const auto& w = mesh.warped();
    if (w.empty()) return;
    const auto& tris = mesh.triangles();
    std::vector<Rect> boxes(tris.size());
    for (size_t k = 0; k < tris.size(); ++k)
        boxes[k] = bounding_box({w[tris[k][0]], w[tris[k][1]], w[tris[k][2]]});
    // About two triangles to a bucket.
    const int side = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(tris.size()) / 2)));
    triangles_ = BucketGrid(bounding_box(w), side, side, boxes);
}

std::optional<Vec2> InverseLookup::content_at(const Vec2& uv) const {
    const auto& w = mesh_->warped();
    const auto& tris = mesh_->triangles();
    const int W = mesh_->width();
    std::optional<Vec2> best;
    double best_margin = -1e-9;
    for (const int k : triangles_.at(uv)) {
        const Triangle& t = tris[static_cast<size_t>(k)];
        const Vec2 &p0 = w[t[0]], &p1 = w[t[1]], &p2 = w[t[2]];
        const double area = cross(p1 - p0, p2 - p0);
        if (std::abs(area) < 1e-12) continue; // squeezed to nothing: draws nothing
        const double l1 = cross(uv - p0, p2 - p0) / area;
        const double l2 = cross(p1 - p0, uv - p0) / area;
        const double l0 = 1 - l1 - l2;
        const double margin = std::min({l0, l1, l2});
        if (margin < best_margin) continue;
        // Several triangles can touch a point on a shared edge; take the one it is deepest in.
        best_margin = margin;
        auto content = [&](int v) { return mesh_->content(v % W, v / W); };
        best = l0 * content(t[0]) + l1 * content(t[1]) + l2 * content(t[2]);
    }
    return best;
}

} // namespace bubbles::warp
