#include "harness.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include <cairo.h>

#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace bubbles::test {

namespace fs = std::filesystem;

void sleep_for(double seconds) {
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
}

bool wait_until(const std::function<bool()>& pred, double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (!pred()) {
        if (std::chrono::steady_clock::now() > end) return false;
        sleep_for(0.02);
    }
    return true;
}

std::string tool(const char* env_name, const char* fallback) {
    // OVERRIDE_NAME wins over NAME, which meson sets: how `make test-asan` runs this suite
    // against the sanitized compositor and bubblectl, the rest as meson gives it.
    for (const std::string& name : {std::string("OVERRIDE_") + env_name, std::string(env_name)})
        if (const char* v = std::getenv(name.c_str()); v && *v) return v;
    return fallback;
}

std::string bubblectl() {
    return tool("BUBBLECTL", "bubblectl");
}

std::string artefact_dir() {
    std::string dir = tool("BUBBLES_ARTEFACTS", "artefacts");
    // Shards of the suite run side by side: each keeps its pictures and logs apart, so that
    // two tests naming a screenshot alike never read each other's.
    if (const char* shard = std::getenv("GTEST_SHARD_INDEX")) dir.append("/shard-").append(shard);
    fs::create_directories(dir);
    return dir;
}

std::string read_text(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

json list_entry(const json& list, uint32_t id) {
    for (const auto& b : list)
        if (b["id"] == id) return b;
    ADD_FAILURE() << "no bubble " << id << " in " << list.dump();
    return json::object();
}

bool write_text(const std::string& path, const std::string& text) {
    std::error_code ec;
    fs::create_directories(fs::path(path).parent_path(), ec);
    std::ofstream out(path);
    out << text;
    return static_cast<bool>(out.flush());
}

namespace {

int log_counter = 0;

} // namespace

Process::Process(const std::string& command, const std::vector<std::string>& env,
                 const std::string& log_prefix) {
    const std::string base =
        log_prefix + "-" + std::to_string(getpid()) + "-" + std::to_string(++log_counter);
    out_path_ = base + ".out";
    err_path_ = base + ".err";
    pid_ = fork();
    if (pid_ == 0) {
        setpgid(0, 0);
        for (const auto& kv : env) putenv(strdup(kv.c_str()));
        const int out = open(out_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int err = open(err_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int in = open("/dev/null", O_RDONLY);
        dup2(in, 0);
        dup2(out, 1);
        dup2(err, 2);
        execl("/bin/sh", "/bin/sh", "-c", command.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    setpgid(pid_, pid_);
}

Process::~Process() {
    if (alive()) {
        signal(SIGTERM);
        if (!wait(3)) {
            signal(SIGKILL);
            wait(3);
        }
    }
    // Whatever the shell left behind in the group goes too.
    kill(-pid_, SIGKILL);
    if (!keep_logs) {
        std::error_code ec;
        fs::remove(out_path_, ec);
        fs::remove(err_path_, ec);
    }
}

bool Process::alive() {
    if (status_) return false;
    int st = 0;
    const pid_t r = waitpid(pid_, &st, WNOHANG);
    if (r == pid_) {
        status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
        return false;
    }
    return r == 0;
}

void Process::signal(int sig) const {
    kill(-pid_, sig);
}

void Process::signal_process(int sig) const {
    kill(pid_, sig);
}

std::optional<int> Process::wait(double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (alive()) {
        if (std::chrono::steady_clock::now() > end) return std::nullopt;
        sleep_for(0.02);
    }
    return status_;
}

std::string Process::out() const {
    return read_text(out_path_);
}
std::string Process::err() const {
    return read_text(err_path_);
}

std::optional<Image> Image::load_png(const std::string& path) {
    cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
    if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
        cairo_surface_destroy(s);
        return std::nullopt;
    }
    cairo_surface_flush(s);
    Image img;
    img.width = cairo_image_surface_get_width(s);
    img.height = cairo_image_surface_get_height(s);
    const int stride = cairo_image_surface_get_stride(s);
    const unsigned char* data = cairo_image_surface_get_data(s);
    img.pixels.resize(static_cast<size_t>(img.width) * img.height);
    for (int y = 0; y < img.height; ++y)
        std::memcpy(&img.pixels[static_cast<size_t>(y) * img.width],
                    data + static_cast<ptrdiff_t>(y) * stride, static_cast<size_t>(img.width) * 4);
    cairo_surface_destroy(s);
    return img;
}

Session::Session(const std::string& config_text, const std::vector<std::string>& args,
                 const std::string& state_dir) {
    char tmpl[] = "/tmp/bubbles-test-XXXXXX";
    runtime_dir = mkdtemp(tmpl);
    chmod(runtime_dir.c_str(), 0700);
    state_home = state_dir.empty() ? runtime_dir + "/state" : state_dir;
    // exec: the process is the compositor itself, not a shell that waits for it, so that a
    // signal reaches it alone and its end is the compositor's.
    std::string command = "exec " + tool("BUBBLES", "bubbles");
    if (!config_text.empty()) {
        config_path = runtime_dir + "/config";
        std::ofstream(config_path) << config_text;
        command += " -c " + config_path;
    }
    for (const auto& a : args) command += " " + a;
    compositor_ = std::make_unique<Process>(command, env(), artefact_dir() + "/bubbles");
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(15);
    while (std::chrono::steady_clock::now() < end && compositor_->alive()) {
        const std::string out = compositor_->out();
        const size_t at = out.find("WAYLAND_DISPLAY=");
        if (at != std::string::npos && out.find('\n', at) != std::string::npos) {
            wayland_display = out.substr(at + 16, out.find('\n', at) - at - 16);
            const size_t x = out.find("DISPLAY=:");
            if (x != std::string::npos) x_display = out.substr(x + 8, out.find('\n', x) - x - 8);
            break;
        }
        sleep_for(0.02);
    }
    if (wayland_display.empty()) {
        // Said here, so that a test that fails for it says why.
        const std::optional<int> status = compositor_->wait(0);
        std::fprintf(stderr, "harness: bubbles did not start: %s\n",
                     status ? ("exited with status " + std::to_string(*status)).c_str()
                            : "no WAYLAND_DISPLAY after 15 s");
    }
}

Session::~Session() {
    // A compositor that died by itself fails the test, whatever the test went on to check.
    if (compositor_ && started() && !may_end_ && !compositor_->alive())
        ADD_FAILURE() << "the compositor died during the test: " << compositor_->err();
    clients_.clear();
    compositor_.reset();
    std::error_code ec;
    fs::remove_all(runtime_dir, ec);
}

std::vector<std::string> Session::env() const {
    std::vector<std::string> e = {
        "XDG_RUNTIME_DIR=" + runtime_dir,
        "WLR_BACKENDS=headless",
        "WLR_RENDERER=pixman",
        "WLR_LIBINPUT_NO_DEVICES=1",
        "XDG_CONFIG_HOME=" + runtime_dir + "/config-home",
        // Nothing installed on this machine is read: no file means the built-in defaults.
        "XDG_CONFIG_DIRS=" + runtime_dir + "/config-dirs",
        "XDG_STATE_HOME=" + state_home,
        "LIBGL_ALWAYS_SOFTWARE=1",
        "GDK_BACKEND=wayland",
        "NO_AT_BRIDGE=1",
    };
    if (!wayland_display.empty()) e.push_back("WAYLAND_DISPLAY=" + wayland_display);
    if (!x_display.empty()) e.push_back("DISPLAY=" + x_display);
    return e;
}

Process& Session::spawn(const std::string& command) {
    clients_.push_back(std::make_unique<Process>(command, env(), artefact_dir() + "/client"));
    return *clients_.back();
}

CommandResult Session::run(const std::string& command, double timeout_seconds) {
    Process p(command, env(), artefact_dir() + "/run");
    p.keep_logs = false;
    CommandResult r;
    if (auto st = p.wait(timeout_seconds)) r.status = *st;
    r.out = p.out();
    r.err = p.err();
    if (compositor_ && started() && !may_end_ && !compositor_->alive())
        ADD_FAILURE() << "the compositor is gone (after '" << command
                      << "'): " << compositor_->err();
    return r;
}

json Session::stats() {
    const CommandResult r = run(bubblectl() + " --json stats", 10);
    const json doc = r.status == 0 ? json::parse(r.out, nullptr, false) : json();
    if (!doc.is_object()) {
        ADD_FAILURE() << "bubblectl stats failed (" << r.status << "): " << r.err << r.out
                      << (compositor_->alive() ? "" : "; the compositor is gone");
        return json::object();
    }
    return doc;
}

bool Session::wait_seat(const std::function<bool(const json&)>& pred, double seconds) {
    return wait_until(
        [&] {
            const json st = stats();
            return st.contains("seat") && pred(st["seat"]);
        },
        seconds);
}

bool Session::wait_modifier(const std::string& modifier, double seconds) {
    return wait_seat(
        [&](const json& seat) {
            const json& mods = seat["modifiers"];
            return std::find(mods.begin(), mods.end(), modifier) != mods.end();
        },
        seconds);
}

CommandResult Session::ctl(const std::string& args, double timeout_seconds) {
    return run(bubblectl() + " " + args, timeout_seconds);
}

json Session::list() {
    const CommandResult r = run(bubblectl() + " list --json", 10);
    // A compositor that cannot answer fails the test here: its silence is no empty table.
    if (r.status != 0) {
        ADD_FAILURE() << "bubblectl list failed (" << r.status << "): " << r.err
                      << (compositor_->alive() ? "" : "; the compositor is gone");
        return json::array();
    }
    const json doc = json::parse(r.out, nullptr, false);
    if (doc.is_discarded() || !doc.is_array()) {
        ADD_FAILURE() << "bubblectl list answered what is no list: " << r.out;
        return json::array();
    }
    return doc;
}

std::optional<json> Session::wait_list(const std::function<bool(const json&)>& pred,
                                       double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    do {
        json l = list();
        if (pred(l)) return l;
        sleep_for(0.1);
    } while (std::chrono::steady_clock::now() < end);
    return std::nullopt;
}

std::optional<json> Session::wait_bubble_where(const std::function<bool(const json&)>& pred,
                                               double seconds) {
    std::optional<json> found;
    wait_list(
        [&](const json& l) {
            for (const auto& b : l)
                if (b["outline"].is_array() && pred(b)) {
                    found = b;
                    return true;
                }
            return false;
        },
        seconds);
    return found;
}

std::optional<json> Session::wait_bubble(const std::string& app_id, double seconds) {
    return wait_bubble_where(
        [&](const json& b) {
            return b["app_id"].get<std::string>().find(app_id) != std::string::npos;
        },
        seconds);
}

std::optional<json> Session::map(uint32_t id, double x, double y) {
    return map_query("map", id, x, y);
}

std::optional<json> Session::map_surface(uint32_t id, double x, double y) {
    return map_query("map-surface", id, x, y);
}

std::optional<json> Session::map_query(const char* command, uint32_t id, double x, double y) {
    std::ostringstream cmd;
    cmd << bubblectl() << " " << command << " " << id << " " << x << " " << y << " --json";
    const CommandResult r = run(cmd.str(), 10);
    if (r.status != 0) return std::nullopt;
    const json doc = json::parse(r.out, nullptr, false);
    if (doc.is_discarded()) return std::nullopt;
    return doc;
}

CommandResult Session::click_at(double x, double y) {
    std::ostringstream steps;
    steps << "move " << std::lround(x) + 1 << " " << std::lround(y) << " move " << std::lround(x)
          << " " << std::lround(y) << " click 272";
    return pointer(steps.str());
}

std::optional<Image> Session::screenshot(const std::string& name) {
    const std::string path = artefact_dir() + "/" + name + ".png";
    const CommandResult r = run("grim '" + path + "'", 20);
    if (r.status != 0) {
        ADD_FAILURE() << "grim failed (" << r.status << "): " << r.err
                      << (compositor_->alive() ? "" : "; the compositor is gone");
        return std::nullopt;
    }
    return Image::load_png(path);
}

std::optional<Image> Session::settled_screenshot(const std::string& name, double seconds) {
    std::optional<Image> last = screenshot(name);
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
        sleep_for(0.4);
        std::optional<Image> next = screenshot(name);
        if (last && next && last->pixels == next->pixels) return next;
        last = std::move(next);
    }
    // A screen still changing is not the picture the test means to read.
    ADD_FAILURE() << "the screen did not settle within " << seconds << " s (" << name << ")";
    return last;
}

CommandResult Session::pointer(const std::string& steps) {
    std::ostringstream cmd;
    cmd << tool("POINTER_SCRIPT", "pointer-script") << " " << table_width << " " << table_height
        << " " << steps;
    return run(cmd.str(), 10);
}

void Session::move_pointer(double x, double y) {
    std::ostringstream steps;
    steps << "move " << std::lround(x) << " " << std::lround(y);
    pointer(steps.str());
}

void Session::click(int button) {
    pointer("click " + std::to_string(button));
}

std::vector<Point> polygon_of(const json& points) {
    std::vector<Point> out;
    for (const auto& p : points) out.emplace_back(p[0].get<double>(), p[1].get<double>());
    return out;
}

bool polygon_contains(const std::vector<Point>& poly, double x, double y) {
    bool inside = false;
    for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        const auto [xi, yi] = poly[i];
        const auto [xj, yj] = poly[j];
        if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi) inside = !inside;
    }
    return inside;
}

double distance_to_polygon(const std::vector<Point>& poly, double x, double y) {
    double best = INFINITY;
    for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
        const auto [ax, ay] = poly[j];
        const auto [bx, by] = poly[i];
        const double dx = bx - ax, dy = by - ay;
        const double len2 = dx * dx + dy * dy;
        double t = len2 > 0 ? ((x - ax) * dx + (y - ay) * dy) / len2 : 0;
        t = std::clamp(t, 0.0, 1.0);
        best = std::min(best, std::hypot(ax + t * dx - x, ay + t * dy - y));
    }
    return best;
}

