// Remote desktops in bubbles: bubble-vnc against real VNC servers on loopback (tigervnc's Xvnc,
// Xvfb with x11vnc, wayvnc serving a second bubbles) and against one that misbehaves.
#include "harness.hpp"

#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <netinet/in.h>
#include <sstream>
#include <sys/socket.h>
#include <unistd.h>

namespace bubbles::test {
namespace {

bool port_open(int port) {
    const int fd = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<uint16_t>(port));
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const bool ok = connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0;
    close(fd);
    return ok;
}

bool wait_port(int port, double seconds = 10) {
    for (double t = 0; t < seconds; t += 0.1) {
        if (port_open(port)) return true;
        sleep_for(0.1);
    }
    return false;
}

// Whether an X server of that number runs. A server that was killed leaves its lock and socket
// behind; X servers take such a number over, and so may the tests.
bool display_taken(int n) {
    std::ifstream lock("/tmp/.X" + std::to_string(n) + "-lock");
    if (!lock) return std::filesystem::exists("/tmp/.X11-unix/X" + std::to_string(n));
    pid_t owner = 0;
    lock >> owner;
    return owner > 0 && (kill(owner, 0) == 0 || errno == EPERM);
}

// An X display number and a port nobody uses. Below 100, since HOST:N names display N only
// there (as vncviewer reads it); from 100 up it is a port.
int free_display() {
    constexpr int first = 40, count = 60;
    for (int k = 0; k < count; ++k) {
        const int n = first + static_cast<int>((getpid() + k) % count);
        if (!display_taken(n) && !port_open(6000 + n) && !port_open(5900 + n)) return n;
    }
    ADD_FAILURE() << "every X display from " << first << " to " << first + count - 1 << " is taken";
    return first;
}

// A tiled X root of red and blue squares of 40 pixels, red at the origin.
constexpr int tile = 40;
constexpr uint32_t red = 0xff0000, blue = 0x0000ff;
uint32_t tile_colour(double x, double y) {
    return ((int(x) / tile + int(y) / tile) % 2 == 0) ? red : blue;
}
bool near_tile_edge(double x, double y, double margin) {
    const double fx = std::fmod(x, tile), fy = std::fmod(y, tile);
    return fx < margin || fx > tile - margin || fy < margin || fy > tile - margin;
}

std::string write_tile_bitmap(const std::string& dir) {
    const std::string path = dir + "/tiles.xbm";
    std::ofstream out(path);
    out << "#define tiles_width 80\n#define tiles_height 80\nstatic unsigned char tiles_bits[] = {";
    for (int y = 0; y < 2 * tile; ++y)
        for (int byte = 0; byte < 10; ++byte) {
            const bool first_half = byte < 5;
            const bool set = (y < tile) == first_half;
            // Xlib's reader takes short lines only.
            out << (y || byte ? "," : "") << (byte == 0 ? "\n" : "") << (set ? "0xff" : "0x00");
        }
    out << "};\n";
    return path;
}

int channel_distance(uint32_t a, uint32_t b) {
    int worst = 0;
    for (int shift : {0, 8, 16})
        worst = std::max(worst, std::abs(int((a >> shift) & 0xff) - int((b >> shift) & 0xff)));
    return worst;
}

// tigervnc's Xvnc: an X server that is its own VNC server.
struct Xvnc {
    Xvnc(Session& s, int number, int rfb_port, const std::string& geometry)
        : session(s)
        , display(number)
        , port(rfb_port) {
        process = &s.spawn("Xvnc :" + std::to_string(display) + " -geometry " + geometry +
                           " -depth 24 -SecurityTypes None -localhost -rfbport " +
                           std::to_string(port) + " -nolisten tcp -AlwaysShared");
        up = wait_port(port);
    }
    CommandResult x(const std::string& command, double timeout = 10) {
        return session.run("DISPLAY=:" + std::to_string(display) + " " + command, timeout);
    }
    Session& session;
    int display, port;
    Process* process = nullptr;
    bool up = false;
};

// The bubble of bubble-vnc whose title holds `title`, once it has a warp.
std::optional<json> vnc_bubble(Session& s, const std::string& title, double seconds = 15) {
    return s.wait_bubble_where(
        [&](const json& b) {
            return b["app_id"] == "bubble-vnc" &&
                   b["title"].get<std::string>().find(title) != std::string::npos;
        },
        seconds);
}

struct Samples {
    size_t matched = 0, total = 0;
};

// Compares the bubble in the screenshot with the expected colour of each content point the
// inverse warp gives for table points over the bubble.
template <class Expected>
Samples compare_through_inverse_warp(Session& s, const json& bubble, const Image& shot,
                                     Expected&& expected, int step = 23) {
    Samples out;
    const auto outline = polygon_of(bubble["outline"]);
    double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
    for (const auto& [x, y] : outline) {
        x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
    }
    const uint32_t id = bubble["id"].get<uint32_t>();
    // About 400 samples at most: each is one bubblectl call.
    step = std::max(step, int(std::sqrt((x1 - x0) * (y1 - y0) / 400)));
    for (double ty = y0 + step / 2.0; ty < y1; ty += step)
        for (double tx = x0 + step / 2.0; tx < x1; tx += step) {
            if (!polygon_contains(outline, tx, ty) || distance_to_polygon(outline, tx, ty) < 4)
                continue;
            const auto m = s.map(id, tx, ty);
            if (!m || m->is_null()) continue;
            const std::optional<uint32_t> want =
                expected((*m)["x"].get<double>(), (*m)["y"].get<double>(),
                         (*m)["region"].get<std::string>());
            if (!want || !shot.contains(int(tx), int(ty))) continue;
            ++out.total;
            if (channel_distance(shot.at(int(tx), int(ty)), *want) <= 40) ++out.matched;
        }
    return out;
}

TEST(Vnc, TheRemotePictureClicksAndTypedTextReachTheXServer) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const int display = free_display();
    Xvnc server(s, display, 5900 + display, "800x600");
    ASSERT_TRUE(server.up) << server.process->err();
    ASSERT_EQ(server
                  .x("xsetroot -bitmap " + write_tile_bitmap(s.runtime_dir) +
                     " -fg '#ff0000' -bg '#0000ff'")
                  .status,
              0);
    const CommandResult started =
        s.run(bubblectl() + " vnc connect 127.0.0.1:" + std::to_string(display));
    ASSERT_EQ(started.status, 0) << started.err;
    const auto bubble = vnc_bubble(s, "127.0.0.1:" + std::to_string(5900 + display));
    ASSERT_TRUE(bubble) << s.compositor().err();
    ASSERT_TRUE(s.wait_list([](const json& l) {
        return !l.empty() &&
               l[0]["title"].get<std::string>().find("(connecting)") == std::string::npos;
    }));
    const uint32_t id = (*bubble)["id"].get<uint32_t>();
    const auto b = vnc_bubble(s, "127.0.0.1");
    ASSERT_TRUE(b);

