// The table simulator's scene files (clutter, shadows, lasers), which the sensing tests and
// bubbles-sense read: refused with a reason, or a scene that renders.
#include "fuzz_target.hpp"

#include "sensing/tabletop_sim.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace bubbles;
    std::string error;
    const auto scene = sensing::parse_scene(std::string(fuzz::as_text(data, size)), error);
    if (!scene) {
        fuzz::require(!error.empty(), "a refused scene says why");
        return 0;
    }
    fuzz::require(scene->table_width > 0 && scene->table_height > 0 && scene->camera_width > 0 &&
                      scene->camera_height > 0,
                  "a scene has a table and a camera");
    // Small scenes are also rendered, at their start and a second in, as the tests and
    // bubbles-sense render them: objects, shadows and lasers anywhere must draw.
    if (scene->table_width * scene->table_height <= 320 * 240 &&
        scene->camera_width * scene->camera_height <= 320 * 240) {
        const sensing::TabletopSimulator simulator(*scene);
        for (double t : {0.0, 1.0}) {
            const auto frame = simulator.render(t);
            fuzz::require(frame.camera.cols == scene->camera_width &&
                              frame.camera.rows == scene->camera_height,
                          "a frame is the camera's size");
        }
    }
    return 0;
}
