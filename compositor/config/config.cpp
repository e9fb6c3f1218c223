#include "config.hpp"

#include "default_config.hpp"

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <map>
#include <sstream>

namespace bubbles {

std::string Config::Problem::text() const {
    return file + ":" + std::to_string(line) + ": " + message;
}

namespace {

std::vector<std::string> split_words(const std::string& line) {
    std::vector<std::string> words;
    std::istringstream in(line);
    std::string w;
    while (in >> w) words.push_back(w);
    return words;
}

std::string rest_after_first_word(const std::string& line) {
    const size_t start = line.find_first_not_of(" \t");
    const size_t gap = line.find_first_of(" \t", start);
    if (gap == std::string::npos) return {};
    const size_t rest = line.find_first_not_of(" \t", gap);
    if (rest == std::string::npos) return {};
    size_t end = line.find_last_not_of(" \t\r");
    return line.substr(rest, end - rest + 1);
}

template <typename T> std::optional<T> parse_number(const std::string& s) {
    T v{};
    const char* end = s.data() + s.size();
    auto [p, ec] = std::from_chars(s.data(), end, v);
    if (ec != std::errc() || p != end) return std::nullopt;
    return v;
}

// A line that starts with '#' is a comment, and so is the rest of a line from a '#' that
// follows a blank and is followed by one, outside quotes: `background #202830` keeps its
// colour and `exec sh -c 'echo # x'` its command.
std::string strip_comment(const std::string& line) {
    const size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') return {};
    char quote = 0;
    for (size_t i = first + 1; i < line.size(); ++i) {
        const char ch = line[i];
        if (quote) {
            if (ch == quote) quote = 0;
            continue;
        }
        if (ch == '\'' || ch == '"') {
            quote = ch;
            continue;
        }
        const bool after_blank = line[i - 1] == ' ' || line[i - 1] == '\t';
        const bool before_blank = i + 1 == line.size() || line[i + 1] == ' ' || line[i + 1] == '\t';
        if (ch == '#' && after_blank && before_blank) return line.substr(0, i);
    }
    return line;
}

using Words = std::vector<std::string>;
// Returns an error message, empty on success.
using Directive = std::function<std::string(Config&, const Words&, const std::string& rest)>;

std::string want_args(const Words& w, size_t n) {
    if (w.size() - 1 != n)
        return "'" + w[0] + "' takes " + std::to_string(n) + " argument" + (n == 1 ? "" : "s");
    return {};
}

std::string int_in(const Words& w, int lo, int hi, int& out) {
    if (auto e = want_args(w, 1); !e.empty()) return e;
    auto v = parse_number<int>(w[1]);
    if (!v || *v < lo || *v > hi)
        return "'" + w[0] + "' wants a whole number from " + std::to_string(lo) + " to " +
               std::to_string(hi) + ", not '" + w[1] + "'";
    out = *v;
    return {};
}

// A keyboard setting that is one word (an XKB layout, variant, option list or model).
Directive keyboard_word(std::string KeyboardConfig::*field) {
    return [field](Config& c, const Words& w, const std::string&) {
        if (auto e = want_args(w, 1); !e.empty()) return e;
        c.keyboard.*field = w[1];
        return std::string();
    };
}

// A setting that is one of two words.
Directive either(std::function<bool&(Config&)> field, std::string yes, std::string no) {
    return [=](Config& c, const Words& w, const std::string&) {
        if (auto e = want_args(w, 1); !e.empty()) return e;
        if (w[1] != yes && w[1] != no)
            return "'" + w[0] + "' wants " + yes + " or " + no + ", not '" + w[1] + "'";
        field(c) = w[1] == yes;
        return std::string();
    };
}

// A setting that is one of a few words, each standing for a value of an enum.
template <typename Enum>
Directive one_of(Enum SensingSettings::*field, std::vector<std::pair<std::string, Enum>> words) {
    return [=](Config& c, const Words& w, const std::string&) {
        if (auto e = want_args(w, 1); !e.empty()) return e;
        for (const auto& [word, value] : words)
            if (w[1] == word) {
                c.sensing.*field = value;
                return std::string();
            }
        std::string choices;
        for (size_t i = 0; i < words.size(); ++i)
            choices += (i == 0 ? "" : i + 1 == words.size() ? " or " : ", ") + words[i].first;
        return "'" + w[0] + "' wants " + choices + ", not '" + w[1] + "'";
    };
}

// A colour #rrggbb, opaque.
Directive colour(uint32_t Config::*field, const char* name) {
    return [field, name](Config& c, const Words& w, const std::string&) {
        if (auto e = want_args(w, 1); !e.empty()) return e;
        const std::string& v = w[1];
        const std::string wants =
            std::string("'") + name + "' wants a colour #rrggbb, not '" + v + "'";
        if (v.size() != 7 || v[0] != '#') return wants;
        uint32_t value = 0;
        auto [p, ec] = std::from_chars(v.data() + 1, v.data() + v.size(), value, 16);
        if (ec != std::errc() || p != v.data() + v.size()) return wants;
        c.*field = 0xff000000u | value;
        return std::string();
    };
}

Directive on_off(bool Config::*field) {
    return either([field](Config& c) -> bool& { return c.*field; }, "on", "off");
}

Directive on_off(bool LayoutConfig::*field) {
    return either([field](Config& c) -> bool& { return c.layout.*field; }, "on", "off");
}

// A number from lo to hi, wherever in the configuration it goes.
Directive number_in(std::function<double&(Config&)> field, double lo, double hi) {
    return [=](Config& c, const Words& w, const std::string&) {
        if (auto e = want_args(w, 1); !e.empty()) return e;
        char* end = nullptr;
        const double v = std::strtod(w[1].c_str(), &end);
        if (end != w[1].c_str() + w[1].size() || !(v >= lo && v <= hi)) {
            std::ostringstream m;
            m << std::fixed << std::setprecision(0);
            const auto write = [&](double x) {
                // Whole numbers as such (1000000, not 1e+06), fractions as written.
                if (x != std::floor(x)) m << std::defaultfloat << std::setprecision(6);
                m << x << std::fixed << std::setprecision(0);
            };
            m << "'" << w[0] << "' wants a number from ";
            write(lo);
            m << " to ";
            write(hi);
            m << ", not '" << w[1] << "'";
            return m.str();
        }
        field(c) = v;
        return std::string();
    };
}

Directive number_in(double LayoutConfig::*field, double lo, double hi) {
    return number_in([field](Config& c) -> double& { return c.layout.*field; }, lo, hi);
}

Directive number_in(double SensingSettings::*field, double lo, double hi) {
    return number_in([field](Config& c) -> double& { return c.sensing.*field; }, lo, hi);
}

// WIDTHxHEIGHT, each from 64 to 16384; nothing is set unless both are good.
bool parse_size(const std::string& v, int& width, int& height) {
    const size_t x = v.find('x');
    if (x == std::string::npos) return false;
    const int w = parse_number<int>(v.substr(0, x)).value_or(0);
    const int h = parse_number<int>(v.substr(x + 1)).value_or(0);
    if (w < 64 || h < 64 || w > 16384 || h > 16384) return false;
    width = w;
    height = h;
    return true;
}

// output NAME SETTING... : mode WxH[@Hz], scale S, transform T, position X,Y, enable,
// disable. The whole line applies or, at its first bad setting, none of it.
std::string parse_output(Config& c, const Words& w, const std::string&) {
    if (w.size() < 3)
        return "'output' wants NAME and a setting (mode, scale, transform, position, "
               "enable or disable)";
    OutputSettings o;
    for (size_t i = 2; i < w.size(); ++i) {
        const std::string& key = w[i];
        const bool has_value = i + 1 < w.size();
        if (key == "enable" || key == "disable") {
            o.enabled = key == "enable";
        } else if (key == "mode" && has_value) {
            const std::string& v = w[++i];
            const size_t at = v.find('@');
            std::optional<double> hz;
            if (at != std::string::npos) {
                std::string rate = v.substr(at + 1);
                if (rate.size() > 2 && rate.substr(rate.size() - 2) == "Hz")
                    rate.resize(rate.size() - 2);
                hz = parse_number<double>(rate);
                if (!hz || *hz <= 0 || *hz > 1000)
                    return "'output' mode wants WIDTHxHEIGHT[@HZ], not '" + v + "'";
            }
            int wd = 0, ht = 0;
            if (!parse_size(v.substr(0, at), wd, ht))
                return "'output' mode wants WIDTHxHEIGHT[@HZ] (64 to 16384), not '" + v + "'";
            o.width = wd;
            o.height = ht;
            o.refresh = hz;
        } else if (key == "scale" && has_value) {
            const auto v = parse_number<double>(w[++i]);
            if (!v || *v < 0.25 || *v > 10)
                return "'output' scale wants a number from 0.25 to 10, not '" + w[i] + "'";
            o.scale = *v;
        } else if (key == "transform" && has_value) {
            static const char* names[] = {"normal",  "90",         "180",         "270",
                                          "flipped", "flipped-90", "flipped-180", "flipped-270"};
            const std::string& v = w[++i];
            for (int k = 0; k < 8; ++k)
                if (v == names[k]) o.transform = k;
            if (!o.transform)
                return "'output' transform wants normal, 90, 180, 270, flipped, flipped-90, "
                       "flipped-180 or flipped-270, not '" +
                       v + "'";
        } else if (key == "position" && has_value) {
            const std::string& v = w[++i];
            const size_t comma = v.find(',');
            const auto px = parse_number<int>(v.substr(0, comma));
            const auto py =
                comma == std::string::npos ? std::nullopt : parse_number<int>(v.substr(comma + 1));
            if (!px || !py) return "'output' position wants X,Y, not '" + v + "'";
            o.x = *px;
            o.y = *py;
        } else if (key == "mode" || key == "scale" || key == "transform" || key == "position") {
            return "'output' " + key + " wants a value";
        } else {
            return "'output' does not know '" + key +
                   "' (mode, scale, transform, position, enable, disable)";
        }
    }
    o.name = w[1];
    auto it = std::find_if(c.outputs.begin(), c.outputs.end(),
                           [&](const OutputSettings& x) { return x.name == o.name; });
    if (it == c.outputs.end()) {
        c.outputs.push_back(o);
        return {};
    }
    if (o.width) it->width = o.width, it->height = o.height, it->refresh = o.refresh;
    if (o.scale) it->scale = o.scale;
    if (o.transform) it->transform = o.transform;
    if (o.x) it->x = o.x, it->y = o.y;
    if (o.enabled) it->enabled = o.enabled;
    return {};
}

const std::map<std::string, Directive>& directives() {
    static const std::map<std::string, Directive> table = {
        {"keyboard-layout", keyboard_word(&KeyboardConfig::layout)},
        {"keyboard-variant", keyboard_word(&KeyboardConfig::variant)},
        {"keyboard-options", keyboard_word(&KeyboardConfig::options)},
        {"keyboard-model", keyboard_word(&KeyboardConfig::model)},
        {"repeat-rate",
         [](Config& c, const Words& w, const std::string&) {
             return int_in(w, 0, 1000, c.keyboard.repeat_rate);
         }},
        {"repeat-delay",
         [](Config& c, const Words& w, const std::string&) {
             return int_in(w, 1, 10000, c.keyboard.repeat_delay);
         }},
        {"menu-delay",
         [](Config& c, const Words& w, const std::string&) {
             return int_in(w, 0, 10000, c.menu_delay_ms);
         }},
        {"focus-shape",
         [](Config& c, const Words& w, const std::string&) {
             if (auto e = want_args(w, 1); !e.empty()) return e;
             static const char* names[] = {"blob", "kidney", "star", "rect"};
             for (const char* n : names)
                 if (w[1] == n) {
                     c.focus_shape = w[1];
                     return std::string();
                 }
             return "unknown focus shape '" + w[1] + "' (blob, kidney, star or rect)";
         }},
        {"vdelta", number_in([](Config& c) -> double& { return c.V_delta; }, 1e-4, 1e6)},
        {"warp-field",
         [](Config& c, const Words& w, const std::string&) {
             if (auto e = want_args(w, 2); !e.empty()) return e;
             const auto columns = parse_number<int>(w[1]), rows = parse_number<int>(w[2]);
             if (!columns || !rows || *columns < 16 || *rows < 12 || *columns > 400 || *rows > 300)
                 return "'warp-field' wants COLUMNS ROWS (16 to 400, 12 to 300), not '" + w[1] +
                        " " + w[2] + "'";
             c.field_columns = *columns;
             c.field_rows = *rows;
             return std::string();
         }},
        {"background", colour(&Config::background, "background")},
        {"lock-colour", colour(&Config::lock_colour, "lock-colour")},
        {"headless-size",
         [](Config& c, const Words& w, const std::string&) {
             if (auto e = want_args(w, 1); !e.empty()) return e;
             if (!parse_size(w[1], c.headless_width, c.headless_height))
                 return "'headless-size' wants WIDTHxHEIGHT (64 to 16384), not '" + w[1] + "'";
             return std::string();
         }},
        {"xwayland", on_off(&Config::xwayland)},
        {"last-bubble",
         either([](Config& c) -> bool& { return c.close_with_last_bubble; }, "close", "hide")},
        {"layout", on_off(&LayoutConfig::enabled)},
        {"auto-fit", on_off(&LayoutConfig::auto_fit)},
        {"layout-damping", number_in(&LayoutConfig::damping, 0, 100)},
        {"obstacle-margin", number_in(&LayoutConfig::margin, 0, 200)},
        {"bond-length", number_in(&LayoutConfig::bond_length, 0, 2000)},
        {"bond-stiffness", number_in(&LayoutConfig::bond_frequency, 0.05, 20)},
        {"bond-damping", number_in(&LayoutConfig::bond_damping, 0, 10)},
        {"edge-scroll", on_off(&Config::edge_scroll)},
        {"edge-scroll-dwell", number_in([](Config& c) -> double& { return c.edge_scroll_dwell; }, 0, 10)},
        {"edge-scroll-speed", number_in([](Config& c) -> double& { return c.edge_scroll_speed; }, 1, 20000)},
        {"cursor-theme",
         [](Config& c, const Words& w, const std::string&) {
             if (w.size() < 2 || w.size() > 3) return std::string("'cursor-theme' wants NAME [SIZE]");
             if (w.size() == 3) {
                 const auto size = parse_number<int>(w[2]);
                 if (!size || *size < 8 || *size > 256)
                     return "'cursor-theme' wants a size from 8 to 256, not '" + w[2] + "'";
                 c.cursor_size = *size;
             }
             c.cursor_theme = w[1];
             return std::string();
         }},
        {"sensing-camera",
         [](Config& c, const Words& w, const std::string&) {
             if (auto e = want_args(w, 1); !e.empty()) return e;
             c.sensing.camera = w[1] == "off" ? "" : w[1];
             return std::string();
         }},
        {"sensing-calibration",
         [](Config& c, const Words& w, const std::string&) {
             if (auto e = want_args(w, 1); !e.empty()) return e;
             c.sensing.calibration = w[1] == "none" ? "" : w[1];
             return std::string();
         }},
        {"sensing-pattern",
         one_of(&SensingSettings::pattern, {{"external", SensingSettings::Pattern::external},
                                            {"interleaved", SensingSettings::Pattern::interleaved},
                                            {"scan", SensingSettings::Pattern::scan}})},
        {"sensing-pattern-period", number_in(&SensingSettings::pattern_period, 2, 1000)},
        {"sensing-pattern-rate", number_in(&SensingSettings::pattern_rate, 1, 60)},
        {"sensing-stripe-period", number_in(&SensingSettings::stripe_period, 2, 1000)},
        {"sensing-stripe-orientation", number_in(&SensingSettings::stripe_orientation, -360, 360)},
        {"sensing-phase", number_in(&SensingSettings::phase, 0, 3.1416)},
        {"sensing-threshold", number_in(&SensingSettings::threshold, 0.01, 1)},
        {"sensing-camera-rate", number_in(&SensingSettings::camera_rate, 1, 1000)},
        {"sensing-scan", either([](Config& c) -> bool& { return c.sensing.scan; }, "on", "off")},
        {"laser-seats",
         either([](Config& c) -> bool& { return c.laser_own_seats; }, "own", "shared")},
        {"laser-trigger",
         one_of(&SensingSettings::laser_trigger, {{"blink", SensingSettings::Trigger::blink},
                                                  {"colour", SensingSettings::Trigger::colour},
                                                  {"both", SensingSettings::Trigger::both}})},
        {"laser-blink",
         [](Config& c, const Words& w, const std::string&) {
             if (auto e = want_args(w, 2); !e.empty()) return e;
             const auto off = parse_number<int>(w[1]), on = parse_number<int>(w[2]);
             if (!off || !on || *off < 2 || *off > 30 || *on < 1 || *on > 30)
                 return "'laser-blink' wants OFF ON frames (OFF 2 to 30, ON 1 to 30), not '" +
                        w[1] + " " + w[2] + "'";
             c.sensing.laser_blink_off = *off;
             c.sensing.laser_blink_on = *on;
             return std::string();
         }},
        {"laser-lost-frames",
         [](Config& c, const Words& w, const std::string&) {
             return int_in(w, 1, 1000, c.sensing.laser_lost_frames);
         }},
        {"laser-smoothing",
         [](Config& c, const Words& w, const std::string&) {
             if (w.size() == 2 && (w[1] == "off" || w[1] == "on")) {
                 c.sensing.laser_smoothing = w[1] == "on";
                 return std::string();
             }
             const auto cutoff = w.size() == 4 ? parse_number<double>(w[2]) : std::nullopt;
             const auto beta = w.size() == 4 ? parse_number<double>(w[3]) : std::nullopt;
             if (w.size() != 4 || w[1] != "on" || !cutoff || !beta || *cutoff <= 0 ||
                 *cutoff > 100 || *beta < 0 || *beta > 10)
                 return std::string("'laser-smoothing' wants off, on, or on MIN-CUTOFF BETA "
                                    "(Hz above 0 to 100, 0 to 10)");
             c.sensing.laser_smoothing = true;
             c.sensing.laser_min_cutoff = *cutoff;
             c.sensing.laser_beta = *beta;
             return std::string();
         }},
        {"restore-match", either([](Config& c) -> bool& { return c.restore_by_title; },
                                 "app-id-and-title", "app-id")},
        {"output", parse_output},
        {"input",
         [](Config& c, const Words& w, const std::string&) {
             auto parsed = parse_input_settings(Words(w.begin() + 1, w.end()));
             if (auto* error = std::get_if<std::string>(&parsed)) return *error;
             const InputSettings& s = std::get<InputSettings>(parsed);
             auto it = std::find_if(c.inputs.begin(), c.inputs.end(),
                                    [&](const InputSettings& x) { return x.devices == s.devices; });
             if (it == c.inputs.end())
                 c.inputs.push_back(s);
             else
                 it->add(s);
             return std::string();
         }},
        {"bind",
         [](Config& c, const Words& w, const std::string& rest) {
             auto parsed = parse_binding(Words(w.begin() + 1, w.end()), rest);
             if (auto* error = std::get_if<std::string>(&parsed)) return *error;
             Binding& b = std::get<Binding>(parsed);
             std::erase_if(c.bindings, [&](const Binding& old) {
                 return old.modifiers == b.modifiers && old.keysym == b.keysym;
             });
             c.bindings.push_back(std::move(b));
             return std::string();
         }},
        {"privileged-clients",
         [](Config& c, const Words& w, const std::string&) {
             if (w.size() < 2)
                 return std::string("'privileged-clients' wants one or more programs");
             std::vector<std::string> programs;
             for (size_t k = 1; k < w.size(); ++k) {
                 if (w[k][0] != '/') return "'" + w[k] + "' is not an absolute path";
                 // Clients are known by /proc/PID/exe, which is the program's real path.
                 char real[PATH_MAX];
                 if (!realpath(w[k].c_str(), real)) return "there is no program '" + w[k] + "'";
                 programs.emplace_back(real);
             }
             c.privileged_clients.insert(c.privileged_clients.end(), programs.begin(),
                                         programs.end());
             return std::string();
         }},
        {"exec",
         [](Config& c, const Words&, const std::string& rest) {
             if (rest.empty()) return std::string("'exec' wants a command");
             c.autostart.push_back(rest);
             return std::string();
         }},
    };
    return table;
}

} // namespace

Config Config::parse(const std::string& text, const std::string& name) {
    Config c;
    c.source = name;
    std::istringstream in(text);
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        line = strip_comment(line);
        const Words words = split_words(line);
        if (words.empty()) continue;
        const auto it = directives().find(words[0]);
        if (it == directives().end()) {
            c.problems.push_back({name, number, "unknown directive '" + words[0] + "'"});
            continue;
        }
        if (std::string error = it->second(c, words, rest_after_first_word(line)); !error.empty())
            c.problems.push_back({name, number, error});
    }
    return c;
}

