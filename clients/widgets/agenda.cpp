#include "clients/widgets/agenda.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <optional>
#include <sstream>

namespace bubbles::widgets {

namespace {

struct Line {
    int number;
    std::string text;
};

// Physical lines, with iCalendar's folding undone (a line starting with a space or a tab
// continues the one before) when unfold is set.
std::vector<Line> lines_of(const std::string& text, bool unfold) {
    std::vector<Line> out;
    std::istringstream in(text);
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (unfold && !out.empty() && !line.empty() && (line[0] == ' ' || line[0] == '\t'))
            out.back().text.append(line, 1, std::string::npos);
        else
            out.push_back({number, line});
    }
    return out;
}

std::optional<int> digits(const std::string& s, size_t at, size_t count) {
    if (at + count > s.size()) return std::nullopt;
    int v = 0;
    for (size_t i = at; i < at + count; ++i) {
        if (!std::isdigit(static_cast<unsigned char>(s[i]))) return std::nullopt;
        v = v * 10 + (s[i] - '0');
    }
    return v;
}

std::optional<std::time_t> make_time(int year, int month, int day, int hour, int minute, int second,
                                     bool utc) {
    if (month < 1 || month > 12 || day < 1 || day > 31 || hour > 23 || minute > 59 || second > 60)
        return std::nullopt;
    std::tm t{};
    t.tm_year = year - 1900;
    t.tm_mon = month - 1;
    t.tm_mday = day;
    t.tm_hour = hour;
    t.tm_min = minute;
    t.tm_sec = second;
    t.tm_isdst = -1;
    const std::time_t v = utc ? timegm(&t) : mktime(&t);
    if (v == std::time_t(-1) || t.tm_mday != day) return std::nullopt; // 31 February
    return v;
}

// iCalendar text values: \n, \, \; and \\ escaped.
std::string unescape(const std::string& s) {
    std::string out;
    for (size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '\\' && i + 1 < s.size()) {
            const char n = s[++i];
            out.push_back(n == 'n' || n == 'N' ? ' ' : n);
        } else {
            out.push_back(s[i]);
        }
    }
    return out;
}

// "20261212", "20261212T150000", "20261212T150000Z"; all_day set for a date alone.
std::optional<std::time_t> ics_time(const std::string& value, bool& all_day) {
    const auto y = digits(value, 0, 4), m = digits(value, 4, 2), d = digits(value, 6, 2);
    if (!y || !m || !d) return std::nullopt;
    if (value.size() == 8) {
        all_day = true;
        return make_time(*y, *m, *d, 0, 0, 0, false);
    }
    if (value.size() < 15 || value[8] != 'T') return std::nullopt;
    const auto hh = digits(value, 9, 2), mm = digits(value, 11, 2), ss = digits(value, 13, 2);
    const bool utc = value.size() == 16 && value[15] == 'Z';
    if (!hh || !mm || !ss || (value.size() != 15 && !utc)) return std::nullopt;
    all_day = false;
    return make_time(*y, *m, *d, *hh, *mm, *ss, utc);
}

