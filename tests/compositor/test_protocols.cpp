// The protocols other programs rely on: the globals wayland-info lists, the outputs
// wlr-randr lists, and wayvnc serving the table over RFB on loopback.
#include "harness.hpp"

#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <cstring>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

namespace bubbles::test {
namespace {

TEST(Protocols, WaylandInfoListsTheGlobals) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const CommandResult r = s.run("wayland-info");
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char* global : {"wl_compositor",
                               "wl_subcompositor",
                               "wl_shm",
                               "wl_seat",
                               "wl_output",
                               "wl_data_device_manager",
                               "xdg_wm_base",
                               "zxdg_decoration_manager_v1",
                               "org_kde_kwin_server_decoration_manager",
                               "zwlr_layer_shell_v1",
                               "zxdg_output_manager_v1",
                               "zwp_primary_selection_device_manager_v1",
                               "zwlr_data_control_manager_v1",
                               "zwlr_screencopy_manager_v1",
                               "zwlr_virtual_pointer_manager_v1",
                               "zwp_virtual_keyboard_manager_v1",
                               "wp_presentation",
                               "wp_viewporter",
                               "zwlr_output_manager_v1",
                               "zwlr_output_power_manager_v1",
                               "zwlr_gamma_control_manager_v1",
                               "zwp_idle_inhibit_manager_v1",
                               "xdg_activation_v1",
                               "zwlr_foreign_toplevel_manager_v1",
                               "zwp_pointer_constraints_v1",
                               "zwp_relative_pointer_manager_v1",
                               "zwp_pointer_gestures_v1",
                               "zwp_tablet_manager_v2",
                               "zwp_text_input_manager_v3",
                               "zwp_input_method_manager_v2",
                               "zwp_keyboard_shortcuts_inhibit_manager_v1",
                               "zwlr_input_inhibit_manager_v1",
                               "org_kde_kwin_idle",
                               "zwlr_export_dmabuf_manager_v1",
                               "zxdg_exporter_v1",
                               "zxdg_importer_v1",
                               "zxdg_exporter_v2",
                               "zxdg_importer_v2",
                               "zbubbles_control_v1"})
        EXPECT_NE(r.out.find(std::string("'") + global + "'"), std::string::npos)
            << global << " is missing";
}

TEST(Protocols, WlrRandrListsTheOutput) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const CommandResult r = s.run("wlr-randr");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("HEADLESS-1"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("1920x1080"), std::string::npos) << r.out;
}

TEST(Protocols, ALayerShellPanelIsDrawnUnwarpedAboveTheBubbles) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    // Two bubbles: the second is placed against the top edge, under the panel's band.
    s.spawn("foot --app-id=under-the-panel sh -c 'exec sleep 600'");
    ASSERT_TRUE(s.wait_bubble("under-the-panel"));
    s.spawn("foot --app-id=under-the-panel sh -c 'exec sleep 600'");
    const auto both =
        s.wait_list([](const json& l) { return l.size() == 2 && l[1]["outline"].is_array(); });
    ASSERT_TRUE(both);
    bool reaches_top = false;
    for (const auto& b : *both) reaches_top = reaches_top || b["bounds"]["y"].get<double>() < 40;
    ASSERT_TRUE(reaches_top) << "no bubble reaches under the panel: " << both->dump();
    Process& panel = s.spawn(tool("LAYER_PANEL", "layer-panel") + " 3366aa");
    wait_until([&] { return panel.out().find("configured") != std::string::npos; }, 10);
    ASSERT_NE(panel.out().find("configured 1920 48"), std::string::npos)
        << panel.out() << panel.err();
    const auto img = s.settled_screenshot("layer-panel", 4);
    ASSERT_TRUE(img);
    // The whole band, edge to edge, is the panel's colour: a rectangle, not a bubble, and
    // over the bubbles wherever they reach the top edge.
    int wrong = 0;
    for (int y = 0; y < 48; y += 3)
        for (int x = 0; x < 1920; x += 3)
            if (img->at(x, y) != 0x3366aau) ++wrong;
    EXPECT_EQ(wrong, 0);
    EXPECT_NE(img->at(0, 48), 0x3366aau) << "the panel is taller than it asked to be";
    // A bubble that opens now is placed clear of the panel's exclusive zone.
    s.spawn("foot --app-id=after-the-panel sh -c 'exec sleep 600'");
    const auto later = s.wait_bubble("after-the-panel");
    ASSERT_TRUE(later);
    EXPECT_GE((*later)["pose"]["y"].get<double>(), 48.0) << later->dump();
}

