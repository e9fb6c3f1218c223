// Real applications as bubbles: each opens, is drawn warped into a non-rectangular outline
// (background outside, content inside, text in the focus shape), and its screenshot is kept.
#include "harness.hpp"
#include "picture_checks.hpp"

#include <fstream>
#include <gtest/gtest.h>
#include <sys/stat.h>

namespace bubbles::test {
namespace {

constexpr uint32_t background = 0x202830; // the compositor's default

// An app that animates (a spinner) never gives a still picture: it is taken once the bubble
// shows the app's content instead.
void expect_warped_picture(Session& s, const std::string& app_id, const std::string& shot,
                           double min_detail, bool animates = false) {
    const auto b = s.wait_bubble(app_id, 30);
    ASSERT_TRUE(b) << app_id << " never became a bubble; compositor log:\n" << s.compositor().err();
    std::optional<Image> img;
    if (animates)
        wait_until(
            [&] {
                img = s.screenshot(shot);
                if (!img) return false;
                const BubblePicture p = check_bubble_picture(*img, *b, s.list(), background);
                return p.inside_samples > 1000 && p.inside_content >= p.inside_samples * 99 / 100;
            },
            20);
    else
        img = s.settled_screenshot(shot);
    ASSERT_TRUE(img) << "grim failed";
    const BubblePicture p = check_bubble_picture(*img, *b, s.list(), background);
    // Non-rectangular: the warp pulls R's corners in, and the screenshot shows background
    // there.
    EXPECT_EQ(p.corners_outside, 4);
    ASSERT_GT(p.outside_samples, 200);
    EXPECT_GE(p.outside_background, p.outside_samples * 99 / 100)
        << "pixels of R outside the outline must be background: " << p.outside_background << "/"
        << p.outside_samples;
    ASSERT_GT(p.inside_samples, 1000);
    EXPECT_GE(p.inside_content, p.inside_samples * 99 / 100)
        << "pixels inside the outline must be content: " << p.inside_content << "/"
        << p.inside_samples;
    EXPECT_GE(p.focus_detail, p.focus_samples * min_detail)
        << "the focus shape shows too little detail: " << p.focus_detail << "/" << p.focus_samples;
}

const char* text_lines =
    "i=0; while [ $i -lt 80 ]; do i=$((i+1)); "
    "echo \"line $i: The quick brown fox jumps over the lazy dog 0123456789\"; done; "
    "exec sleep 600";

TEST(Clients, FootIsAWarpedBubble) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    s.spawn(std::string("foot --app-id=foot-test sh -c '") + text_lines + "'");
    expect_warped_picture(s, "foot-test", "foot", 0.03);
}

TEST(Clients, WestonTerminalIsAWarpedBubble) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    // weston-terminal runs a program without arguments: a script that prints the lines.
    const std::string script = s.runtime_dir + "/lines.sh";
    std::ofstream(script) << "#!/bin/sh\n" << text_lines << "\n";
    chmod(script.c_str(), 0755);
    s.spawn("weston-terminal --shell=" + script);
    // Sixty lines of text: 27 % of S's samples differ from its commonest colour.
    expect_warped_picture(s, "wayland-terminal", "weston-terminal", 0.1);
}

TEST(Clients, GtkWidgetFactoryIsAWarpedBubble) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    s.spawn("gtk3-widget-factory");
    // Its spinner never stops turning, so the picture never settles.
    expect_warped_picture(s, "gtk3-widget-factory", "gtk3-widget-factory", 0.05, true);
}

TEST(Clients, XtermOverXwaylandIsAWarpedBubble) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    ASSERT_FALSE(s.x_display.empty()) << "no Xwayland display";
    s.spawn(std::string("xterm -geometry 90x30 -e sh -c '") + text_lines + "'");
    const auto b = s.wait_bubble("XTerm", 40);
    ASSERT_TRUE(b) << s.compositor().err();
    EXPECT_EQ((*b)["kind"], "xwayland");
    expect_warped_picture(s, "XTerm", "xterm", 0.02);
}

} // namespace
} // namespace bubbles::test