Point pose_apply(const json& pose, double x, double y) {
    const double s = pose["scale"].get<double>(), a = pose["rotation"].get<double>();
    const double c = std::cos(a) * s, sn = std::sin(a) * s;
    return {c * x - sn * y + pose["x"].get<double>(), sn * x + c * y + pose["y"].get<double>()};
}

Point centroid_table(const json& bubble) {
    double cx = 0, cy = 0;
    for (const auto& p : bubble["shape"]) cx += p[0].get<double>(), cy += p[1].get<double>();
    const double n = static_cast<double>(bubble["shape"].size());
    return pose_apply(bubble["pose"], cx / n, cy / n);
}

Point shown_at(Session& s, uint32_t id, double x, double y) {
    const auto p = s.map_surface(id, x, y);
    if (!p || !p->is_object() || !(*p)["x"].is_number()) {
        ADD_FAILURE() << "window point " << x << "," << y << " does not show";
        return {0, 0};
    }
    return {(*p)["x"].get<double>(), (*p)["y"].get<double>()};
}

std::string path_steps(Point from, Point to, int steps) {
    std::ostringstream out;
    for (int i = 0; i <= steps; ++i) {
        const double t = static_cast<double>(i) / steps;
        out << "move " << std::lround(from.first + (to.first - from.first) * t) << " "
            << std::lround(from.second + (to.second - from.second) * t) << " ";
    }
    return out.str();
}

