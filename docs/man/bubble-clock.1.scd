bubble-clock(1)

# NAME

bubble-clock - a clock widget

# SYNOPSIS

*bubble-clock* [*--size* _px_]

# DESCRIPTION

*bubble-clock* is a plain Wayland client: a clock face with hands, the time and the date
under it, drawn with cairo and pango and redrawn on every second of the wall clock. In
*bubbles*(1) it becomes a bubble like any window, to be shaped, moved, cloned or cycled.

# OPTIONS

*--size* _px_
	The width of the widget (64 to 4096; 240 by default); it is a quarter taller.

# SEE ALSO

*bubble-agenda*(1), *bubbles*(1)
