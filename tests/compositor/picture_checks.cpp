#include "picture_checks.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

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

std::string coordinate_app(const std::string& app_id, const std::string& size, uint32_t marker) {
    return tool("COORDINATE_CLIENT", "coordinate-client") + " " + app_id + " " + size + " " +
           std::to_string(marker);
}

ShownContent compare_with_map(Session& s, const Image& img, const json& b, const json& all,
                              uint32_t marker, int grid, double margin) {
    ShownContent r;
    std::vector<Point> S;
    if (b["shape_table"].is_array()) {
        S = polygon_of(b["shape_table"]);
    } else {
        for (const auto& p : b["shape"])
            S.push_back(pose_apply(b["pose"], p[0].get<double>(), p[1].get<double>()));
    }
    if (S.size() < 3) return r;
    std::vector<std::vector<Point>> others;
    for (const auto& o : all)
        if (o["id"] != b["id"] && o["outline"].is_array())
            others.push_back(polygon_of(o["outline"]));
    const double w = b["content"]["width"].get<double>(), h = b["content"]["height"].get<double>();
    double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
    for (const auto& [x, y] : S) {
        x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
    }
    const uint32_t id = b["id"].get<uint32_t>();
    for (int j = 0; j < grid; ++j) {
        for (int i = 0; i < grid; ++i) {
            const double x = x0 + (x1 - x0) * (i + 0.5) / grid;
            const double y = y0 + (y1 - y0) * (j + 0.5) / grid;
            const int px = static_cast<int>(std::floor(x)), py = static_cast<int>(std::floor(y));
            const double sx = px + 0.5, sy = py + 0.5;
            if (!img.contains(px, py) || !polygon_contains(S, sx, sy) ||
                distance_to_polygon(S, sx, sy) < margin)
                continue;
            bool on_other = false;
            for (const auto& o : others)
                on_other = on_other || polygon_contains(o, sx, sy) ||
                           distance_to_polygon(o, sx, sy) < margin;
            if (on_other) continue;
            const auto mapped = s.map(id, sx, sy);
            if (!mapped || !mapped->is_object() || (*mapped)["region"] != "S") continue;
            ++r.samples;
            const uint32_t c = img.at(px, py);
            const int red = int(c >> 16 & 0xff), green = int(c >> 8 & 0xff), blue = int(c & 0xff);
            if (std::abs(blue - int(marker)) > 6) continue;
            ++r.marked;
            const double cx = red * (w - 1) / 255.0, cy = green * (h - 1) / 255.0;
            const double mx = (*mapped)["x"].get<double>(), my = (*mapped)["y"].get<double>();
            const double off = std::hypot(cx - mx, cy - my);
            if (off >= r.worst) {
                r.worst = off;
                std::ostringstream d;
                d << "table (" << sx << ", " << sy << ") shows content (" << cx << ", " << cy
                  << "), the map says (" << mx << ", " << my << ")";
                r.detail = d.str();
            }
        }
    }
    return r;
}

::testing::AssertionResult shows_content_as_mapped(Session& s, const Image& shot, uint32_t id,
                                                   uint32_t marker, int min_samples,
                                                   double tolerance) {
    const json all = s.list();
    json b;
    for (const auto& e : all)
        if (e["id"] == id) b = e;
    if (b.is_null()) return ::testing::AssertionFailure() << "bubble " << id << " is not listed";
    const ShownContent r = compare_with_map(s, shot, b, all, marker);
    if (r.samples < min_samples)
        return ::testing::AssertionFailure()
               << "only " << r.samples << " points of S could be read";
    if (r.marked < r.samples)
        return ::testing::AssertionFailure()
               << r.samples - r.marked << " of " << r.samples
               << " points of S do not show the content (marker " << marker << ")";
    if (r.worst > tolerance)
        return ::testing::AssertionFailure() << "off by " << r.worst << " content px: " << r.detail;
    return ::testing::AssertionSuccess() << r.samples << " points, worst " << r.worst << " px";
}

::testing::AssertionResult drawn_where_listed(Session& s, const std::string& shot_name, uint32_t id,
                                              uint32_t background) {
    const auto img = s.settled_screenshot(shot_name);
    if (!img) return ::testing::AssertionFailure() << "no screenshot";
    const json all = s.list();
    const json b = list_entry(all, id);
    if (!b.contains("outline") || !b["outline"].is_array())
        return ::testing::AssertionFailure() << "bubble " << id << " has no outline";
    const BubblePicture p = check_bubble_picture(*img, b, all, background);
    if (p.inside_samples < 200)
        return ::testing::AssertionFailure()
               << "only " << p.inside_samples << " points inside the outline are on the table";
    if (p.inside_content < p.inside_samples * 95 / 100)
        return ::testing::AssertionFailure()
               << p.inside_samples - p.inside_content << " of " << p.inside_samples
               << " points inside bubble " << id << "'s outline show the background (" << shot_name
               << ")";
    if (p.outside_samples > 0 && p.outside_background < p.outside_samples * 95 / 100)
        return ::testing::AssertionFailure()
               << p.outside_samples - p.outside_background << " of " << p.outside_samples
               << " points of its rectangle outside the outline are not background (" << shot_name
               << ")";
    return ::testing::AssertionSuccess();
}

::testing::AssertionResult shows_content_as_mapped(Session& s, const std::string& shot_name,
                                                   uint32_t id, uint32_t marker, int min_samples,
                                                   double tolerance) {
    const auto img = s.settled_screenshot(shot_name);
    if (!img) return ::testing::AssertionFailure() << "no screenshot";
    return shows_content_as_mapped(s, *img, id, marker, min_samples, tolerance)
           << " (" << shot_name << ")";
}

::testing::AssertionResult shown_one_to_one(Session& s, uint32_t id, Point origin,
                                            const std::vector<Point>& window_points) {
    for (const auto& [x, y] : window_points) {
        const auto p = s.map_surface(id, x, y);
        if (!p || !p->is_object())
            return ::testing::AssertionFailure()
                   << "window point " << x << "," << y << " shows nowhere";
        const double tx = (*p)["x"], ty = (*p)["y"];
        if (std::abs(tx - (origin.first + x)) > 0.5 || std::abs(ty - (origin.second + y)) > 0.5)
            return ::testing::AssertionFailure()
                   << "window point " << x << "," << y << " shows at " << tx << "," << ty
                   << ", not at " << origin.first + x << "," << origin.second + y;
    }
    return ::testing::AssertionSuccess();
}

} // namespace bubbles::test