    // The picture, through the inverse warp: in S every pixel is the remote one; in the
    // context ring, away from the squares' edges (there the ring packs several into one).
    const auto shot = s.settled_screenshot("vnc-xvnc-tiles");
    ASSERT_TRUE(shot);
    const Samples samples = compare_through_inverse_warp(
        s, *b, *shot, [](double x, double y, const std::string& region) -> std::optional<uint32_t> {
            if (near_tile_edge(x, y, region == "S" ? 2 : 8)) return std::nullopt;
            return tile_colour(x, y);
        });
    EXPECT_GE(samples.total, 100u);
    EXPECT_GE(samples.matched, samples.total * 97 / 100)
        << samples.total - samples.matched << " of " << samples.total << " samples differ";

    // A click at a point of the bubble arrives where it shows on the remote desktop.
    const auto at = s.map_surface(id, 500, 300);
    ASSERT_TRUE(at && !at->is_null());
    ASSERT_EQ(s.click_at((*at)["x"].get<double>(), (*at)["y"].get<double>()).status, 0);
    int rx = -1, ry = -1;
    for (int i = 0; i < 50; ++i) {
        const CommandResult where = server.x("xdotool getmouselocation --shell");
        std::sscanf(where.out.c_str(), "X=%d\nY=%d", &rx, &ry);
        if (std::abs(rx - 500) <= 2 && std::abs(ry - 300) <= 2) break;
        sleep_for(0.1);
    }
    EXPECT_NEAR(rx, 500, 2);
    EXPECT_NEAR(ry, 300, 2);