std::optional<Point> last_eventdemo_motion(const std::string& log) {
    static const std::regex re(R"(motion time: \d+, x: ([-0-9.]+), y: ([-0-9.]+))");
    std::optional<Point> last;
    for (std::sregex_iterator it(log.begin(), log.end(), re), stop; it != stop; ++it)
        last = Point{std::stod((*it)[1]), std::stod((*it)[2])};
    return last;
}

std::map<std::string, GtkButtonBox> gtk_buttons_of(const std::string& out) {
    std::map<std::string, GtkButtonBox> buttons;
    std::istringstream in(out);
    std::string word;
    while (in >> word) {
        if (word != "button") continue;
        std::string name;
        GtkButtonBox b;
        in >> name >> b.x >> b.y >> b.w >> b.h;
        buttons[name] = b;
    }
    return buttons;
}

std::optional<Point> eventdemo_motion(Process& demo, double x, double y, double tolerance,
                                      double seconds) {
    std::optional<Point> last;
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    do {
        last = last_eventdemo_motion(demo.out());
        if (last && std::abs(last->first - x) <= tolerance &&
            std::abs(last->second - y) <= tolerance)
            break;
        sleep_for(0.05);
    } while (std::chrono::steady_clock::now() < end);
    return last;
}

} // namespace bubbles::test
