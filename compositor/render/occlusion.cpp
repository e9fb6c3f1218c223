#include "occlusion.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace bubbles::render {

PixelBox solid_box(const DrawMesh& mesh) {
    const int gw = mesh.grid_w, gh = mesh.grid_h;
    const int cw = gw - 1, ch = gh - 1;
    if (gw < 2 || gh < 2 || mesh.undistorted.size() != static_cast<size_t>(cw * ch)) return {};
    // The inside of S is shifted as one: the offset of the first undistorted cell.
    size_t first = 0;
    while (first < mesh.undistorted.size() && !mesh.undistorted[first]) ++first;
    if (first == mesh.undistorted.size()) return {};
    const auto ref = mesh.cell_offset[first];
    // Largest rectangle of such cells: for each row the height of good cells ending there,
    // then the largest rectangle under that histogram (a stack of rising heights). All cells
    // are the same size, so their count is their area.
    std::vector<int> height(static_cast<size_t>(cw), 0);
    long best = 0;
    int bi0 = 0, bi1 = 0, bj0 = 0, bj1 = 0;
    std::vector<int> stack;
    for (int j = 0; j < ch; ++j) {
        for (int i = 0; i < cw; ++i) {
            const size_t cell = static_cast<size_t>(j * cw + i);
            const bool good = mesh.undistorted[cell] && mesh.cell_offset[cell] == ref;
            height[static_cast<size_t>(i)] = good ? height[static_cast<size_t>(i)] + 1 : 0;
        }
        stack.clear();
        for (int i = 0; i <= cw; ++i) {
            const int h = i < cw ? height[static_cast<size_t>(i)] : 0;
            while (!stack.empty() && height[static_cast<size_t>(stack.back())] >= h) {
                const int top = height[static_cast<size_t>(stack.back())];
                stack.pop_back();
                const int left = stack.empty() ? 0 : stack.back() + 1;
                const long area = static_cast<long>(top) * (i - left);
                if (top > 0 && area > best) {
                    best = area;
                    bi0 = left;
                    bi1 = i;
                    bj0 = j - top + 1;
                    bj1 = j + 1;
                }
            }
            stack.push_back(i);
        }
    }
    if (best == 0) return {};
    return mesh.cell_pixels(bi0, bj0, bi1, bj1);
}

PixelBox inscribed_box(const DrawMesh& mesh, const PixelBox& view) {
    const int gw = mesh.grid_w, gh = mesh.grid_h;
    const PixelBox seen = mesh.bounds.intersect(view);
    if (gw < 2 || gh < 2 || mesh.vertices.size() != static_cast<size_t>(gw * gh) || seen.empty())
        return {};
    // ∂C₂ in output pixels: the grid's border, around.
    std::vector<std::array<double, 2>> outline;
    const auto add = [&](int i, int j) {
        const MeshVertex& v = mesh.vertices[static_cast<size_t>(j * gw + i)];
        outline.push_back({static_cast<double>(v.x), static_cast<double>(v.y)});
    };
    for (int i = 0; i < gw; ++i) add(i, 0);
    for (int j = 1; j < gh; ++j) add(gw - 1, j);
    for (int i = gw - 2; i >= 0; --i) add(i, gh - 1);
    for (int j = gh - 2; j > 0; --j) add(0, j);
    // Per pixel row, the longest run of the outline's inside at the row's centre.
    const int y0 = seen.y0, y1 = seen.y1, rows = y1 - y0;
    std::vector<double> left(static_cast<size_t>(rows), 0), right(static_cast<size_t>(rows), -1);
    std::vector<double> xs;
    for (int r = 0; r < rows; ++r) {
        const double yc = y0 + r + 0.5;
        xs.clear();
        for (size_t k = 0, prev = outline.size() - 1; k < outline.size(); prev = k++) {
            const auto& a = outline[prev];
            const auto& b = outline[k];
            if ((a[1] > yc) != (b[1] > yc))
                xs.push_back(a[0] + (yc - a[1]) * (b[0] - a[0]) / (b[1] - a[1]));
        }
        std::sort(xs.begin(), xs.end());
        for (size_t k = 0; k + 1 < xs.size(); k += 2) {
            // The run as far as the view goes (a pixel beyond it, for the margin below).
            const double l = std::max(xs[k], seen.x0 - 1.0),
                         rgt = std::min(xs[k + 1], seen.x1 + 1.0);
            if (rgt - l > right[static_cast<size_t>(r)] - left[static_cast<size_t>(r)]) {
                left[static_cast<size_t>(r)] = l;
                right[static_cast<size_t>(r)] = rgt;
            }
        }
    }
    // The largest rectangle under those runs, rows [a, b], a pixel inside the outline on
    // each side.
    long best = 0;
    PixelBox box;
    for (int a = 0; a < rows; ++a) {
        double l = -INFINITY, rgt = INFINITY;
        for (int b = a; b < rows; ++b) {
            l = std::max(l, left[static_cast<size_t>(b)]);
            rgt = std::min(rgt, right[static_cast<size_t>(b)]);
            const int x0 = static_cast<int>(std::ceil(l + 1.0)),
                      x1 = static_cast<int>(std::floor(rgt - 1.0));
            if (x1 <= x0) break;
            const long area = static_cast<long>(x1 - x0) * (b - a - 1);
            if (b - a >= 2 && area > best) {
                best = area;
                box = {x0, y0 + a + 1, x1, y0 + b};
            }
        }
    }
    return box;
}

} // namespace bubbles::render
