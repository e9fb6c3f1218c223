// vnc-bench: how fast a remote desktop reaches the table. An X client paints on a VNC server's
// X display (DISPLAY, 1920x1080) while bubble-vnc, started here with --trace-pixel, shows it
// in a bubble of the compositor in WAYLAND_DISPLAY and reports when each frame was presented.
// Two scenes: a 64x64 square that changes colour (typing, a cursor), and the whole desktop
// repainted with a new picture every time (video, scrolling). For each: the latency from the
// X server having the change to the compositor presenting it (median, 95th percentile), and
// the changes presented per second while the X client paints as fast as it can.
//
// vnc-bench --bubble-vnc PATH --address HOST::PORT [--samples N] [--seconds S] [--json]
#include <xcb/xcb.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <optional>
#include <poll.h>
#include <signal.h>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace {

uint64_t now_ns() {
    timespec t{};
    clock_gettime(CLOCK_MONOTONIC, &t);
    return uint64_t(t.tv_sec) * 1000000000ull + uint64_t(t.tv_nsec);
}

// bubble-vnc's "presented NS 0xRRGGBB" lines.
class Viewer {
public:
    Viewer(const std::string& program, const std::string& address) {
        int out[2];
        if (pipe(out) != 0) std::exit(1);
        pid_ = fork();
        if (pid_ == 0) {
            dup2(out[1], 1);
            close(out[0]);
            execl(program.c_str(), program.c_str(), address.c_str(), "--trace-pixel", "0,0",
                  static_cast<char*>(nullptr));
            _exit(127);
        }
        close(out[1]);
        fd_ = out[0];
    }
    ~Viewer() {
        kill(pid_, SIGTERM);
        waitpid(pid_, nullptr, 0);
        close(fd_);
    }
    // The next presented frame, or nullopt after timeout_ms.
    std::optional<std::pair<uint64_t, uint32_t>> next(int timeout_ms) {
        const uint64_t until = now_ns() + uint64_t(timeout_ms) * 1000000ull;
        while (true) {
            const size_t nl = buffer_.find('\n');
            if (nl != std::string::npos) {
                const std::string line = buffer_.substr(0, nl);
                buffer_.erase(0, nl + 1);
                unsigned long long t = 0;
                unsigned colour = 0;
                if (std::sscanf(line.c_str(), "presented %llu 0x%x", &t, &colour) == 2)
                    return std::make_pair(uint64_t(t), uint32_t(colour));
                continue;
            }
            const uint64_t now = now_ns();
            if (now >= until) return std::nullopt;
            pollfd p{fd_, POLLIN, 0};
            if (poll(&p, 1, int((until - now) / 1000000ull) + 1) <= 0) continue;
            char chunk[4096];
            const ssize_t n = read(fd_, chunk, sizeof chunk);
            if (n <= 0) return std::nullopt;
            buffer_.append(chunk, size_t(n));
        }
    }

private:
    pid_t pid_ = -1;
    int fd_ = -1;
    std::string buffer_;
};

class Painter {
public:
    explicit Painter(int width, int height)
        : width_(width)
        , height_(height) {
        c_ = xcb_connect(nullptr, nullptr);
        if (xcb_connection_has_error(c_)) {
            std::fprintf(stderr, "vnc-bench: cannot open the X display\n");
            std::exit(2);
        }
        xcb_screen_t* screen = xcb_setup_roots_iterator(xcb_get_setup(c_)).data;
        window_ = xcb_generate_id(c_);
        const uint32_t values[] = {screen->black_pixel, 1};
        xcb_create_window(c_, XCB_COPY_FROM_PARENT, window_, screen->root, 0, 0, uint16_t(width),
                          uint16_t(height), 0, XCB_WINDOW_CLASS_INPUT_OUTPUT, screen->root_visual,
                          XCB_CW_BACK_PIXEL | XCB_CW_OVERRIDE_REDIRECT, values);
        xcb_map_window(c_, window_);
        gc_ = xcb_generate_id(c_);
        xcb_create_gc(c_, gc_, window_, 0, nullptr);
        picture_.resize(size_t(width) * size_t(height));
        sync();
    }
    ~Painter() { xcb_disconnect(c_); }

    void square(uint32_t colour) {
        xcb_change_gc(c_, gc_, XCB_GC_FOREGROUND, &colour);
        const xcb_rectangle_t r{0, 0, 64, 64};
        xcb_poly_fill_rectangle(c_, window_, gc_, 1, &r);
        sync();
    }

    // A new picture over everything: diagonal colour bands that move with the step, the
    // square at the origin in the colour given.
    void whole(uint32_t colour, int step) {
        for (int y = 0; y < height_; ++y)
            for (int x = 0; x < width_; ++x) {
                const uint32_t v = uint32_t((x + 2 * y + 13 * step) & 0xff);
                picture_[size_t(y) * size_t(width_) + size_t(x)] =
                    (x < 64 && y < 64) ? colour : (v << 16) | ((255 - v) << 8) | (v / 2);
            }
        // Bands that fit the core protocol's request limit.
        constexpr int rows = 32;
        for (int y = 0; y < height_; y += rows) {
            const int h = std::min(rows, height_ - y);
            xcb_put_image(c_, XCB_IMAGE_FORMAT_Z_PIXMAP, window_, gc_, uint16_t(width_),
                          uint16_t(h), 0, int16_t(y), 0, 24, uint32_t(width_ * h * 4),
                          reinterpret_cast<const uint8_t*>(&picture_[size_t(y) * size_t(width_)]));
        }
        sync();
    }

private:
    // Returns once the X server has done everything asked so far.
    void sync() { free(xcb_get_input_focus_reply(c_, xcb_get_input_focus(c_), nullptr)); }
    xcb_connection_t* c_;
    xcb_window_t window_ = 0;
    xcb_gcontext_t gc_ = 0;
    int width_, height_;
    std::vector<uint32_t> picture_;
};

