// The agenda widget's reading of iCalendar and plain-text files.
#include "clients/widgets/agenda.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

namespace bubbles::widgets {
namespace {

std::time_t local(int y, int mo, int d, int h = 0, int mi = 0) {
    std::tm t{};
    t.tm_year = y - 1900;
    t.tm_mon = mo - 1;
    t.tm_mday = d;
    t.tm_hour = h;
    t.tm_min = mi;
    t.tm_isdst = -1;
    return mktime(&t);
}

TEST(Agenda, ReadsEventsOfAnICalendarFile) {
    const Agenda a = parse_agenda("BEGIN:VCALENDAR\r\nVERSION:2.0\r\n"
                                  "BEGIN:VEVENT\r\nDTSTART:20261214T093000\r\n"
                                  "SUMMARY:Review\\, with\r\n  folding\r\nLOCATION:Lab 2\r\n"
                                  "END:VEVENT\r\n"
                                  "BEGIN:VEVENT\r\nDTSTART;VALUE=DATE:20261215\r\n"
                                  "SUMMARY:Demo day\r\nEND:VEVENT\r\n"
                                  "BEGIN:VEVENT\r\nDTSTART:20261216T120000Z\r\n"
                                  "SUMMARY:Call\r\nEND:VEVENT\r\nEND:VCALENDAR\r\n");
    ASSERT_TRUE(a.problems.empty()) << a.problems[0].message;
    ASSERT_EQ(a.events.size(), 3u);
    EXPECT_EQ(a.events[0].start, local(2026, 12, 14, 9, 30));
    EXPECT_EQ(a.events[0].summary, "Review, with folding");
    EXPECT_EQ(a.events[0].location, "Lab 2");
    EXPECT_FALSE(a.events[0].all_day);
    EXPECT_TRUE(a.events[1].all_day);
    EXPECT_EQ(a.events[1].start, local(2026, 12, 15));
    std::tm utc{};
    utc.tm_year = 126;
    utc.tm_mon = 11;
    utc.tm_mday = 16;
    utc.tm_hour = 12;
    EXPECT_EQ(a.events[2].start, timegm(&utc));
}

TEST(Agenda, ABadLineIsReportedWithItsNumberAndTheRestKept) {
    const Agenda a = parse_agenda("BEGIN:VCALENDAR\n"
                                  "BEGIN:VEVENT\nDTSTART:20261231T250000\nSUMMARY:x\nEND:VEVENT\n"
                                  "BEGIN:VEVENT\nSUMMARY:no start\nEND:VEVENT\n"
                                  "this line has no colon\n"
                                  "BEGIN:VEVENT\nDTSTART:20261230T080000\nSUMMARY:kept\n"
                                  "END:VEVENT\nEND:VCALENDAR\n");
    ASSERT_EQ(a.problems.size(), 3u);
    EXPECT_EQ(a.problems[0].line, 3);
    EXPECT_NE(a.problems[0].message.find("20261231T250000"), std::string::npos);
    EXPECT_EQ(a.problems[1].line, 6);
    EXPECT_NE(a.problems[1].message.find("DTSTART"), std::string::npos);
    EXPECT_EQ(a.problems[2].line, 9);
    ASSERT_EQ(a.events.size(), 1u);
    EXPECT_EQ(a.events[0].summary, "kept");
}

TEST(Agenda, PlainTextLinesWithAndWithoutATime) {
    const Agenda a = parse_agenda("# my week\n2026-12-14 09:30 Review\n\n2026-12-15 Demo day\n"
                                  "2026-02-30 No such day\nTuesday: nothing\n");
    ASSERT_EQ(a.events.size(), 2u);
    EXPECT_EQ(a.events[0].start, local(2026, 12, 14, 9, 30));
    EXPECT_EQ(a.events[0].summary, "Review");
    EXPECT_TRUE(a.events[1].all_day);
    EXPECT_EQ(a.events[1].summary, "Demo day");
    ASSERT_EQ(a.problems.size(), 2u);
    EXPECT_EQ(a.problems[0].line, 5);
    EXPECT_EQ(a.problems[1].line, 6);
}

TEST(Agenda, UpcomingKeepsTodaysAllDayEventsAndDropsWhatHasPassed) {
    Agenda a;
    a.events = {{local(2026, 12, 12, 8), false, "past", ""},
                {local(2026, 12, 20, 9), false, "beyond", ""},
                {local(2026, 12, 13, 9), false, "tomorrow", ""},
                {local(2026, 12, 12), true, "today all day", ""},
                {local(2026, 12, 12, 15), false, "this afternoon", ""}};
    const auto u = upcoming(a, local(2026, 12, 12, 12), 7);
    ASSERT_EQ(u.size(), 3u);
    EXPECT_EQ(u[0].summary, "today all day");
    EXPECT_EQ(u[1].summary, "this afternoon");
    EXPECT_EQ(u[2].summary, "tomorrow");
}

} // namespace
} // namespace bubbles::widgets
