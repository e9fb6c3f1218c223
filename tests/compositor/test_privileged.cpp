// The privileged globals: a client made to look sandboxed (a Flatpak-style bubblewrap
// sandbox with /.flatpak-info in its root) is offered none of them and cannot bind them,
// while the same programs outside are; `privileged-clients` narrows them to the programs
// it names.
#include "harness.hpp"

#include "compositor/security/privileged_interfaces.hpp"

#include <gtest/gtest.h>

#include <climits>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace bubbles::test {
namespace {

// The product's own list: a global made privileged is checked here without a word more.
const auto& privileged_globals = privileged_interfaces;

bool lists(const std::string& wayland_info, std::string_view global) {
    return wayland_info.find("'" + std::string(global) + "'") != std::string::npos;
}

// The command in a sandbox the way Flatpak makes one: a root of its own holding /usr, the
// session's runtime directory, the build's programs and /.flatpak-info.
std::string sandboxed(const Session& s, const std::string& command) {
    const std::string info = s.runtime_dir + "/flatpak-info";
    std::ofstream(info) << "[Application]\nname=org.example.Sandboxed\n";
    const std::string programs =
        std::filesystem::path(tool("BUBBLECTL", "/usr/bin/bubblectl")).parent_path().string();
    return "bwrap --unshare-user --unshare-pid --die-with-parent --ro-bind /usr /usr "
           "--symlink usr/lib /lib --symlink usr/lib64 /lib64 --symlink usr/bin /bin "
           "--ro-bind /etc /etc --proc /proc --dev /dev --bind " +
           s.runtime_dir + " " + s.runtime_dir + " --ro-bind " + programs + " " + programs +
           " --ro-bind " + info + " /.flatpak-info " + command;
}

TEST(Privileged, ASandboxedClientIsOfferedNoneAndCannotBindThem) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const CommandResult outside = s.run("wayland-info");
    ASSERT_EQ(outside.status, 0) << outside.err;
    for (std::string_view global : privileged_globals)
        EXPECT_TRUE(lists(outside.out, global)) << global << " is not offered outside";

    const CommandResult inside = s.run(sandboxed(s, "wayland-info"));
    ASSERT_EQ(inside.status, 0) << inside.err;
    // It did connect and was told of the ordinary globals...
    for (const char* global : {"wl_compositor", "xdg_wm_base", "wl_seat", "zwlr_layer_shell_v1"})
        EXPECT_TRUE(lists(inside.out, global)) << global << " is not offered in the sandbox";
    // ...and of none of the privileged ones.
    for (std::string_view global : privileged_globals)
        EXPECT_FALSE(lists(inside.out, global)) << global << " is offered in the sandbox";

    // Programs that need them fail inside and work outside, in the same session.
    const std::string ctl_path = bubblectl();
    const CommandResult ctl_inside = s.run(sandboxed(s, ctl_path + " list"));
    EXPECT_NE(ctl_inside.status, 0) << ctl_inside.out;
    const CommandResult grim_inside = s.run(sandboxed(s, "grim -"));
    EXPECT_NE(grim_inside.status, 0) << "grim took a screenshot from the sandbox";
    const CommandResult ctl_outside = s.run(ctl_path + " list");
    EXPECT_EQ(ctl_outside.status, 0) << ctl_outside.err;
    // Outside, grim's picture is the table's: its size, its background.
    const auto shot = s.screenshot("privileged-outside");
    ASSERT_TRUE(shot);
    EXPECT_EQ(shot->width, s.table_width);
    EXPECT_EQ(shot->height, s.table_height);
    EXPECT_EQ(shot->at(5, 5), 0x202830u);
    EXPECT_TRUE(s.compositor().alive());
}

TEST(Privileged, PrivilegedClientsNamesTheOnlyProgramsOfferedThem) {
    char real_ctl[PATH_MAX];
    ASSERT_TRUE(realpath(bubblectl().c_str(), real_ctl));
    Session s(std::string("privileged-clients ") + real_ctl + "\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const CommandResult ctl = s.run(std::string(real_ctl) + " list");
    EXPECT_EQ(ctl.status, 0) << ctl.err;

    const CommandResult info = s.run("wayland-info");
    ASSERT_EQ(info.status, 0) << info.err;
    EXPECT_TRUE(lists(info.out, "wl_compositor"));
    for (std::string_view global : privileged_globals)
        EXPECT_FALSE(lists(info.out, global)) << global << " is offered to wayland-info";
    const CommandResult grim = s.run("grim -");
    EXPECT_NE(grim.status, 0) << "grim is not named, yet took a screenshot";

    // A reload that names no program gives them back to every unsandboxed client.
    std::ofstream(s.config_path) << "# everyone\n";
    ASSERT_EQ(s.run(std::string(real_ctl) + " reload").status, 0);
    const CommandResult after = s.run("wayland-info");
    EXPECT_TRUE(lists(after.out, "zwlr_screencopy_manager_v1")) << after.out;
    EXPECT_TRUE(s.compositor().alive());
}

} // namespace
} // namespace bubbles::test
