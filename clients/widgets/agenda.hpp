// The agenda widget's events, read from an iCalendar file (RFC 5545: VEVENT's DTSTART,
// SUMMARY, LOCATION) or from plain text, one event a line: "YYYY-MM-DD [HH:MM] what".
// A line that cannot be read is reported with its number and left out; the rest stays.
#pragma once

#include <ctime>
#include <string>
#include <vector>

namespace bubbles::widgets {

struct AgendaEvent {
    std::time_t start = 0; // local time for floating and TZID times, UTC where marked Z
    bool all_day = false;
    std::string summary, location;
};

struct AgendaProblem {
    int line = 0;
    std::string message;
};

struct Agenda {
    std::vector<AgendaEvent> events;
    std::vector<AgendaProblem> problems;
};

// iCalendar when the text begins with BEGIN:VCALENDAR, plain text otherwise.
Agenda parse_agenda(const std::string& text);

// The events of the days from `now`'s day on, `days` days in all, in time order; an event
// earlier today that has passed is left out unless it lasts all day.
std::vector<AgendaEvent> upcoming(const Agenda& agenda, std::time_t now, int days);

} // namespace bubbles::widgets
