// Starting as a session: autostart lines and -s run with the compositor's environment, and
// bubbles runs nested as a window of another Wayland compositor (here: itself).
#include "harness.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace bubbles::test {
namespace {

TEST(Session, AutostartAndStartupCommandsRunWithTheSessionEnvironment) {
    char tmpl[] = "/tmp/bubbles-env-XXXXXX";
    const std::string dir = mkdtemp(tmpl);
    const std::string env_file = dir + "/env";
    const std::string config = "exec foot --app-id=from-config sh -c 'exec sleep 600'\n"
                               "exec sh -c 'echo \"$WAYLAND_DISPLAY $XDG_CURRENT_DESKTOP\" > " +
                               env_file + "'\n";
    Session s(config, {"-s", "\"foot --app-id=from-startup sh -c 'exec sleep 600'\""});
    ASSERT_TRUE(s.started()) << s.compositor().err();
    EXPECT_TRUE(s.wait_bubble("from-config", 30)) << "the exec line did not run";
    EXPECT_TRUE(s.wait_bubble("from-startup", 30)) << "-s did not run";
    for (int i = 0; i < 100 && read_text(env_file).empty(); ++i) sleep_for(0.05);
    EXPECT_EQ(read_text(env_file), s.wayland_display + " bubbles:wlroots\n");
    std::filesystem::remove_all(dir);
}

TEST(Session, BubblesRunsNestedAsAWindowOfAnotherCompositor) {
    Session outer;
    ASSERT_TRUE(outer.started()) << outer.compositor().err();
    const std::string inner_config = outer.runtime_dir + "/inner.conf";
    std::ofstream(inner_config) << "xwayland off\nbackground #00ff00\n";
    // The inner compositor finds the outer one through WAYLAND_DISPLAY and opens a window.
    Process& inner = outer.spawn("env WLR_BACKENDS=wayland WLR_RENDERER=pixman " +
                                 tool("BUBBLES", "bubbles") + " -c " + inner_config);
    std::string inner_display;
    for (int i = 0; i < 200 && inner_display.empty() && inner.alive(); ++i) {
        const std::string out = inner.out();
        const size_t at = out.find("WAYLAND_DISPLAY=");
        if (at != std::string::npos && out.find('\n', at) != std::string::npos)
            inner_display = out.substr(at + 16, out.find('\n', at) - at - 16);
        else
            sleep_for(0.05);
    }
    ASSERT_FALSE(inner_display.empty()) << "the nested compositor did not start:\n" << inner.err();
    const auto window = outer.wait_bubble("wlroots", 30);
    ASSERT_TRUE(window) << "the nested compositor's window is not a bubble of the outer one";
    // A client of the inner compositor appears there, and the outer one shows it, warped,
    // inside the inner one's window: the inner background is green.
    const CommandResult client_list =
        outer.run("WAYLAND_DISPLAY=" + inner_display + " " + bubblectl() + " list --json");
    EXPECT_EQ(client_list.status, 0) << client_list.err;
    const auto img = outer.settled_screenshot("nested", 4);
    ASSERT_TRUE(img);
    const auto& shape = (*window)["shape"];
    double cx = 0, cy = 0;
    for (const auto& p : shape) cx += p[0].get<double>(), cy += p[1].get<double>();
    const Point centre = pose_apply((*window)["pose"], cx / shape.size(), cy / shape.size());
    EXPECT_EQ(img->at(static_cast<int>(centre.first), static_cast<int>(centre.second)), 0x00ff00u)
        << "the nested compositor's picture is not shown in its bubble";
}

} // namespace
} // namespace bubbles::test