TEST(Protocols, APanelsPopupShowsAboveTheBubblesAndTakesThePointer) {
    Session s("layout off\nedge-scroll off\n");
    ASSERT_TRUE(s.started()) << s.compositor().err();
    // A bubble right under where the panel's menu will open.
    Process& app = s.spawn(tool("COORDINATE_CLIENT", "coordinate-client") + " under-the-menu");
    const auto b = s.wait_bubble("under-the-menu");
    ASSERT_TRUE(b) << app.err();
    const std::string id = std::to_string((*b)["id"].get<uint32_t>());
    ASSERT_EQ(s.run(bubblectl() + " move " + id + " 400 260").status, 0);
    Process& panel = s.spawn(tool("LAYER_PANEL", "layer-panel") + " 3366aa --popup");
    ASSERT_TRUE(wait_until([&] { return panel.out().find("configured") != std::string::npos; }, 10))
        << panel.err();
    // A press on the panel at x = 300: its menu opens below the panel from there.
    ASSERT_EQ(s.pointer("move 300 24 click 272").status, 0);
    ASSERT_TRUE(wait_until([&] { return panel.out().find("popup at") != std::string::npos; }, 10))
        << panel.out() << panel.err();
    EXPECT_NE(panel.out().find("popup at 300 48"), std::string::npos) << panel.out();
    const auto img = s.settled_screenshot("layer-popup", 4);
    ASSERT_TRUE(img);
    // The menu's whole box is its green, over the bubble; the bubble shows around it.
    int wrong = 0;
    for (int y = 50; y < 196; y += 4)
        for (int x = 302; x < 498; x += 4)
            if (img->at(x, y) != 0x33aa66u) ++wrong;
    EXPECT_EQ(wrong, 0);
    EXPECT_NE(img->at(400, 210), 0x33aa66u) << "the popup is taller than it asked to be";
    EXPECT_NE(img->at(400, 210), 0x202830u) << "the bubble is not under the menu";
    // The pointer over the menu reaches the menu, in its own coordinates, not the bubble.
    ASSERT_EQ(s.pointer("move 401 120 move 400 120").status, 0);
    EXPECT_TRUE(wait_until(
        [&] { return panel.out().find("popup pointer 100.0 72.0") != std::string::npos; }, 5))
        << panel.out();
}

