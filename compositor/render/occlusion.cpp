#include "occlusion.hpp"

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
    const MeshVertex& a = mesh.vertices[static_cast<size_t>(bj0 * gw + bi0)];
    const MeshVertex& c = mesh.vertices[static_cast<size_t>(bj1 * gw + bi1)];
    // The pixels the rasteriser's copy writes: centres in [a, c).
    const auto first_centre = [](float v) {
        return static_cast<int>(std::ceil(static_cast<double>(v) - 0.5));
    };
    return {first_centre(a.x), first_centre(a.y), first_centre(c.x), first_centre(c.y)};
}

} // namespace bubbles::render
