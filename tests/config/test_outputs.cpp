// The `output` directive: every setting, several on a line and over several lines, and a
// bad setting reported with its file and line while the other lines apply.
#include "compositor/config/config.hpp"

#include <gtest/gtest.h>

namespace bubbles {
namespace {

TEST(Outputs, EverySettingAndLinesThatAddUp) {
    const Config c = Config::parse("output HDMI-A-1 mode 2560x1440@59.95Hz scale 1.5\n"
                                   "output HDMI-A-1 transform 90 position 1920,0\n"
                                   "output HEADLESS-1 disable\n"
                                   "output DP-2 mode 1280x720 transform 270 enable\n"
                                   "output DP-3 transform flipped-180\n",
                                   "outputs");
    ASSERT_TRUE(c.problems.empty()) << c.problems[0].text();
    ASSERT_EQ(c.outputs.size(), 4u);
    const OutputSettings* hdmi = c.output_named("HDMI-A-1");
    ASSERT_TRUE(hdmi);
    EXPECT_EQ(hdmi->width, 2560);
    EXPECT_EQ(hdmi->height, 1440);
    ASSERT_TRUE(hdmi->refresh);
    EXPECT_DOUBLE_EQ(*hdmi->refresh, 59.95);
    EXPECT_EQ(hdmi->scale, 1.5);
    EXPECT_EQ(hdmi->transform, 1);
    EXPECT_EQ(hdmi->x, 1920);
    EXPECT_EQ(hdmi->y, 0);
    EXPECT_FALSE(hdmi->enabled);
    EXPECT_EQ(c.output_named("HEADLESS-1")->enabled, false);
    const OutputSettings* dp = c.output_named("DP-2");
    EXPECT_EQ(dp->transform, 3);
    EXPECT_FALSE(dp->refresh);
    EXPECT_EQ(dp->enabled, true);
    ASSERT_TRUE(c.output_named("DP-3"));
    EXPECT_EQ(c.output_named("DP-3")->transform, 6); // a rear projector hung from the ceiling
    EXPECT_FALSE(c.output_named("DP-4"));
}

TEST(Outputs, ABadSettingSkipsItsLineAndSaysWhy) {
    const Config c = Config::parse("output HEADLESS-1 scale 2\n"
                                   "output HEADLESS-1 scale huge\n"
                                   "output HEADLESS-1 transform 45\n"
                                   "output HEADLESS-1 mode 10x10\n"
                                   "output HEADLESS-1 position 5\n"
                                   "output HEADLESS-1 sideways\n"
                                   "output HEADLESS-1\n"
                                   "output HEADLESS-1 transform 180 scale\n",
                                   "my.conf");
    ASSERT_EQ(c.problems.size(), 7u);
    const char* expected[] = {"my.conf:2: 'output' scale wants a number from 0.25 to 10",
                              "my.conf:3: 'output' transform wants normal",
                              "my.conf:4: 'output' mode wants WIDTHxHEIGHT[@HZ] (64 to 16384)",
                              "my.conf:5: 'output' position wants X,Y",
                              "my.conf:6: 'output' does not know 'sideways'",
                              "my.conf:7: 'output' wants NAME and a setting",
                              "my.conf:8: 'output' scale wants a value"};
    for (size_t i = 0; i < 7; ++i)
        EXPECT_EQ(c.problems[i].text().rfind(expected[i], 0), 0u) << c.problems[i].text();
    // The good line applies; the last line's good half does not (a line applies whole).
    const OutputSettings* o = c.output_named("HEADLESS-1");
    ASSERT_TRUE(o);
    EXPECT_EQ(o->scale, 2);
    EXPECT_FALSE(o->transform);
}

} // namespace
} // namespace bubbles