std::optional<std::string> Config::find_file() {
    namespace fs = std::filesystem;
    std::vector<fs::path> candidates;
    if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg)
        candidates.push_back(fs::path(xdg) / "bubbles/config");
    else if (const char* home = std::getenv("HOME"); home && *home)
        candidates.push_back(fs::path(home) / ".config/bubbles/config");
    const char* dirs = std::getenv("XDG_CONFIG_DIRS");
    std::istringstream list(dirs && *dirs ? dirs : "/etc/xdg");
    for (std::string dir; std::getline(list, dir, ':');)
        if (!dir.empty()) candidates.push_back(fs::path(dir) / "bubbles/config");
#ifdef BUBBLES_SYSCONFDIR
    // Installed under a prefix whose etc/xdg is not in XDG_CONFIG_DIRS (/usr/local).
    candidates.push_back(fs::path(BUBBLES_SYSCONFDIR) / "xdg/bubbles/config");
#endif
    for (const auto& p : candidates) {
        std::error_code ec;
        if (fs::is_regular_file(p, ec)) return p.string();
    }
    return std::nullopt;
}

const OutputSettings* Config::output_named(const std::string& name) const {
    for (const auto& o : outputs)
        if (o.name == name) return &o;
    return nullptr;
}

Config Config::defaults() {
    return parse(default_config, "built-in defaults");
}

Config Config::load(const std::optional<std::string>& explicit_path) {
    const std::optional<std::string> path = explicit_path ? explicit_path : find_file();
    Config c = defaults();
    if (path) {
        if (std::ifstream in(*path); in) {
            std::stringstream text;
            text << in.rdbuf();
            c = parse(text.str(), *path);
        } else {
            c.problems.push_back({*path, 0, "cannot be read; the built-in defaults apply"});
        }
    }
    c.requested_path = explicit_path;
    return c;
}

} // namespace bubbles