    // Typed text arrives: an xterm on the remote desktop writes what it gets to a file.
    const std::string typed = s.runtime_dir + "/typed.txt";
    server.session.spawn("DISPLAY=:" + std::to_string(display) +
                         " xterm -geometry 40x6+0+0 -e sh -c 'cat > " + typed + "'");
    bool mapped = false;
    for (int i = 0; i < 100 && !mapped; ++i) {
        mapped = server.x("xdotool search --onlyvisible --class xterm").status == 0;
        if (!mapped) sleep_for(0.1);
    }
    ASSERT_TRUE(mapped) << "xterm did not start on the X server";
    const auto in_xterm = s.map_surface(id, 60, 30);
    ASSERT_TRUE(in_xterm && !in_xterm->is_null());
    ASSERT_EQ(s.click_at((*in_xterm)["x"].get<double>(), (*in_xterm)["y"].get<double>()).status, 0);
    // The click gave the viewer's bubble the keyboard before anything is typed.
    ASSERT_TRUE(s.wait_list(
        [&](const json& l) {
            for (const auto& entry : l)
                if (entry["id"] == id) return entry["focused"] == true;
            return false;
        },
        10));
    ASSERT_EQ(s.run("wtype 'hello over vnc' && wtype -k Return").status, 0);
    std::string text;
    for (int i = 0; i < 50 && text.find("hello over vnc\n") == std::string::npos; ++i) {
        sleep_for(0.1);
        std::ifstream in(typed);
        std::stringstream content;
        content << in.rdbuf();
        text = content.str();
    }
    EXPECT_EQ(text, "hello over vnc\n");

    // The clipboard both ways: the X server's CLIPBOARD becomes the table's selection, and
    // what a Wayland client copies becomes the X server's.
    s.spawn("DISPLAY=:" + std::to_string(display) +
            " sh -c 'printf \"from the remote side\" | xclip -selection clipboard -loops 5'");
    std::string pasted;
    for (int i = 0; i < 50 && pasted != "from the remote side"; ++i) {
        sleep_for(0.1);
        pasted = s.run("wl-paste -n", 5).out;
    }
    EXPECT_EQ(pasted, "from the remote side");
    s.spawn("wl-copy 'from the table'");
    std::string remote_clipboard;
    for (int i = 0; i < 50 && remote_clipboard != "from the table"; ++i) {
        sleep_for(0.1);
        remote_clipboard = server.x("xclip -o -selection clipboard", 5).out;
    }
    EXPECT_EQ(remote_clipboard, "from the table");
}

TEST(Vnc, AKilledServerShowsDisconnectedAndTheBubbleRecoversWhenItReturns) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const int display = free_display();
    auto server = std::make_unique<Xvnc>(s, display, 5900 + display, "640x480");
    ASSERT_TRUE(server->up) << server->process->err();
    ASSERT_EQ(server->x("xsetroot -solid '#0000ff'").status, 0);
    const std::string where = "127.0.0.1:" + std::to_string(5900 + display);
    s.spawn(tool("BUBBLE_VNC", "bubble-vnc") + " " + where);
    auto b = vnc_bubble(s, "(" + where + ")");
    ASSERT_TRUE(b) << s.compositor().err();
    const uint32_t id = (*b)["id"].get<uint32_t>();
    const auto centre = s.map_surface(id, 320, 240);
    ASSERT_TRUE(centre && !centre->is_null());
    const int cx = int((*centre)["x"].get<double>()), cy = int((*centre)["y"].get<double>());
    // The note's box is a dark red; its text white.
    const auto reddish = [](uint32_t c) {
        return ((c >> 16) & 0xff) > 90 && ((c >> 8) & 0xff) < 70 && (c & 0xff) < 70;
    };
    const auto count = [&](const Image& img, auto&& pred) {
        int n = 0;
        for (int y = cy - 20; y <= cy + 20; y += 4)
            for (int x = cx - 60; x <= cx + 60; x += 4)
                if (img.contains(x, y) && pred(img.at(x, y))) ++n;
        return n;
    };
    const auto blue_ok = [](uint32_t c) { return channel_distance(c, 0x0000ff) <= 30; };
    const auto live = s.settled_screenshot("vnc-live");
    ASSERT_TRUE(live);
    EXPECT_GT(count(*live, blue_ok), 250);

    server->process->signal(SIGKILL);
    server->process->wait(5);
    ASSERT_TRUE(vnc_bubble(s, "(disconnected)", 5)) << "the title does not say disconnected";
    const auto down = s.settled_screenshot("vnc-disconnected");
    ASSERT_TRUE(down);
    EXPECT_GT(count(*down, reddish), 100) << "no note on the bubble";
    EXPECT_EQ(count(*down, blue_ok), 0) << "the picture is not dimmed";

    server.reset();
    // Killed, it left its lock behind, as a crashed X server does.
    std::filesystem::remove("/tmp/.X" + std::to_string(display) + "-lock");
    std::filesystem::remove("/tmp/.X11-unix/X" + std::to_string(display));
    Xvnc again(s, display, 5900 + display, "640x480");
    ASSERT_TRUE(again.up) << again.process->err();
    ASSERT_EQ(again.x("xsetroot -solid '#00c000'").status, 0);
    ASSERT_TRUE(vnc_bubble(s, "(" + where + ")", 15)) << "no reconnection";
    std::optional<Image> back;
    int green = 0;
    for (int i = 0; i < 20 && green <= 250; ++i) {
        back = s.settled_screenshot("vnc-recovered");
        ASSERT_TRUE(back);
        green = count(*back, [](uint32_t c) { return channel_distance(c, 0x00c000) <= 30; });
    }
    EXPECT_GT(green, 250);
    EXPECT_EQ(s.list().size(), 1u);
}

