// What a screenshot must show of a bubble: background outside its outline, content inside,
// and detail (text) inside the focus shape. Shared by the tests of every client.
#pragma once

#include "harness.hpp"

#include <gtest/gtest.h>

namespace bubbles::test {

struct BubblePicture {
    int outside_samples = 0, outside_background = 0;
    int inside_samples = 0, inside_content = 0;
    int focus_samples = 0, focus_detail = 0; // pixels in S that differ from S's commonest colour
    int corners_outside = 0;                 // of R's four posed corners, those off the outline
};

// Samples the posed content rectangle of bubble b every step pixels. Points within margin
// of the outline are skipped (the outline is antialiased by the warp's sampling), and so
// are points on other bubbles.
BubblePicture check_bubble_picture(const Image& img, const json& bubble, const json& all_bubbles,
                                   uint32_t background, int step = 3, double margin = 2.5);

// A check for EXPECT_TRUE: bubble `id` is drawn where the list says it is, on a screenshot
// taken now (and settled): its window's pixels inside its outline, the background outside it.
::testing::AssertionResult drawn_where_listed(Session& s, const std::string& shot_name, uint32_t id,
                                              uint32_t background = 0x202830);

// A check for EXPECT_TRUE: bubble `id` shows its window unwarped, one to one, with the
// window's origin at table point `origin`: each of the window points lands where it must.
::testing::AssertionResult shown_one_to_one(Session& s, uint32_t id, Point origin,
                                            const std::vector<Point>& window_points);

// What a bubble of tests/clients/coordinate_client.c shows, against where the compositor says
// each table point lands in its content (`bubblectl map`). Table points on a grid over S (away
// from its outline and from other bubbles) are read from the screenshot; the content point
// their colour encodes is compared with the mapped one. A bubble that draws nothing, draws
// another window, or draws the content moved, turned or scaled otherwise than its state says
// fails this, whatever the state says.
// The command that starts tests/clients/coordinate_client.c with the app_id, size and marker.
std::string coordinate_app(const std::string& app_id, const std::string& size = "600x400",
                           uint32_t marker = 90);

struct ShownContent {
    int samples = 0;    // points of S read
    int marked = 0;     // of them, those that show the client's marker (its blue)
    double worst = 0;   // the largest distance (content px) between encoded and mapped points
    std::string detail; // the worst point, for a failure message
};
ShownContent compare_with_map(Session& s, const Image& img, const json& bubble,
                              const json& all_bubbles, uint32_t marker = 90, int grid = 5,
                              double margin = 10);
// A check for EXPECT_TRUE: at least min_samples points read, all of them marked, none more
// than tolerance content px from where the map says it shows.
::testing::AssertionResult shows_content_as_mapped(Session& s, const std::string& shot_name,
                                                   uint32_t id, uint32_t marker = 90,
                                                   int min_samples = 8, double tolerance = 4);
// The same on a screenshot already taken (and settled).
::testing::AssertionResult shows_content_as_mapped(Session& s, const Image& shot, uint32_t id,
                                                   uint32_t marker = 90, int min_samples = 8,
                                                   double tolerance = 4);

} // namespace bubbles::test
