// Shape files as warp-tool reads them ({"rect": [w, h], "shape": [[x, y], ...]}), and the
// warp of every shape they make, in each context mode.
#include "fuzz_target.hpp"
#include "warp_checks.hpp"

#include "warp/tools/cli_support.hpp"

#include <optional>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace bubbles;
    static warp::Warper warper;
    std::optional<warp::tools::ShapeFile> file;
    try {
        file = warp::tools::parse_shape_file(std::string(fuzz::as_text(data, size)), "input");
    } catch (const warp::tools::UsageError& e) {
        fuzz::require(*e.what() != '\0', "a refused shape file says why");
        return 0;
    }
    for (uint8_t selector : {0, 1, 2, 4 + 8}) fuzz::check_warp(warper, file->S, file->R, selector);
    return 0;
}