struct Figures {
    std::vector<double> latency_ms;
    double presented_per_second = 0, painted_per_second = 0;
    int lost = 0;
};

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, size_t(p * double(v.size() - 1) + 0.5))];
}

template <class Paint> Figures measure(Viewer& viewer, Paint&& paint, int samples, double seconds) {
    Figures f;
    uint32_t colour = 0x102030;
    const auto next_colour = [&] {
        colour = (colour * 1103515245u + 12345u) & 0xffffff;
        return colour | 0x010101; // never black, never the same twice in a row
    };
    for (int i = 0; i < samples; ++i) {
        const uint32_t c = next_colour();
        paint(c, i);
        const uint64_t changed = now_ns();
        bool seen = false;
        while (auto frame = viewer.next(3000)) {
            if (frame->second == c) {
                f.latency_ms.push_back(double(frame->first > changed ? frame->first - changed : 0) /
                                       1e6);
                seen = true;
                break;
            }
        }
        if (!seen) ++f.lost;
    }
    // Painting as fast as the X server takes it; every colour presented counts once.
    std::map<uint32_t, bool> painted;
    size_t presented = 0, count = 0;
    const uint64_t start = now_ns(), end = start + uint64_t(seconds * 1e9);
    while (now_ns() < end) {
        const uint32_t c = next_colour();
        painted[c] = false;
        paint(c, int(++count));
        while (auto frame = viewer.next(0)) {
            auto it = painted.find(frame->second);
            if (it != painted.end() && !it->second && frame->first <= end) {
                it->second = true;
                ++presented;
            }
        }
    }
    while (auto frame = viewer.next(300)) {
        auto it = painted.find(frame->second);
        if (it != painted.end() && !it->second && frame->first <= end) {
            it->second = true;
            ++presented;
        }
    }
    f.presented_per_second = double(presented) / seconds;
    f.painted_per_second = double(count) / seconds;
    return f;
}

} // namespace

int main(int argc, char** argv) {
    std::string program = "bubble-vnc", address;
    int samples = 60;
    double seconds = 5;
    bool json = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--bubble-vnc" && i + 1 < argc)
            program = argv[++i];
        else if (a == "--address" && i + 1 < argc)
            address = argv[++i];
        else if (a == "--samples" && i + 1 < argc)
            samples = std::atoi(argv[++i]);
        else if (a == "--seconds" && i + 1 < argc)
            seconds = std::atof(argv[++i]);
        else if (a == "--json")
            json = true;
        else {
            std::fprintf(stderr, "vnc-bench: unexpected argument '%s'\n", a.c_str());
            return 2;
        }
    }
    if (address.empty() || samples <= 0 || !(seconds > 0)) {
        std::fprintf(stderr, "usage: vnc-bench --bubble-vnc PATH --address HOST::PORT "
                             "[--samples N] [--seconds S] [--json]\n");
        return 2;
    }
    constexpr int width = 1920, height = 1080;
    Painter painter(width, height);
    Viewer viewer(program, address);
    // Until the viewer shows the desktop.
    painter.square(0xff00ff);
    bool ready = false;
    for (int i = 0; i < 100 && !ready; ++i)
        if (auto frame = viewer.next(100)) ready = frame->second == 0xff00ff;
    if (!ready) {
        std::fprintf(stderr, "vnc-bench: bubble-vnc shows nothing\n");
        return 1;
    }
    struct Scene {
        const char* name;
        Figures figures;
    };
    std::vector<Scene> scenes;
    scenes.push_back(
        {"square-64", measure(
                          viewer, [&](uint32_t c, int) { painter.square(c); }, samples, seconds)});
    scenes.push_back(
        {"whole-desktop",
         measure(
             viewer, [&](uint32_t c, int step) { painter.whole(c, step); }, samples, seconds)});
    if (json) std::printf("[");
    for (size_t i = 0; i < scenes.size(); ++i) {
        const Figures& f = scenes[i].figures;
        if (json)
            std::printf("%s{\"desktop\":\"%dx%d\",\"scene\":\"%s\",\"latency_median_ms\":%.2f,"
                        "\"latency_p95_ms\":%.2f,\"lost\":%d,\"presented_per_second\":%.1f,"
                        "\"painted_per_second\":%.1f}",
                        i ? "," : "", width, height, scenes[i].name, percentile(f.latency_ms, 0.5),
                        percentile(f.latency_ms, 0.95), f.lost, f.presented_per_second,
                        f.painted_per_second);
        else
            std::printf("%s on %dx%d: latency median %.2f ms, 95th percentile %.2f ms (%d lost); "
                        "%.1f changes presented a second of %.1f painted\n",
                        scenes[i].name, width, height, percentile(f.latency_ms, 0.5),
                        percentile(f.latency_ms, 0.95), f.lost, f.presented_per_second,
                        f.painted_per_second);
    }
    if (json) std::printf("]\n");
    return 0;
}
