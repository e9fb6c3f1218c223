// Shared by the warp command-line tools: shape files, point files, option parsing.
#pragma once

#include "warp/shape.hpp"
#include "warp/warp.hpp"

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace bubbles::warp::tools {

// A user error: the tools print it on one line and exit with status 2.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct ShapeFile {
    Rect R;
    Shape S;
};

// {"rect":[w,h], "shape":[[x,y],...]} in content pixels.
ShapeFile load_shape_file(const std::string& path);
// The same from a file's text; name stands for the file in messages.
ShapeFile parse_shape_file(const std::string& text, const std::string& name);
// A JSON array of [u, v].
std::vector<Vec2> load_points_file(const std::string& path);
std::vector<Vec2> parse_points_file(const std::string& text, const std::string& name);

// "100x75" → {100, 75}.
std::pair<int, int> parse_size(const std::string& text, const char* option);
double parse_number(const std::string& text, const char* option);

// Simple "--name value" / "--flag" parsing with unknown options refused.
class Options {
public:
    Options(int argc, char** argv, int first, const std::vector<std::string>& with_value,
            const std::vector<std::string>& flags);
    std::optional<std::string> get(const std::string& name) const;
    bool has(const std::string& name) const;

private:
    std::vector<std::pair<std::string, std::string>> values_;
};

// Reads --field, --grid, --vdelta, --ddelta, --mode and --solver into warp parameters.
WarpParams warp_params_from(const Options& opts);

} // namespace bubbles::warp::tools
