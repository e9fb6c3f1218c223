bubblectl(1)

# NAME

bubblectl - inspect and drive the bubbles compositor

# SYNOPSIS

*bubblectl* [*--json*] _command_ [_arguments_]

# DESCRIPTION

*bubblectl* speaks the compositor's control protocol (bubbles-control-unstable-v1) on the
display named by *WAYLAND_DISPLAY*. Each command sends one request and prints the answer: a
short text, or with *--json* the JSON document the compositor sent.

# COMMANDS

*list*
	Every bubble, back to front. With *--json*, an array of objects with *id*, *kind*
	(*xdg* or *xwayland*), *app_id*, *title*, *focused*, *pose* (*x*, *y*, *rotation* in
	radians, *scale*: the bubble's local frame on the table), *content* (*width*,
	*height*), *rect* (R in content coordinates), *shape* (the focus shape's points in
	content coordinates), *vdelta*, *ddelta*, *mode*, *outline* (the warped border ∂C₂ in
	table coordinates) and *bounds* (its bounding box).

*map* _id_ _x_ _y_
	The client surface point under table point (_x_, _y_) of bubble _id_: an object with
	*bubble*, *region* (*S* or *C*), *x* and *y* (surface-local) and *content_x* and
	*content_y*, or *null* where the point is off the bubble. Pointer input arrives at
	exactly this point.

*map-surface* _id_ _x_ _y_
	The other direction: the table point where surface point (_x_, _y_) of bubble _id_ is
	shown, or *null* outside its content.

*stats*
	Per output: frames drawn, and the wall and CPU milliseconds a frame took (last and
	mean), with the painter in use.

*repaint* [_frames_]
	Repaints every output in full for the next _frames_ frames (default 1) and starts the
	statistics again: for measuring the painter.

# EXIT STATUS

0 on success; 1 when the compositor answered with an error (an unknown bubble) or cannot be
reached; 2 for a wrong command line.

# EXAMPLES

```
bubblectl list
bubblectl --json map 3 960 540
```

# SEE ALSO

*bubbles*(1), *bubbles*(5)