// Just enough of RFB 3.8 (no authentication, raw encoding) to read one frame.
class RfbClient {
public:
    bool connect_to(int port) {
        fd_ = socket(AF_INET, SOCK_STREAM, 0);
        sockaddr_in addr{};
        addr.sin_family = AF_INET;
        addr.sin_port = htons(static_cast<uint16_t>(port));
        addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        timeval tv{10, 0};
        setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
        return connect(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0;
    }
    ~RfbClient() {
        if (fd_ >= 0) close(fd_);
    }
    bool read_exact(void* buf, size_t n) {
        auto* p = static_cast<unsigned char*>(buf);
        while (n > 0) {
            const ssize_t r = recv(fd_, p, n, 0);
            if (r <= 0) return false;
            p += r;
            n -= static_cast<size_t>(r);
        }
        return true;
    }
    bool write_all(const void* buf, size_t n) {
        return send(fd_, buf, n, MSG_NOSIGNAL) == static_cast<ssize_t>(n);
    }
    static uint16_t u16(const unsigned char* p) { return static_cast<uint16_t>(p[0] << 8 | p[1]); }
    static uint32_t u32(const unsigned char* p) {
        return static_cast<uint32_t>(p[0]) << 24 | static_cast<uint32_t>(p[1]) << 16 |
               static_cast<uint32_t>(p[2]) << 8 | p[3];
    }

    // Version, security "None", ClientInit, ServerInit.
    bool handshake(std::string& error) {
        char version[12];
        if (!read_exact(version, 12) || std::memcmp(version, "RFB 003.", 8) != 0)
            return error = "no RFB banner", false;
        if (!write_all("RFB 003.008\n", 12)) return error = "cannot answer the banner", false;
        unsigned char count = 0;
        if (!read_exact(&count, 1) || count == 0) return error = "no security types", false;
        std::vector<unsigned char> types(count);
        read_exact(types.data(), count);
        if (std::find(types.begin(), types.end(), 1) == types.end())
            return error = "no 'None' security type", false;
        const unsigned char none = 1;
        write_all(&none, 1);
        unsigned char result[4];
        if (!read_exact(result, 4) || u32(result) != 0)
            return error = "security handshake failed", false;
        const unsigned char shared = 1;
        write_all(&shared, 1);
        unsigned char init[24];
        if (!read_exact(init, 24)) return error = "no ServerInit", false;
        width = u16(init);
        height = u16(init + 2);
        std::vector<char> name(u32(init + 20));
        read_exact(name.data(), name.size());
        // 32 bits per pixel, little endian, red at bit 16: pixels read as 0x00RRGGBB.
        const unsigned char format[20] = {0, 0,   0, 0,   32, 24, 0, 1, 0, 255,
                                          0, 255, 0, 255, 16, 8,  0, 0, 0, 0};
        const unsigned char encodings[8] = {2, 0, 0, 1, 0, 0, 0, 0}; // raw only
        return write_all(format, 20) && write_all(encodings, 8);
    }

    // A full (non-incremental) update of the whole screen into pixels.
    bool frame(std::vector<uint32_t>& pixels, std::string& error) {
        const unsigned char request[10] = {3,
                                           0,
                                           0,
                                           0,
                                           0,
                                           0,
                                           static_cast<unsigned char>(width >> 8),
                                           static_cast<unsigned char>(width),
                                           static_cast<unsigned char>(height >> 8),
                                           static_cast<unsigned char>(height)};
        if (!write_all(request, 10)) return error = "cannot request a frame", false;
        pixels.assign(static_cast<size_t>(width) * height, 0);
        for (;;) {
            unsigned char type = 0;
            if (!read_exact(&type, 1)) return error = "no update", false;
            if (type == 2) continue; // bell
            if (type == 3) {         // server cut text
                unsigned char h[7];
                read_exact(h, 7);
                std::vector<char> text(u32(h + 3));
                read_exact(text.data(), text.size());
                continue;
            }
            if (type != 0) return error = "unexpected message " + std::to_string(type), false;
            unsigned char h[3];
            read_exact(h, 3);
            const int rects = u16(h + 1);
            for (int i = 0; i < rects; ++i) {
                unsigned char r[12];
                if (!read_exact(r, 12)) return error = "truncated rectangle", false;
                const int x = u16(r), y = u16(r + 2), w = u16(r + 4), hgt = u16(r + 6);
                if (static_cast<int32_t>(u32(r + 8)) != 0) return error = "not raw encoding", false;
                std::vector<uint32_t> row(static_cast<size_t>(w));
                for (int j = 0; j < hgt; ++j) {
                    if (!read_exact(row.data(), row.size() * 4))
                        return error = "truncated pixels", false;
                    for (int k = 0; k < w; ++k)
                        if (x + k < width && y + j < height)
                            pixels[static_cast<size_t>(y + j) * width + x + k] =
                                row[static_cast<size_t>(k)] & 0xffffff;
                }
            }
            return true;
        }
    }

    int width = 0, height = 0;

private:
    int fd_ = -1;
};

TEST(Protocols, WayvncServesTheTable) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    s.spawn("foot --app-id=remote sh -c 'i=0; while [ $i -lt 60 ]; do i=$((i+1)); echo line $i of "
            "text; done; exec sleep 600'");
    ASSERT_TRUE(s.wait_bubble("remote"));
    const int port = 5900 + 100 + static_cast<int>(getpid() % 800);
    Process& vnc = s.spawn("wayvnc 127.0.0.1 " + std::to_string(port));
    RfbClient rfb;
    bool connected = false;
    for (int i = 0; i < 100 && !(connected = rfb.connect_to(port)); ++i) {
        rfb = RfbClient();
        sleep_for(0.1);
    }
    ASSERT_TRUE(connected) << "wayvnc does not listen: " << vnc.err();
    std::string error;
    ASSERT_TRUE(rfb.handshake(error)) << error << "\n" << vnc.err();
    EXPECT_EQ(rfb.width, 1920);
    EXPECT_EQ(rfb.height, 1080);
    std::vector<uint32_t> frame;
    ASSERT_TRUE(rfb.frame(frame, error)) << error;
    // The frame is the table: compare with grim's picture of the same moment.
    const auto img = s.settled_screenshot("wayvnc-reference", 3);
    ASSERT_TRUE(img);
    std::vector<uint32_t> again;
    ASSERT_TRUE(rfb.frame(again, error)) << error;
    size_t same = 0, total = 0;
    for (int y = 0; y < img->height; y += 7)
        for (int x = 0; x < img->width; x += 7, ++total)
            if ((again[static_cast<size_t>(y) * rfb.width + x] & 0xffffff) == img->at(x, y)) ++same;
    EXPECT_GE(same, total * 99 / 100) << "the VNC frame differs from the screenshot in "
                                      << total - same << " of " << total << " samples";
}

} // namespace
} // namespace bubbles::test
