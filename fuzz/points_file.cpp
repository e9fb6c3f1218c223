// Point files as warp-tool reads them (a JSON array of [u, v]), each point mapped forward
// and back through one kidney-shaped bubble's warp.
#include "fuzz_target.hpp"
#include "warp_checks.hpp"

#include "warp/tools/cli_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace bubbles;
    static const warp::Warp kidney = [] {
        const warp::Rect R = warp::Rect::from_size(400, 300);
        warp::Warper warper;
        return *warper.compute(warp::demo_shape("kidney", R), R, warp::WarpParams{});
    }();
    std::vector<warp::Vec2> points;
    try {
        points = warp::tools::parse_points_file(std::string(fuzz::as_text(data, size)), "input");
    } catch (const warp::tools::UsageError& e) {
        fuzz::require(*e.what() != '\0', "a refused point file says why");
        return 0;
    }
    fuzz::check_mapping(kidney, points);
    return 0;
}