TEST(Vnc, AServerThatMisbehavesIsReportedAndNothingElseIsTouched) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    s.spawn("foot --app-id=bystander sh -c 'echo still here; exec sleep 600'");
    const auto bystander = s.wait_bubble("bystander");
    ASSERT_TRUE(bystander);
    const int port = 5900 + free_display();
    Process& bad =
        s.spawn(tool("BAD_VNC_SERVER", "bad_vnc_server.py") + " " + std::to_string(port));
    // Not probed by connecting: each connection is served one way, in turn.
    for (int i = 0; i < 100 && bad.out().find("listening") == std::string::npos; ++i)
        sleep_for(0.05);
    ASSERT_NE(bad.out().find("listening"), std::string::npos) << bad.err();
    Process& viewer =
        s.spawn(tool("BUBBLE_VNC", "bubble-vnc") + " 127.0.0.1::" + std::to_string(port));
    // Four bad connections, each reported, then the well-formed one is shown.
    const auto steady = vnc_bubble(s, "steady", 30);
    ASSERT_TRUE(steady) << viewer.err() << bad.out();
    const std::string report = viewer.err();
    for (const char* reason : {"Not a valid VNC server", "65535x65535 is refused",
                               "Unknown message type 77", "closed connection"})
        EXPECT_NE(report.find(reason), std::string::npos) << reason << " missing in\n" << report;
    EXPECT_TRUE(viewer.alive());
    EXPECT_TRUE(s.compositor().alive());
    const auto shot = s.settled_screenshot("vnc-misbehaving-then-steady");
    ASSERT_TRUE(shot);
    const Samples samples = compare_through_inverse_warp(
        s, *steady, *shot,
        [](double, double, const std::string&) -> std::optional<uint32_t> { return 0x2080c0; }, 17);
    EXPECT_GE(samples.total, 30u);
    EXPECT_GE(samples.matched, samples.total * 97 / 100);
    // The other bubble is where it was, with its warp.
    const json list = s.list();
    bool found = false;
    for (const auto& b : list)
        if (b["id"] == (*bystander)["id"]) {
            found = true;
            EXPECT_EQ(b["pose"], (*bystander)["pose"]);
        }
    EXPECT_TRUE(found);
}

