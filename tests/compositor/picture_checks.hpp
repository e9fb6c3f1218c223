// What a screenshot must show of a bubble: background outside its outline, content inside,
// and detail (text) inside the focus shape. Shared by the tests of every client.
#pragma once

#include "harness.hpp"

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

} // namespace bubbles::test
