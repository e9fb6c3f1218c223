// The widgets as bubbles: a clock that ticks, an agenda that follows its file.
#include "harness.hpp"

#include <gtest/gtest.h>

#include <ctime>
#include <fstream>

namespace bubbles::test {
namespace {

int differing_pixels(const Image& a, const Image& b, const std::vector<Point>& outline) {
    int n = 0;
    for (int y = 0; y < a.height; y += 2)
        for (int x = 0; x < a.width; x += 2)
            if (a.at(x, y) != b.at(x, y) && polygon_contains(outline, x, y)) ++n;
    return n;
}

// A content point's colour in the screenshot.
std::optional<uint32_t> colour_at(Session& s, const Image& img, uint32_t id, double x, double y) {
    const auto p = s.map_surface(id, x, y);
    if (!p || p->is_null()) return std::nullopt;
    return img.at(int((*p)["x"].get<double>()), int((*p)["y"].get<double>()));
}

TEST(Widgets, TheClockTicksInItsBubble) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    s.spawn(tool("BUBBLE_CLOCK", "bubble-clock") + " --size 240");
    const auto b = s.wait_bubble("bubble-clock");
    ASSERT_TRUE(b) << s.compositor().err();
    const uint32_t id = (*b)["id"].get<uint32_t>();
    // The face is white around the hands' pivot: between it and the "3", the "6" and the
    // "9". A hand may lie over one of the three (the second hand passes each once a minute),
    // so two of them must be white.
    const auto white_around_pivot = [&](const Image& img) {
        int white = 0;
        for (const auto& [dx, dy] : {std::pair{45, 0}, std::pair{0, 45}, std::pair{-45, 0}}) {
            const auto face = colour_at(s, img, id, 120 + dx, 105 + dy);
            if (face && (*face & 0xff) >= 0xe0u && ((*face >> 16) & 0xff) >= 0xe0u) ++white;
        }
        return white;
    };
    // A first picture once the clock has drawn its face (it ticks, so it never settles).
    std::optional<Image> first;
    ASSERT_TRUE(wait_until(
        [&] {
            first = s.screenshot("widget-clock-0");
            return first && white_around_pivot(*first) >= 2;
        },
        10))
        << "the clock's face never showed";
    // The second hand moves: a later picture differs (waited for, not timed: a loaded
    // machine draws late, and the speed is not what this checks).
    std::optional<Image> second;
    EXPECT_TRUE(wait_until(
        [&] {
            second = s.screenshot("widget-clock-1");
            return second && differing_pixels(*first, *second, polygon_of((*b)["outline"])) > 20;
        },
        10))
        << "the clock did not move";
    ASSERT_TRUE(second);
    EXPECT_GE(white_around_pivot(*second), 2) << "the clock's face is not white around its centre";
}

TEST(Widgets, TheAgendaShowsWhatIsComingFollowsItsFileAndReportsBadLines) {
    Session s;
    ASSERT_TRUE(s.started()) << s.compositor().err();
    const std::string path = s.runtime_dir + "/agenda.ics";
    const std::time_t now = std::time(nullptr);
    const auto stamp = [](std::time_t t) {
        char text[32];
        std::tm utc{};
        gmtime_r(&t, &utc);
        std::strftime(text, sizeof text, "%Y%m%dT%H%M%SZ", &utc);
        return std::string(text);
    };
    const auto event = [&](std::time_t t, const std::string& what) {
        return "BEGIN:VEVENT\nDTSTART:" + stamp(t) + "\nSUMMARY:" + what + "\nEND:VEVENT\n";
    };
    std::ofstream(path) << "BEGIN:VCALENDAR\n"
                        << event(now + 3600, "Review of the table")
                        << "BEGIN:VEVENT\nDTSTART:not-a-date\nSUMMARY:broken\nEND:VEVENT\n"
                        << event(now + 86400, "Demo day") << event(now - 3600, "Already over")
                        << "END:VCALENDAR\n";
    Process& agenda = s.spawn(tool("BUBBLE_AGENDA", "bubble-agenda") + " " + path);
    ASSERT_TRUE(s.wait_bubble_where([](const json& b) { return b["title"] == "Agenda: 2 events"; }))
        << agenda.err();
    EXPECT_NE(agenda.err().find(path + ":7: 'not-a-date' is not a date or time"), std::string::npos)
        << agenda.err();
    const auto b = s.wait_bubble("bubble-agenda");
    ASSERT_TRUE(b);
    const auto shot = s.settled_screenshot("widget-agenda");
    ASSERT_TRUE(shot);
    // The header band is blue; the first event's time is written in the same blue below it.
    const auto header = colour_at(s, *shot, (*b)["id"].get<uint32_t>(), 160, 30);
    ASSERT_TRUE(header);
    EXPECT_LE(std::abs(int((*header >> 16) & 0xff) - 0x33), 24);
    EXPECT_LE(std::abs(int(*header & 0xff) - 0x8c), 24);

    // The file changes: the widget reads it again.
    std::ofstream(path) << "BEGIN:VCALENDAR\n"
                        << event(now + 3600, "Review of the table") << event(now + 7200, "Coffee")
                        << event(now + 86400, "Demo day") << "END:VCALENDAR\n";
    EXPECT_TRUE(s.wait_bubble_where(
        [](const json& bubble) { return bubble["title"] == "Agenda: 3 events"; }, 5));
    const auto after = s.settled_screenshot("widget-agenda-changed");
    ASSERT_TRUE(after);
    EXPECT_GT(differing_pixels(*shot, *after, polygon_of((*b)["outline"])), 50);
}

} // namespace
} // namespace bubbles::test
