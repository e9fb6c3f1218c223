#include "picture_checks.hpp"

#include <map>

namespace bubbles::test {

BubblePicture check_bubble_picture(const Image& img, const json& b, const json& all,
                                   uint32_t background, int step, double margin) {
    BubblePicture r;
    const auto outline = polygon_of(b["outline"]);
    std::vector<Point> S;
    for (const auto& p : b["shape"])
        S.push_back(pose_apply(b["pose"], p[0].get<double>(), p[1].get<double>()));
    std::vector<std::vector<Point>> others;
    for (const auto& o : all)
        if (o["id"] != b["id"] && o["outline"].is_array())
            others.push_back(polygon_of(o["outline"]));
    const double w = b["content"]["width"].get<double>(), h = b["content"]["height"].get<double>();
    const Point corners[4] = {pose_apply(b["pose"], 1, 1), pose_apply(b["pose"], w - 1, 1),
                              pose_apply(b["pose"], w - 1, h - 1), pose_apply(b["pose"], 1, h - 1)};
    for (const auto& [x, y] : corners)
        if (!polygon_contains(outline, x, y)) ++r.corners_outside;

    std::map<uint32_t, int> focus_colours;
    std::vector<uint32_t> focus_pixels;
    for (double cy = 0; cy < h; cy += step) {
        for (double cx = 0; cx < w; cx += step) {
            const auto [x, y] = pose_apply(b["pose"], cx + 0.5, cy + 0.5);
            const int px = static_cast<int>(x), py = static_cast<int>(y);
            if (!img.contains(px, py)) continue;
            const double sx = px + 0.5, sy = py + 0.5;
            bool on_other = false;
            for (const auto& o : others)
                on_other = on_other || polygon_contains(o, sx, sy) ||
                           distance_to_polygon(o, sx, sy) < margin;
            if (on_other || distance_to_polygon(outline, sx, sy) < margin) continue;
            const uint32_t c = img.at(px, py);
            if (polygon_contains(outline, sx, sy)) {
                ++r.inside_samples;
                if (c != background) ++r.inside_content;
                if (polygon_contains(S, sx, sy)) {
                    ++focus_colours[c];
                    focus_pixels.push_back(c);
                }
            } else {
                ++r.outside_samples;
                if (c == background) ++r.outside_background;
            }
        }
    }
    uint32_t common = 0;
    int most = -1;
    for (const auto& [c, n] : focus_colours)
        if (n > most) most = n, common = c;
    r.focus_samples = static_cast<int>(focus_pixels.size());
    for (uint32_t c : focus_pixels)
        if (c != common) ++r.focus_detail;
    return r;
}

} // namespace bubbles::test