// Xvfb with x11vnc asking for a password: read from a file; without one, a clear error.
TEST(Vnc, APasswordIsReadFromAFileAndItsLackIsExplained) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const int display = free_display(), port = 5900 + display;
    const std::string d = ":" + std::to_string(display);
    s.spawn("Xvfb " + d + " -screen 0 640x480x24 -nolisten tcp -noreset");
    bool x_up = false;
    for (int i = 0;
         i < 100 && !(x_up = s.run("DISPLAY=" + d + " xsetroot -solid '#c08000'").status == 0); ++i)
        sleep_for(0.1);
    ASSERT_TRUE(x_up) << "Xvfb did not start";
    const std::string secret = s.runtime_dir + "/vnc-secret", plain = s.runtime_dir + "/password";
    ASSERT_EQ(s.run("x11vnc -storepasswd 'table top' " + secret).status, 0);
    std::ofstream(plain) << "table top\n";
    std::filesystem::permissions(plain, std::filesystem::perms::owner_read);
    // x11vnc leaves as soon as it sees a Wayland session: this one is for the X server only.
    Process& server =
        s.spawn("env -u WAYLAND_DISPLAY -u XDG_SESSION_TYPE x11vnc -display " + d + " -rfbauth " +
                secret + " -rfbport " + std::to_string(port) + " -localhost -forever -shared");
    ASSERT_TRUE(wait_port(port)) << server.err();

    Process& no_password =
        s.spawn(tool("BUBBLE_VNC", "bubble-vnc") + " 127.0.0.1::" + std::to_string(port));
    std::string report;
    for (int i = 0; i < 100 && report.find("--password-file") == std::string::npos; ++i) {
        sleep_for(0.1);
        report = no_password.err();
    }
    EXPECT_NE(report.find("the server wants a password"), std::string::npos) << report;
    no_password.signal(SIGTERM);
    no_password.wait(5);

    const CommandResult started =
        s.run(bubblectl() + " vnc connect 127.0.0.1::" + std::to_string(port) + " " + plain);
    ASSERT_EQ(started.status, 0) << started.err;
    const auto b = vnc_bubble(s, "(127.0.0.1:" + std::to_string(port) + ")");
    ASSERT_TRUE(b) << s.compositor().err();
    // The bubble shows once the viewer is in; the first picture follows the password check.
    Samples samples;
    for (int i = 0; i < 20 && (samples.total == 0 || samples.matched < samples.total * 97 / 100);
         ++i) {
        const auto shot = s.settled_screenshot("vnc-x11vnc-password");
        ASSERT_TRUE(shot);
        samples = compare_through_inverse_warp(
            s, *b, *shot,
            [](double, double, const std::string&) -> std::optional<uint32_t> { return 0xc08000; },
            29);
    }
    EXPECT_GE(samples.total, 30u);
    EXPECT_GE(samples.matched, samples.total * 97 / 100);
    // The password is on no command line.
    const CommandResult ps = s.run("ps -eo args");
    // ps answered, and with the viewer among the processes: the password's absence means
    // something.
    ASSERT_EQ(ps.status, 0) << ps.err;
    ASSERT_NE(ps.out.find("bubble-vnc"), std::string::npos) << ps.out;
    EXPECT_EQ(ps.out.find("table top"), std::string::npos);
}

// wayvnc serving a second bubbles: its table shows in a bubble of the first.
TEST(Vnc, AnotherBubblesTableServedByWayvncShowsInABubble) {
    Session remote("background #4a6a30\n");
    ASSERT_TRUE(remote.started()) << remote.compositor().err();
    remote.spawn("foot --app-id=far-away sh -c 'echo a table far away; exec sleep 600'");
    ASSERT_TRUE(remote.wait_bubble("far-away"));
    const int port = 5900 + free_display();
    Process& wayvnc = remote.spawn("wayvnc 127.0.0.1 " + std::to_string(port));
    ASSERT_TRUE(wait_port(port)) << wayvnc.err();
    const auto reference = remote.settled_screenshot("vnc-wayvnc-remote-table");
    ASSERT_TRUE(reference);

    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    s.spawn(tool("BUBBLE_VNC", "bubble-vnc") + " 127.0.0.1::" + std::to_string(port));
    const auto b = vnc_bubble(s, "(127.0.0.1:" + std::to_string(port) + ")");
    ASSERT_TRUE(b) << s.compositor().err();
    const auto shot = s.settled_screenshot("vnc-wayvnc-in-a-bubble");
    ASSERT_TRUE(shot);
    // Where the remote table is even around the point (the ring packs several pixels into one).
    const auto expected = [&](double x, double y,
                              const std::string& region) -> std::optional<uint32_t> {
        const int r = region == "S" ? 2 : 8, cx = int(x), cy = int(y);
        if (!reference->contains(cx - r, cy - r) || !reference->contains(cx + r, cy + r))
            return std::nullopt;
        const uint32_t c = reference->at(cx, cy);
        for (int dy = -r; dy <= r; ++dy)
            for (int dx = -r; dx <= r; ++dx)
                if (channel_distance(reference->at(cx + dx, cy + dy), c) > 8) return std::nullopt;
        return c;
    };
    const Samples samples = compare_through_inverse_warp(s, *b, *shot, expected, 19);
    EXPECT_GE(samples.total, 100u);
    EXPECT_GE(samples.matched, samples.total * 97 / 100)
        << samples.total - samples.matched << " of " << samples.total << " samples differ";
}

} // namespace
} // namespace bubbles::test
