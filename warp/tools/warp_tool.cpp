// warp-tool: the warp of one shape file, as JSON, for scripts and tests.
//   warp-tool map    --shape FILE.json [options] --json
//   warp-tool invert --shape FILE.json --points FILE.json [options] --json
#include "cli_support.hpp"

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

using namespace bubbles::warp;
using namespace bubbles::warp::tools;

namespace {

const char* usage =
    "usage: warp-tool map    --shape FILE.json [OPTIONS] [--json]\n"
    "       warp-tool invert --shape FILE.json --points FILE.json [OPTIONS] [--json]\n"
    "\n"
    "  --field MxN        potential field nodes (default 100x75)\n"
    "  --grid WxH         warping grid vertices (default 40x30)\n"
    "  --vdelta V         context by potential difference, equation 3 (default 0.12)\n"
    "  --ddelta D         context of constrained width D pixels, equation 4\n"
    "  --mode M           potential, distance or convex\n"
    "  --solver S         paper (SOR + Euler) or fast (multigrid CG + adaptive RK; default)\n"
    "  --json             print JSON (otherwise a summary)\n"
    "\n"
    "The shape file is {\"rect\":[w,h], \"shape\":[[x,y],...]} in content pixels; the points\n"
    "file a JSON array of [u,v]. Bad input: one line on stderr and exit status 2.\n";

nlohmann::ordered_json point_json(const Vec2& p) {
    return nlohmann::ordered_json::array({p.x(), p.y()});
}

Warp compute(const ShapeFile& file, const WarpParams& params) {
    Warper warper;
    auto w = warper.compute(file.S, file.R, params);
    if (!w) throw UsageError(w.error().message);
    return std::move(w).value();
}

int run(int argc, char** argv) {
    if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
        std::fputs(usage, argc < 2 ? stderr : stdout);
        return argc < 2 ? 2 : 0;
    }
    const std::string command = argv[1];
    if (command != "map" && command != "invert")
        throw UsageError("unknown command '" + command + "' (map or invert)");
    const Options opts(
        argc, argv, 2,
        {"--shape", "--points", "--field", "--grid", "--vdelta", "--ddelta", "--mode", "--solver"},
        {"--json", "--help"});
    if (opts.has("--help")) {
        std::fputs(usage, stdout);
        return 0;
    }
    const auto shape_path = opts.get("--shape");
    if (!shape_path) throw UsageError("--shape FILE.json is required");
    const WarpParams params = warp_params_from(opts);
    const ShapeFile file = load_shape_file(*shape_path);
    const bool json = opts.has("--json");

    if (command == "map") {
        if (opts.has("--points")) throw UsageError("--points belongs to invert");
        const Warp w = compute(file, params);
        if (!json) {
            std::printf(
                "grid %dx%d, field %dx%d, %s mode, %s solver: solve %.3f ms, trace %.3f ms, "
                "%d flipped triangles, outline of %zu points\n",
                params.grid_W, params.grid_H, params.field_M, params.field_N,
                std::string(context_mode_name(params.mode)).c_str(),
                std::string(solver_name(params.solver)).c_str(), w.stats.solve_ms, w.stats.trace_ms,
                w.mesh.flipped_triangles(), w.mesh.outline().size());
            return 0;
        }
        nlohmann::ordered_json content = nlohmann::ordered_json::array(),
                               warped = nlohmann::ordered_json::array(),
                               outline = nlohmann::ordered_json::array();
        for (const Vec2& p : w.mesh.content_points()) content.push_back(point_json(p));
        for (const Vec2& p : w.mesh.warped()) warped.push_back(point_json(p));
        for (const Vec2& p : w.mesh.outline()) outline.push_back(point_json(p));
        const nlohmann::ordered_json out = {{"grid", {params.grid_W, params.grid_H}},
                                            {"content", content},
                                            {"warped", warped},
                                            {"outline", outline}};
        std::cout << out.dump() << "\n";
        return 0;
    }

    const auto points_path = opts.get("--points");
    if (!points_path) throw UsageError("invert needs --points FILE.json");
    const std::vector<Vec2> points = load_points_file(*points_path);
    const Warp w = compute(file, params);
    const InverseLookup inverse(w.mesh);
    nlohmann::ordered_json out = nlohmann::ordered_json::array();
    for (const Vec2& uv : points) {
        const auto xy = inverse.content_at(uv);
        out.push_back(xy ? point_json(*xy) : nlohmann::ordered_json(nullptr));
    }
    if (json) {
        std::cout << out.dump() << "\n";
    } else {
        for (size_t k = 0; k < points.size(); ++k)
            std::cout << point_json(points[k]).dump() << " -> " << out[k].dump() << "\n";
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const UsageError& e) {
        std::fprintf(stderr, "warp-tool: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "warp-tool: %s\n", e.what());
        return 2;
    }
}
