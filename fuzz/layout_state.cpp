// The saved layout the compositor reads at start: any file either gives bubbles whose
// geometry is finite, or is reported, moved aside, and gives nothing.
#include "fuzz_target.hpp"

#include "compositor/state/layout_store.hpp"

#include <cmath>
#include <filesystem>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace bubbles;
    static fuzz::InputFile file(".json");
    static const LayoutStore store(file.dir());
    // The store reads its own file name in the directory: the input is written there.
    {
        std::error_code ignored;
        for (const auto& entry : std::filesystem::directory_iterator(file.dir(), ignored))
            std::filesystem::remove(entry.path(), ignored);
    }
    const std::string& written = file.write(data, size);
    std::filesystem::rename(written, store.path());
    std::string error;
    const auto bubbles = store.load(error);
    if (!error.empty()) {
        fuzz::require(bubbles.empty(), "a file reported corrupt gives no bubbles");
        fuzz::require(!std::filesystem::exists(store.path()), "a corrupt file is moved aside");
        return 0;
    }
    for (const auto& b : bubbles) {
        for (const auto& p : b.shape) fuzz::require(warp::is_finite(p), "a saved shape is finite");
        fuzz::require(std::isfinite(b.V_delta) && std::isfinite(b.D_delta),
                      "saved warp parameters are finite");
        for (const auto& stroke : b.strokes)
            for (const auto& p : stroke.points)
                fuzz::require(warp::is_finite(p), "a saved stroke is finite");
    }
    return 0;
}
