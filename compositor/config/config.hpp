// The user's configuration: one directive a line, `name value...`, `#` starts a comment.
// A line-based format (as sway's) rather than TOML because a bad line must be reported with
// its file and line and skipped while every other line still applies; a TOML parser rejects
// the whole file at its first error.
#pragma once

#include "compositor/config/binding.hpp"
#include "compositor/config/input_settings.hpp"

#include <optional>
#include <string>
#include <vector>

namespace bubbles {

struct KeyboardConfig {
    std::string layout, variant, options, model;
    int repeat_rate = 25;   // keys per second
    int repeat_delay = 600; // milliseconds
};

// The layout engine's settings (see bubbles(5)).
struct LayoutConfig {
    bool enabled = true;
    bool auto_fit = false;       // a bubble with no room shrinks to fit
    double damping = 3;          // 1/s
    double margin = 8;           // table pixels kept clear around obstacles
    double bond_length = 40;     // pixels between grouped bubbles' outlines
    double bond_frequency = 1.5; // Hz
    double bond_damping = 0.8;   // damping ratio
};

// The sensing thread's settings (see bubbles(5)): which camera looks at the table and how the
// projected stripes look to it.
struct SensingSettings {
    std::string camera;            // empty: no sensing
    std::string calibration;       // a bubbles-sense calibration file; empty: none
    double stripe_period = 8;      // camera pixels
    double stripe_orientation = 0; // degrees; 0: the intensity varies along x
    double phase = 0;              // radians of stripe shift that make an obstacle; 0: off
    double threshold = 0.4;        // response below this fraction of free surface's: obstacle
    // Who projects the stripes: an external projector, or the compositor: in pattern frames
    // interleaved with the picture, or in every frame while scanning (at pattern_rate a
    // second, pattern_period output pixels).
    enum class Pattern { external, interleaved, scan } pattern = Pattern::external;
    double pattern_period = 24, pattern_rate = 15;
    double camera_rate = 30; // frames a second of video files and image sequences
    bool scan = true;        // off: the camera serves the lasers alone, no obstacle mask
    // Laser pointers (see bubbles(5)): how the second button shows, how many frames a track
    // may miss, and the optional One Euro smoothing.
    enum class Trigger { blink, colour, both } laser_trigger = Trigger::both;
    int laser_blink_off = 3, laser_blink_on = 3; // frames at the camera's rate
    int laser_lost_frames = 10;
    bool laser_smoothing = false;
    double laser_min_cutoff = 1.0, laser_beta = 0.007;
    bool operator==(const SensingSettings&) const = default;
};

// An `output` directive's settings for one output, by its name (HDMI-A-1, HEADLESS-1);
// what is not given is left as the output has it.
struct OutputSettings {
    std::string name;
    std::optional<int> width, height; // a mode
    std::optional<double> refresh;    // Hz
    std::optional<double> scale;
    std::optional<int> transform; // as wl_output_transform: 0 normal ... 7 flipped-270
    std::optional<int> x, y;      // its place in the layout
    std::optional<bool> enabled;
};

struct Config {
    KeyboardConfig keyboard;
    std::string focus_shape = "blob"; // a demo shape name or `rect`
    double V_delta = 0.12;
    // The potential field's nodes across and down for each bubble: fewer solve faster and
    // warp coarser (a slow machine, many bubbles).
    int field_columns = 100, field_rows = 75;
    uint32_t background = 0xff202830; // ARGB
    // What a locked output shows where the locker draws nothing (it went, or has no surface
    // there yet).
    uint32_t lock_colour = 0xff000000;
    int headless_width = 1920, headless_height = 1080;
    bool xwayland = true;
    // When the last bubble of a client is deleted: ask the client to close, or keep it
    // running, hidden.
    bool close_with_last_bubble = true;
    // Which saved layout a returning app gets: the one of the same app_id and title, or of
    // the same app_id whatever its title now (terminals put their directory in the title).
    bool restore_by_title = true;
    // A pointer resting at a bubble's outer edge scrolls its content (paper 6.4): after
    // dwelling there this long, easing in to this many content pixels a second.
    bool edge_scroll = true;
    double edge_scroll_dwell = 0.8;
    // A press held still this long shows the pie menu; a mark made quicker never draws it.
    int menu_delay_ms = 300;
    double edge_scroll_speed = 400;
    // The cursor theme and its size (empty, none: XCURSOR_THEME and XCURSOR_SIZE as bubbles
    // was started with, else the default theme at 24).
    std::string cursor_theme;
    std::optional<int> cursor_size;
    LayoutConfig layout;
    SensingSettings sensing;
    // Each laser a pointer of the one seat, or a wl_seat of its own (several people clicking
    // into several apps at once).
    bool laser_own_seats = false;
    std::vector<std::string> autostart;
    // The only programs (real paths) that may bind the privileged globals; empty: every
    // client that is not sandboxed may.
    std::vector<std::string> privileged_clients;
    // Outputs by name; settings of later lines for the same output add to earlier ones.
    std::vector<OutputSettings> outputs;
    const OutputSettings* output_named(const std::string& name) const;
    // libinput settings by the devices they are for, in the order first named.
    std::vector<InputSettings> inputs;
    // Key bindings; a later `bind` of the same keys replaces an earlier one.
    std::vector<Binding> bindings;

    struct Problem {
        std::string file;
        int line = 0;
        std::string message;
        std::string text() const;
    };
    std::vector<Problem> problems; // lines that were skipped
    std::string source;            // the file read, or "built-in defaults"
    // The file `-c` named (nullopt: found by the XDG search): a reload reads the same one,
    // or searches again, so that a file written after start is found.
    std::optional<std::string> requested_path;

    // Parses text as if it were the file `name`.
    static Config parse(const std::string& text, const std::string& name);
    // $XDG_CONFIG_HOME/bubbles/config (else ~/.config/bubbles/config), else bubbles/config in
    // each of $XDG_CONFIG_DIRS (else /etc/xdg), else the one installed with the program;
    // when none exists, the configuration that is installed, as built in.
    static Config load(const std::optional<std::string>& explicit_path);
    static Config defaults();
    static std::optional<std::string> find_file();
};

} // namespace bubbles
