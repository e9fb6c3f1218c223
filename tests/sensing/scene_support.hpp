// The test scenes of tests/sensing/scenes, by name.
#pragma once

#include "sensing/tabletop_sim.hpp"

#include <gtest/gtest.h>

#include <string>

namespace bubbles::sensing::test {

inline std::string scene_path(const char* name) {
    return std::string(BUBBLES_SCENES) + "/" + name;
}

// The scene, or an empty one and a failed expectation that says why.
inline SimScene scene(const char* name) {
    std::string error;
    auto s = load_scene(scene_path(name), error);
    EXPECT_TRUE(s) << error;
    return s ? *s : SimScene{};
}

} // namespace bubbles::sensing::test
