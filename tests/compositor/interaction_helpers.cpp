#include "interaction_helpers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace bubbles::test {

json interaction(Session& s) {
    const CommandResult r = s.run(bubblectl() + " --json interaction status");
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(s.compositor().alive()) << "the compositor died";
    return r.status == 0 ? json::parse(r.out) : json::object();
}

json pointer_state(Session& s, const std::string& who) {
    const json st = interaction(s);
    for (const auto& p : st.value("pointers", json::array()))
        if (p["pointer"] == who) return p;
    return nullptr;
}

std::string mode_of(Session& s, const std::string& who) {
    const json p = pointer_state(s, who);
    return p.is_object() ? p["mode"].get<std::string>() : "none";
}

std::optional<Point> item_point(const json& menu, const std::string& label, double radius) {
    const auto& items = menu["items"];
    for (size_t k = 0; k < items.size(); ++k)
        if (items[k] == label) {
            const double a = menu["up"].get<double>() + double(k) * 2 * M_PI / double(items.size());
            return Point{menu["x"].get<double>() + radius * std::cos(a),
                         menu["y"].get<double>() + radius * std::sin(a)};
        }
    return std::nullopt;
}

std::string at(Point p) {
    std::ostringstream o;
    o << p.first << " " << p.second;
    return o.str();
}

int differing(const Image& a, const Image& b, Point centre, double radius) {
    int n = 0;
    for (int y = int(centre.second - radius); y <= int(centre.second + radius); ++y)
        for (int x = int(centre.first - radius); x <= int(centre.first + radius); ++x) {
            if (!a.contains(x, y) || std::hypot(x - centre.first, y - centre.second) > radius)
                continue;
            if (a.at(x, y) != b.at(x, y)) ++n;
        }
    return n;
}

void start_foot(Table& t) {
    ASSERT_TRUE(t.s.started()) << t.s.compositor().err();
    t.s.spawn("foot");
    const auto b = t.s.wait_bubble("foot", 30);
    ASSERT_TRUE(b) << t.s.compositor().err();
    t.bubble = *b;
    t.id = (*b)["id"].get<uint32_t>();
    const auto m = t.s.map(t.id, t.empty.first, t.empty.second);
    ASSERT_TRUE(m && m->is_null()) << "the empty point is on the bubble";
}

json open_menu(Table& t) {
    EXPECT_EQ(t.s.pointer("move " + at(t.empty) + " press 273 release 273").status, 0);
    json menu;
    EXPECT_TRUE(wait_until(
        [&] {
            const json p = pointer_state(t.s, "mouse");
            if (!p.is_object() || !p.contains("menu") || !p["menu"]["shown"]) return false;
            menu = p["menu"];
            return true;
        },
        10));
    return menu;
}

void choose(Table& t, const json& menu, const std::string& label) {
    const auto p = item_point(menu, label);
    ASSERT_TRUE(p) << label << " is not in " << menu.dump();
    ASSERT_EQ(t.s.pointer("move " + at(*p) + " press 272 release 272").status, 0);
}

json wait_menu_at(Table& t, const std::string& path) {
    json menu;
    const bool there = wait_until(
        [&] {
            const json p = pointer_state(t.s, "mouse");
            if (!p.is_object() || !p.contains("menu") || p["menu"]["path"] != path) return false;
            menu = p["menu"];
            return true;
        },
        10);
    EXPECT_TRUE(there) << "no menu at '" << path << "': " << interaction(t.s).dump();
    return menu;
}

void start_gtk(Table& t) {
    ASSERT_TRUE(t.s.started()) << t.s.compositor().err();
    Process& app = t.s.spawn(tool("GTK_BUTTONS", "gtk-buttons"));
    const auto b = t.s.wait_bubble("gtk-buttons", 30);
    ASSERT_TRUE(b) << t.s.compositor().err();
    ASSERT_TRUE(wait_until([&] { return app.out().find("ready") != std::string::npos; }, 15));
    t.bubble = *b;
    t.id = (*b)["id"].get<uint32_t>();
    const auto m = t.s.map(t.id, t.empty.first, t.empty.second);
    ASSERT_TRUE(m && m->is_null()) << "the empty point is on the bubble";
}

void set_mode(Table& t, const std::string& path, const std::string& mode) {
    json menu = open_menu(t);
    std::string rest = path;
    for (size_t slash; (slash = rest.find('/')) != std::string::npos;) {
        const std::string level = rest.substr(0, slash);
        choose(t, menu, level);
        menu = wait_menu_at(t, level);
        ASSERT_TRUE(menu.is_object());
        rest = rest.substr(slash + 1);
    }
    choose(t, menu, rest);
    ASSERT_TRUE(wait_until([&] { return mode_of(t.s, "mouse") == mode; }, 10))
        << interaction(t.s).dump();
}

void drag(Table& t, const std::vector<Point>& points) {
    std::ostringstream steps;
    steps << "move " << at(points.front()) << " press 272";
    for (size_t i = 1; i < points.size(); ++i) steps << " move " << at(points[i]);
    steps << " release 272";
    ASSERT_EQ(t.s.pointer(steps.str()).status, 0);
}

double changed_share(const Image& a, const Image& b, const json& bubble) {
    const json& box = bubble["bounds"];
    const double r = std::max(box["width"].get<double>(), box["height"].get<double>()) / 2;
    const Point c{box["x"].get<double>() + box["width"].get<double>() / 2,
                  box["y"].get<double>() + box["height"].get<double>() / 2};
    return differing(a, b, c, r) / (M_PI * r * r);
}

Point right_of_shape(const json& bubble) {
    const json& outline = bubble["shape_table"];
    size_t right = 0;
    for (size_t i = 0; i < outline.size(); ++i)
        if (outline[i][0].get<double>() > outline[right][0].get<double>()) right = i;
    return {std::round(outline[right][0].get<double>()) - 2,
            std::round(outline[right][1].get<double>())};
}

std::pair<json, json> foot_and_gtk(Table& t) {
    EXPECT_TRUE(t.s.started()) << t.s.compositor().err();
    t.s.spawn("foot");
    t.s.spawn(tool("GTK_BUTTONS", "gtk-buttons"));
    const auto two = t.s.wait_list(
        [](const json& l) {
            return l.size() == 2 && l[0]["outline"].is_array() && l[1]["outline"].is_array();
        },
        30);
    EXPECT_TRUE(two) << t.s.compositor().err();
    if (!two) return {};
    const bool foot_first = (*two)[0]["app_id"] == "foot";
    return {(*two)[foot_first ? 0 : 1], (*two)[foot_first ? 1 : 0]};
}

Point shape_centre(const json& bubble) {
    double x = 0, y = 0;
    for (const auto& p : bubble["shape_table"]) x += p[0].get<double>(), y += p[1].get<double>();
    const double n = double(bubble["shape_table"].size());
    return {x / n, y / n};
}

double polygon_area(const json& points) {
    double a = 0;
    for (size_t i = 0, n = points.size(); i < n; ++i) {
        const auto &p = points[i], &q = points[(i + 1) % n];
        a += p[0].get<double>() * q[1].get<double>() - q[0].get<double>() * p[1].get<double>();
    }
    return std::abs(a) / 2;
}

} // namespace bubbles::test
