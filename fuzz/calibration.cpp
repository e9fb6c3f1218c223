// The Gray-code calibration file (JSON, and the per-pixel map beside it when it names one):
// refused with a reason, or a calibration whose homography maps camera points to finite
// table points.
#include "fuzz_target.hpp"

#include "sensing/calibration.hpp"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace bubbles;
    static fuzz::InputFile file(".json");
    std::string error;
    const auto calibration = sensing::load_calibration(file.write(data, size), error);
    if (!calibration) {
        fuzz::require(!error.empty(), "a refused calibration says why");
        return 0;
    }
    fuzz::require(calibration->camera.width > 0 && calibration->camera.height > 0 &&
                      calibration->table.width > 0 && calibration->table.height > 0,
                  "a calibration has a camera and a table");
    const std::vector<cv::Point2d> probes = {
        {0, 0}, {calibration->camera.width / 2.0, calibration->camera.height / 2.0}};
    for (const auto& p : sensing::map_to_table(*calibration, probes))
        fuzz::require(std::isfinite(p.x) && std::isfinite(p.y),
                      "a camera point maps to a finite table point");
    return 0;
}