Agenda parse_ics(const std::string& text) {
    Agenda out;
    std::optional<AgendaEvent> event;
    int event_line = 0;
    bool has_start = false, bad_start = false;
    for (const Line& l : lines_of(text, true)) {
        if (l.text.empty()) continue;
        const size_t colon = l.text.find(':');
        if (colon == std::string::npos) {
            out.problems.push_back({l.number, "a content line is NAME:VALUE"});
            continue;
        }
        std::string name = l.text.substr(0, colon);
        const std::string value = l.text.substr(colon + 1);
        const size_t semicolon = name.find(';');
        const std::string params = semicolon == std::string::npos ? "" : name.substr(semicolon);
        if (semicolon != std::string::npos) name.resize(semicolon);
        std::transform(name.begin(), name.end(), name.begin(),
                       [](unsigned char c) { return char(std::toupper(c)); });
        if (name == "BEGIN" && value == "VEVENT") {
            if (event) out.problems.push_back({event_line, "an event without its END:VEVENT"});
            event = AgendaEvent{};
            event_line = l.number;
            has_start = bad_start = false;
        } else if (name == "END" && value == "VEVENT") {
            if (!event) {
                out.problems.push_back({l.number, "END:VEVENT without BEGIN:VEVENT"});
            } else if (!has_start) {
                if (!bad_start) out.problems.push_back({event_line, "an event without a DTSTART"});
            } else {
                out.events.push_back(*event);
            }
            event.reset();
        } else if (event && name == "DTSTART") {
            bool all_day = params.find("VALUE=DATE") != std::string::npos &&
                           params.find("VALUE=DATE-TIME") == std::string::npos;
            const auto t = ics_time(value, all_day);
            if (!t) {
                out.problems.push_back({l.number, "'" + value + "' is not a date or time"});
                bad_start = true;
                continue;
            }
            event->start = *t;
            event->all_day = all_day;
            has_start = true;
        } else if (event && name == "SUMMARY") {
            event->summary = unescape(value);
        } else if (event && name == "LOCATION") {
            event->location = unescape(value);
        }
    }
    if (event) out.problems.push_back({event_line, "an event without its END:VEVENT"});
    return out;
}

Agenda parse_plain(const std::string& text) {
    Agenda out;
    for (const Line& l : lines_of(text, false)) {
        const size_t first = l.text.find_first_not_of(" \t");
        if (first == std::string::npos || l.text[first] == '#') continue;
        const std::string s = l.text.substr(first);
        const auto y = digits(s, 0, 4), m = digits(s, 5, 2), d = digits(s, 8, 2);
        if (!y || !m || !d || s[4] != '-' || s[7] != '-') {
            out.problems.push_back({l.number, "an event is YYYY-MM-DD [HH:MM] what"});
            continue;
        }
        AgendaEvent e;
        size_t rest = 10;
        int hour = 0, minute = 0;
        const auto hh = digits(s, 11, 2), mm = digits(s, 14, 2);
        if (s.size() > 15 && s[10] == ' ' && hh && s[13] == ':' && mm) {
            hour = *hh;
            minute = *mm;
            rest = 16;
        } else {
            e.all_day = true;
        }
        const auto t = make_time(*y, *m, *d, hour, minute, 0, false);
        if (!t) {
            std::string message = s.substr(0, rest);
            message.insert(message.begin(), '\'');
            message.append("' is not a date or time");
            out.problems.push_back({l.number, std::move(message)});
            continue;
        }
        e.start = *t;
        const size_t what = s.find_first_not_of(" \t", rest);
        e.summary = what == std::string::npos ? "" : s.substr(what);
        out.events.push_back(e);
    }
    return out;
}

} // namespace

Agenda parse_agenda(const std::string& text) {
    const size_t first = text.find_first_not_of(" \t\r\n");
    if (first != std::string::npos && text.compare(first, 15, "BEGIN:VCALENDAR") == 0)
        return parse_ics(text);
    return parse_plain(text);
}

std::vector<AgendaEvent> upcoming(const Agenda& agenda, std::time_t now, int days) {
    std::tm day{};
    localtime_r(&now, &day);
    day.tm_hour = day.tm_min = day.tm_sec = 0;
    day.tm_isdst = -1;
    const std::time_t today = mktime(&day);
    day.tm_mday += days;
    const std::time_t end = mktime(&day);
    std::vector<AgendaEvent> out;
    for (const AgendaEvent& e : agenda.events)
        if (e.start < end && (e.all_day ? e.start >= today : e.start >= now)) out.push_back(e);
    std::stable_sort(out.begin(), out.end(),
                     [](const AgendaEvent& a, const AgendaEvent& b) { return a.start < b.start; });
    return out;
}

} // namespace bubbles::widgets
