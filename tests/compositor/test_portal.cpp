// Screenshots through xdg-desktop-portal, as a sandboxed app takes them: the portal picks
// xdg-desktop-portal-wlr for the bubbles session (XDG_CURRENT_DESKTOP=bubbles:wlroots, as
// the compositor sets it), which takes the picture through screencopy. The picture is read
// against the map like the compositor's own screenshots.
#include "harness.hpp"
#include "picture_checks.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace bubbles::test {
namespace {

TEST(Portal, AScreenshotThroughThePortalShowsTheBubblesAsTheyAre) {
    Session s("layout off\nedge-scroll off\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    Process& app = s.spawn(coordinate_app("through-the-portal"));
    const auto b = s.wait_bubble("through-the-portal");
    ASSERT_TRUE(b) << app.err();
    ASSERT_TRUE(wait_until([&] { return app.out().find("drawn") != std::string::npos; }, 10));
    // The portal's backend writes its picture where it likes; the answer names it.
    std::error_code ec;
    std::filesystem::remove("/tmp/out.png", ec);
    // A session bus of its own, with PipeWire (the wlr backend will not start without it).
    const CommandResult r =
        s.run("env XDG_CURRENT_DESKTOP=bubbles:wlroots dbus-run-session -- sh -c "
              "'pipewire >/dev/null 2>&1 & pw=$!; " +
                  tool("PORTAL_SCREENSHOT", "portal-screenshot") + "; st=$?; kill $pw; exit $st'",
              60);
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    const size_t at = r.out.find("uri file://");
    ASSERT_NE(at, std::string::npos) << r.out;
    const std::string path = r.out.substr(at + 11, r.out.find('\n', at) - at - 11);
    const auto picture = Image::load_png(path);
    ASSERT_TRUE(picture) << "no picture at " << path;
    EXPECT_EQ(picture->width, s.table_width);
    EXPECT_EQ(picture->height, s.table_height);
    EXPECT_TRUE(shows_content_as_mapped(s, *picture, (*b)["id"].get<uint32_t>()));
}

} // namespace
} // namespace bubbles::test
