#include "cli_support.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace bubbles::warp::tools {

namespace {

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw UsageError("cannot open " + path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

nlohmann::json parse_json(const std::string& text, const std::string& name) {
    try {
        return nlohmann::json::parse(text);
    } catch (
        const nlohmann::json::exception& e) { // a syntax error, or a number past double's range
        std::string what = e.what();
        std::replace(what.begin(), what.end(), '\n', ' ');
        throw UsageError(name + ": not valid JSON (" + what + ")");
    }
}

Vec2 point_from(const nlohmann::json& j, const std::string& where) {
    if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number())
        throw UsageError(where + " must be a pair of numbers [x, y]");
    return {j[0].get<double>(), j[1].get<double>()};
}

} // namespace

ShapeFile load_shape_file(const std::string& path) {
    return parse_shape_file(read_text(path), path);
}

ShapeFile parse_shape_file(const std::string& text, const std::string& path) {
    const nlohmann::json j = parse_json(text, path);
    if (!j.is_object()) throw UsageError(path + ": expected an object with \"rect\" and \"shape\"");
    if (!j.contains("rect")) throw UsageError(path + ": missing \"rect\"");
    if (!j.contains("shape")) throw UsageError(path + ": missing \"shape\"");
    const Vec2 size = point_from(j["rect"], path + ": \"rect\"");
    const Rect R = Rect::from_size(size.x(), size.y());
    if (!R.valid()) throw UsageError(path + ": \"rect\" must be finite with width and height > 0");
    const auto& pts = j["shape"];
    if (!pts.is_array()) throw UsageError(path + ": \"shape\" must be an array of [x, y]");
    Polygon poly;
    for (size_t k = 0; k < pts.size(); ++k)
        poly.push_back(point_from(pts[k], path + ": shape point " + std::to_string(k)));
    auto S = Shape::make_inside(std::move(poly), R);
    if (!S) throw UsageError(path + ": " + S.error().message);
    return {R, std::move(S).value()};
}

std::vector<Vec2> load_points_file(const std::string& path) {
    return parse_points_file(read_text(path), path);
}

std::vector<Vec2> parse_points_file(const std::string& text, const std::string& path) {
    const nlohmann::json j = parse_json(text, path);
    if (!j.is_array()) throw UsageError(path + ": expected a JSON array of [u, v]");
    std::vector<Vec2> out;
    for (size_t k = 0; k < j.size(); ++k)
        out.push_back(point_from(j[k], path + ": point " + std::to_string(k)));
    return out;
}

std::pair<int, int> parse_size(const std::string& text, const char* option) {
    int a = 0, b = 0;
    char x = 0;
    std::istringstream in(text);
    if (!(in >> a >> x >> b) || x != 'x' || !in.eof() || a <= 0 || b <= 0)
        throw UsageError(std::string(option) + " must look like 100x75, not '" + text + "'");
    return {a, b};
}

double parse_number(const std::string& text, const char* option) {
    size_t used = 0;
    double v = 0;
    try {
        v = std::stod(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != text.size() || text.empty() || !std::isfinite(v))
        throw UsageError(std::string(option) + " must be a finite number, not '" + text + "'");
    return v;
}

Options::Options(int argc, char** argv, int first, const std::vector<std::string>& with_value,
                 const std::vector<std::string>& flags) {
    for (int k = first; k < argc; ++k) {
        const std::string arg = argv[k];
        if (std::find(flags.begin(), flags.end(), arg) != flags.end()) {
            values_.emplace_back(arg, "");
        } else if (std::find(with_value.begin(), with_value.end(), arg) != with_value.end()) {
            if (k + 1 >= argc) throw UsageError(arg + " needs a value");
            values_.emplace_back(arg, argv[++k]);
        } else {
            throw UsageError("unknown option '" + arg + "'");
        }
    }
}

std::optional<std::string> Options::get(const std::string& name) const {
    for (auto it = values_.rbegin(); it != values_.rend(); ++it)
        if (it->first == name) return it->second;
    return std::nullopt;
}

bool Options::has(const std::string& name) const {
    return get(name).has_value();
}

WarpParams warp_params_from(const Options& opts) {
    WarpParams p;
    SolverKind solver = SolverKind::fast;
    if (auto s = opts.get("--solver")) {
        auto k = parse_solver(*s);
        if (!k) throw UsageError("--solver must be paper or fast, not '" + *s + "'");
        solver = *k;
    }
    p = pipeline_defaults(solver, p);
    if (auto f = opts.get("--field")) std::tie(p.field_M, p.field_N) = parse_size(*f, "--field");
    if (auto g = opts.get("--grid")) std::tie(p.grid_W, p.grid_H) = parse_size(*g, "--grid");
    if (opts.has("--vdelta") && opts.has("--ddelta"))
        throw UsageError("give --vdelta or --ddelta, not both");
    if (auto v = opts.get("--vdelta")) {
        p.V_delta = parse_number(*v, "--vdelta");
        p.mode = ContextMode::potential;
    }
    if (auto d = opts.get("--ddelta")) {
        p.D_delta = parse_number(*d, "--ddelta");
        p.mode = ContextMode::distance;
    }
    if (auto m = opts.get("--mode")) {
        auto mode = parse_context_mode(*m);
        if (!mode)
            throw UsageError("--mode must be potential, distance or convex, not '" + *m + "'");
        p.mode = *mode;
    }
    if (auto err = p.check()) throw UsageError(err->message);
    return p;
}

} // namespace bubbles::warp::tools
