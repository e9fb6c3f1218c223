// What the interaction tests share: the pointers' states from bubblectl, the pie menu
// driven by the mouse (a virtual pointer), drags, and pictures compared around a point.
#pragma once

#include "harness.hpp"

#include <optional>
#include <string>
#include <vector>

namespace bubbles::test {

json interaction(Session& s);
// The status of the pointer called `who` ("mouse", "laser-1"), or null.
json pointer_state(Session& s, const std::string& who);
std::string mode_of(Session& s, const std::string& who);
// Where the menu's item `label` is: `radius` out along its sector's middle.
std::optional<Point> item_point(const json& menu, const std::string& label, double radius = 100);
// "X Y", for pointer-script steps.
std::string at(Point p);
// How many pixels within `radius` of `centre` differ between two pictures.
int differing(const Image& a, const Image& b, Point centre, double radius);

struct Table {
    explicit Table(const std::string& config = "layout off\nedge-scroll off\n")
        : s(config) {}
    Session s;
    uint32_t id = 0;
    json bubble;
    const Point empty{400, 700}; // off the bubble, nearest the bottom edge
};

// A foot bubble, or a gtk-buttons one (content with detail everywhere, so that what a mode
// does shows), with t.empty off it.
void start_foot(Table& t);
void start_gtk(Table& t);
// A right click at empty table: the menu opens, drawn, to be pointed at.
json open_menu(Table& t);
void choose(Table& t, const json& menu, const std::string& label);
// The mouse's open menu once it shows the level at `path` ("" the top, "Transform"); null
// (and a failure) when it never does.
json wait_menu_at(Table& t, const std::string& path);
// The mode by its menu path ("Transform/Rotate", "Clone").
void set_mode(Table& t, const std::string& path, const std::string& mode);
// A drag through the points, pressed from the first to the last.
void drag(Table& t, const std::vector<Point>& points);
// How much of the bubble's box looks different (a share of its pixels).
double changed_share(const Image& a, const Image& b, const json& bubble);
// Just inside the rightmost point of the bubble's S on the table, in whole pixels (the
// virtual pointer carries whole table pixels): where a freeform drag takes the outline.
Point right_of_shape(const json& bubble);
// Two bubbles, foot and gtk-buttons, as the compositor lists them (nulls, and a failure,
// when they do not come).
std::pair<json, json> foot_and_gtk(Table& t);
// The mean of the bubble's S on the table.
Point shape_centre(const json& bubble);
// The area of a polygon given as [[x, y], ...].
double polygon_area(const json& points);

} // namespace bubbles::test
