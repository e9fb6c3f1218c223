// Runs the real compositor headless (pixman) with real clients, for the integration tests:
// processes in their own process groups, a private XDG_RUNTIME_DIR per session, bubblectl
// for the compositor's state, grim for screenshots.
#pragma once

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <sys/types.h>
#include <vector>

namespace bubbles::test {

using nlohmann::json;

struct CommandResult {
    int status = -1; // exit status, or -1 when it did not finish in time
    std::string out, err;
};

class Process {
public:
    Process(const std::string& command, const std::vector<std::string>& env,
            const std::string& log_prefix);
    ~Process();
    Process(const Process&) = delete;
    Process& operator=(const Process&) = delete;

    pid_t pid() const { return pid_; }
    bool alive();
    // To the process's whole group (what it started too), or to the process alone.
    void signal(int sig) const;
    void signal_process(int sig) const;
    // Waits for the process to end; its exit status, or nullopt after the timeout.
    std::optional<int> wait(double seconds);
    std::string out() const;
    std::string err() const;
    // The logs are deleted with the process (short commands), or kept as artefacts.
    bool keep_logs = true;

private:
    pid_t pid_ = -1;
    std::optional<int> status_;
    std::string out_path_, err_path_;
};

// A picture: 32-bit ARGB pixels read from a PNG.
struct Image {
    int width = 0, height = 0;
    std::vector<uint32_t> pixels;
    uint32_t at(int x, int y) const {
        return pixels[static_cast<size_t>(y) * width + x] & 0xffffffu;
    }
    bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
    static std::optional<Image> load_png(const std::string& path);
};

class Session {
public:
    // Starts bubbles with the given configuration text (none when empty) and extra args.
    explicit Session(const std::string& config_text = "", const std::vector<std::string>& args = {},
                     const std::string& state_dir = "");
    ~Session();

    bool started() const { return !wayland_display.empty(); }
    // The test ends the compositor itself from here on (a kill, bubblectl exit): its end is
    // then no failure. Otherwise every command run and the session's end check that it lives.
    void compositor_may_end() { may_end_ = true; }
    Process& compositor() { return *compositor_; }
    // A client (or any command) in the session's environment.
    Process& spawn(const std::string& command);
    CommandResult run(const std::string& command, double timeout_seconds = 20);

    // bubblectl with these arguments, in the session.
    CommandResult ctl(const std::string& args, double timeout_seconds = 20);
    json list();
    // bubblectl stats; a compositor that cannot answer fails the test.
    json stats();
    // Polls until pred holds for the seat's part of the stats ("modifiers", "grab").
    bool wait_seat(const std::function<bool(const json&)>& pred, double seconds = 10);
    // Until the seat's keyboard holds the modifier ("logo", "shift", "ctrl", "alt").
    bool wait_modifier(const std::string& modifier, double seconds = 10);
    // Polls until pred holds for the bubble list, or the timeout passes.
    std::optional<json> wait_list(const std::function<bool(const json&)>& pred,
                                  double seconds = 15);
    // The first bubble whose app_id contains app_id, once it has a warp (waits for it).
    std::optional<json> wait_bubble(const std::string& app_id, double seconds = 15);
    // The first bubble for which pred holds, once it has a warp (waits for it).
    std::optional<json> wait_bubble_where(const std::function<bool(const json&)>& pred,
                                          double seconds = 15);
    std::optional<json> map(uint32_t id, double x, double y);
    // The other direction: a point of the bubble's main surface to the table.
    std::optional<json> map_surface(uint32_t id, double x, double y);
    // Moves the pointer onto the table point (from its neighbour, so that the client gets a
    // motion event) and clicks the left button.
    CommandResult click_at(double x, double y);
    // A screenshot through grim, kept as a test artefact.
    std::optional<Image> screenshot(const std::string& name);
    // Waits until a screenshot stops changing (the clients have drawn).
    std::optional<Image> settled_screenshot(const std::string& name, double seconds = 10);
    // Runs steps of pointer-script (a virtual pointer): "move X Y click 272".
    CommandResult pointer(const std::string& steps);
    // Moves the pointer with the virtual-pointer protocol to a table point.
    void move_pointer(double x, double y);
    void click(int button = 0x110);

    std::vector<std::string> env() const;
    std::string runtime_dir, wayland_display, x_display, config_path;
    std::string state_home; // XDG_STATE_HOME: in the runtime directory, or the one given
    int table_width = 1920, table_height = 1080;

private:
    std::optional<json> map_query(const char* command, uint32_t id, double x, double y);
    std::unique_ptr<Process> compositor_;
    std::vector<std::unique_ptr<Process>> clients_;
    bool may_end_ = false;
};

// The directory where screenshots and logs are kept.
std::string artefact_dir();
// A file's whole text (empty when it cannot be read).
std::string read_text(const std::string& path);
// The entry of bubble `id` in a bubblectl list; a failure, and an empty object, when it is
// not there.
json list_entry(const json& list, uint32_t id);
// Writes a file, with the directories it goes in; false when it cannot.
bool write_text(const std::string& path, const std::string& text);
std::string tool(const char* env_name, const char* fallback);
// The bubblectl the tests run (BUBBLECTL, or the one on the PATH).
std::string bubblectl();

// Geometry on the table, for checking screenshots against outlines.
using Point = std::pair<double, double>;
std::vector<Point> polygon_of(const json& points);
bool polygon_contains(const std::vector<Point>& poly, double x, double y);
double distance_to_polygon(const std::vector<Point>& poly, double x, double y);
// A pose applied to a content point, as the compositor does (scale, rotation, translation).
Point pose_apply(const json& pose, double x, double y);
// Where the mean of a listed bubble's shape points lies on the table.
Point centroid_table(const json& bubble);
// Where a point of the bubble's window shows on the table (bubblectl map-surface); a
// failure of the test, and 0,0, when it does not show.
Point shown_at(Session& s, uint32_t id, double x, double y);

void sleep_for(double seconds);
// Polls pred every 20 ms until it holds (true) or the time is up (false).
bool wait_until(const std::function<bool()>& pred, double seconds);

// pointer-script steps that move the pointer from one table point to another in `steps`
// even motions, as a hand does ("move X Y move X Y ...").
std::string path_steps(Point from, Point to, int steps);

// The last pointer motion weston-eventdemo (--log-motion) printed in the log as it is.
std::optional<Point> last_eventdemo_motion(const std::string& log);

// The buttons tests/clients/gtk_buttons.c reported ("button NAME X Y W H": the centre and
// size of each in window coordinates), by name.
struct GtkButtonBox {
    double x = 0, y = 0, w = 0, h = 0;
};
std::map<std::string, GtkButtonBox> gtk_buttons_of(const std::string& out);

// The last pointer motion weston-eventdemo (--log-motion) printed, waiting until it is near
// (x, y) or the time is up.
std::optional<Point> eventdemo_motion(Process& demo, double x, double y, double tolerance = 0.02,
                                      double seconds = 3);

} // namespace bubbles::test
