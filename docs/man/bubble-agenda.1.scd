bubble-agenda(1)

# NAME

bubble-agenda - an agenda widget reading a calendar file

# SYNOPSIS

*bubble-agenda* _file_ [*--days* _n_] [*--size* _w_x_h_]

# DESCRIPTION

*bubble-agenda* shows the coming events of _file_ (today's that have not passed, today's
all-day ones, and those of the next days, _n_ days in all, 7 by default), and reads the
file again whenever it changes. Its window title says how many events it shows. It is a
plain Wayland client drawn with cairo and pango; in *bubbles*(1) it is a bubble like any
window.

# FILES

An iCalendar file (it begins with BEGIN:VCALENDAR): each VEVENT's DTSTART (a date, a
local time, or a UTC time ending in Z; a TZID is read as local time), SUMMARY and
LOCATION; folded lines are unfolded.

Otherwise plain text, one event a line: _YYYY-MM-DD_ [_HH:MM_] _what_. Blank lines and
lines starting with # are skipped.

A line that cannot be read is reported on standard error as _file_:_line_: _why_, once
each time the file changes, and left out; the other events are shown. A file that cannot
be read shows as such until it can.

# OPTIONS

*--days* _n_
	How many days to show, today included (1 to 366).

*--size* _w_x_h_
	The widget's size in pixels (320x400 by default).

# SEE ALSO

*bubble-clock*(1), *bubbles*(1)
