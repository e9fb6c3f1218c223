bubblectl(1)

# NAME

bubblectl - inspect and drive the bubbles compositor

# SYNOPSIS

*bubblectl* [*--json*] _command_ [_arguments_]

# DESCRIPTION

*bubblectl* _command_ *--help* describes one command.

*bubblectl* speaks the compositor's control protocol (bubbles-control-unstable-v1) on the
display named by *WAYLAND_DISPLAY*. Each command sends one request and prints the answer: a
short text, or with *--json* the JSON document the compositor sent.

# COMMANDS

*list*
	Every bubble, back to front. With *--json*, an array of objects with *id*, *kind*
	(*xdg* or *xwayland*), *app_id*, *title*, *focused*, *pose* (*x*, *y*, *rotation* in
	radians, *scale*: the bubble's local frame on the table), *content* (*width*,
	*height*), *rect* (R in content coordinates), *shape* (the focus shape's points in
	content coordinates), *focus* (the focus change's offset of the content, in content
	pixels), *vdelta*, *ddelta*, *mode*, *pinned*, *group* (the ids of the
	other bubbles in its group), *outline* (the warped border ∂C₂ in table coordinates),
	*bounds* (its bounding box), *grid* (the warping grid shown, columns and rows) and
	*previewing* (true while a freeform drag shows its preview on a reduced grid), *plain*
	and *fill* (see *plain* and *fullscreen*), *surfaces* (the window's surfaces the bubble
	warps, in content coordinates) and *popups* (its menus and tooltips where they show:
	*x*, *y*, *width*, *height* in table coordinates, upright and one surface pixel to a
	table pixel).

*map* _id_ _x_ _y_
	The client surface point under table point (_x_, _y_) of bubble _id_: an object with
	*bubble*, *region* (*S* or *C*), *x* and *y* (surface-local) and *content_x* and
	*content_y*, or *null* where the point is off the bubble. Pointer input arrives at
	exactly this point.

*map-surface* _id_ _x_ _y_
	The other direction: the table point where surface point (_x_, _y_) of bubble _id_ is
	shown, or *null* outside its content.

*unmap* _id_ _x_ _y_
	The same as *map-surface*.

*mesh* _id_
	The warping grid as it is drawn: its size, each vertex's content point and table
	point, and how many triangles are flipped (folds).

*stats*
	Per output: frames drawn, and the wall and CPU milliseconds a frame took (last and
	mean), with the painter in use; *commits*: the windows' surface commits handled so
	far; the layout engine's state (*layout*: *enabled*,
	*running*, and the *steps* simulated so far); and the saved layout (*state_file*: its
	*path*, the *saves* and *failures* so far, and the *error* while saving fails, say on a
	full disk, when the layout is kept in memory and tried again every 2 seconds); and the
	seat (*seat*: the keyboard's *modifiers* held now, *grab*, *move* or *resize* while
	the pointer holds a bubble, else *null*; *pen*, *tablet* or *pointer*: what the
	window under a pen that is near gets it as, else *null*; and *input_method* while an
	input method composes for a window: its text *cursor* (surface-local x, y, width,
	height), *popup_at*, the table point where the candidate window's corner goes, and
	*grabs_keyboard*, whether the keys go to the input method; and *edge_scroll*: *idle*,
	*dwelling* while the pointer rests at a bubble's edge before it scrolls, or
	*scrolling*); and the session lock (*session_lock*: *locked*, *abandoned* while it is
	locked and its locker went without unlocking, and the locker's *surfaces*).

*repaint* [_frames_]
	Repaints every output in full for the next _frames_ frames (default 1) and starts the
	statistics again: for measuring the painter.

# OPERATIONS

Each operation prints the bubble's new state (as *list* describes a bubble) with *--json*,
or *bubble* _id_*: done*. An operation that is refused (an unknown bubble, a bad value, a
shape that would intersect itself or leave R) changes nothing.

*edit* _id_ _x0_ _y0_ _x1_ _y1_
	One freeform drag of the focus shape from (_x0_, _y0_) to (_x1_, _y1_), in table
	coordinates: each point of S moves by a Gaussian-weighted share of the drag (paper
	equation 5), and the result is resampled and validated.

*shape* _id_ _file_
	A new focus shape from a JSON file: an array of [_x_, _y_] points in content
	coordinates (or an object with *points*), at most 10000 of them, inside R.

*align* _id_ [*--dx* _n_] [*--dy* _n_] [*--zoom* _n_] [*--angle* _degrees_]
	Rectangle alignment: R and the content are moved, zoomed and turned around S, which
	keeps its place on the table; R grows to keep S inside.

*focus* _id_ _dx_ _dy_
	Focus change: the content slides under S by (_dx_, _dy_) content pixels (equation 6).

*vdelta* _id_ _value_, *ddelta* _id_ _value_
	V_Δ of the potential mode (0.0001 to 1000000) or D_Δ of the distance mode (content
	pixels, above 0).

*mode* _id_ *potential*|*distance*|*convex*
	How the context ring is compressed (convex needs a convex focus shape).

*move* _id_ _x_ _y_
	The centre of S goes to table point (_x_, _y_).

*rotate* _id_ _degrees_, *scale* _id_ _factor_
	Turn or scale the bubble around the centre of S (the scale stays within 0.1 to 10).

*aspect* _id_ _ratio_
	Changes the bubble's aspect ratio (width / height, 0.1 to 10) keeping its area: the
	client is asked for a window of that shape (as a resize would), and the bubble, its
	focus shape scaled with it, follows when the client draws one.

*push* _id_ _vx_ _vy_
	Hands the bubble a velocity of (_vx_, _vy_) table pixels a second (at most 3000); it
	glides, slows down, and stops at obstacles, other bubbles and the table's edge.

*group* _id_ _id_...
	Binds two or more bubbles with elastic bonds: they gather until their outlines are
	within the configured bond length, and follow each other when moved. Each leaves the
	group it was in.

*ungroup* _id_
	Frees the bubble from its group (an error when it is in none).

*pin* _id_ *on*|*off*
	A pinned bubble stays where it is, obstacles or not; the others go around it.

*obstacles* *load* _file_, *obstacles* *clear*
	Where bubbles may not be: an image (PNG or any format OpenCV reads) stretched over the
	whole table, white (bright) on obstacles, black on free surface. Bubbles on an obstacle
	leave it; a new file replaces the last. *clear* removes them.

*light new* [_x_ _y_] [*--colour* _rgb_] [*--intensity* _i_]
	A bubble of light: plain colour _rgb_ (0xRRGGBB written as a decimal number; white by
	default) at intensity _i_ (0 to 1; 1 by default), its S centred at (_x_, _y_) or where
	there is most room. Shaped, moved, cloned and laid out like any bubble; deleted, it
	goes out. A traced curve (*instantiate*) with no unassigned content makes one too.

*light set* _id_ [*--colour* _rgb_] [*--intensity* _i_]
	Another colour or intensity for the light that bubble _id_ shows (every bubble of it
	changes).

*sensing calibrate* _file_
	Calibrates the camera: the compositor shows the Gray-code patterns in turn (the
	bubbles are hidden meanwhile, a few seconds), decodes the camera's pictures into the
	camera→table mapping, writes it to _file_ and scans through it from then on. *sensing
	status* tells how far it is. Add *sensing-calibration* _file_ to the configuration to
	keep it.

*sensing status*
	The sensing thread: its source, whether frames are coming (and why not), whether a
	file source has played to its end (*ended*: it is not opened again), the frame
	rate, the last scan's time, the newest mask's age, how many masks reached the layout
	engine, and the latency from a frame's arrival to the engine having its obstacles.

*touch play* _file.csv_
	Plays scripted touch points through a touch screen of the compositor's own making
	(for tests and demos): rows *t_ms,touch,x,y,down* (milliseconds from now, a finger
	from 0 to 15, a table point, 1 while the finger is down); a first line naming the
	columns is skipped. A bad row is refused with its file and line and nothing is played;
	fingers a script leaves down are lifted at its end.

*tablet play* _file.csv_
	Moves a scripted pen over a drawing tablet of the compositor's own making (for tests
	and demos): rows *t_ms,x,y,near,tip,pressure* (milliseconds from now, a table point,
	1 while the pen is over the tablet, 1 while its tip touches, pressure from 0 to 1).
	The pen reaches a window that speaks tablet-v2 as a pen and any other as the pointer,
	its tip the left button. A bad row is refused with its file and line and nothing is
	played; a pen the script leaves near stays there.

*gesture swipe* _fingers_ _dx_ _dy_, *gesture pinch* _fingers_ _scale_ [_degrees_], *gesture hold* _fingers_
	A gesture on a touchpad of the compositor's own making (for tests and demos), played
	at once in five steps: fingers (1 to 5) moving together by _dx_, _dy_, spreading to
	_scale_ while turning by _degrees_ clockwise, or resting. It goes, as a real
	touchpad's does, to the window under the pointer (pointer-gestures).

*plain* _id_
	The bubble as its whole window, unwarped, on top; again, and it is warped and placed
	as before (*bind ... plain* in *bubbles*(5) does it for the focused bubble).

*fullscreen* _id_ *on*|*off*, *maximize* _id_ *on*|*off*
	As the window's own request: it is told it is fullscreen (or maximised), given the size
	of its output (or of the table less the panels) and shown plain over it, held in place;
	*off* gives it its size, shape and place again. *list* says *fill*: *fullscreen*,
	*maximized* or *none*.

*exec* _command_...
	Starts a program in the session, through _/bin/sh_, with the compositor's environment
	(its *WAYLAND_DISPLAY*).

*focus* *next*|*prev*|_id_
	The keyboard to the next or previous bubble in stacking order, or to bubble _id_; the
	bubble comes to the front. (*focus* with three arguments is the focus change.)

*close* [_id_]
	Asks the window of bubble _id_, or of the focused bubble, to close.

*reload*
	Reads the configuration again, as *SIGHUP* does: the file *-c* named, or else the search
	of *bubbles*(5) anew (a file written since the start is found). Prints the file it read
	(*config*, or *built-in defaults*) and each line it skipped (*problems*).

*exit*
	Ends the session: the compositor answers, then quits.

*menu* [_x_ _y_]
	Opens the pie menu at table point (_x_, _y_), or at the pointer, as *Super+m* does.

*output create*
	Adds a headless output of the configured *headless-size* to the right of the others
	(sway's *create_output*) and prints its name: a table area for a projector not
	plugged in yet, or a screen to share over VNC. On a session without a headless
	backend one joins the others.

*output unplug* _name_
	Takes headless output _name_ away as if it were unplugged. As with a real output
	unplugged (or one disabled): the panels on it are closed and the bubbles whose centre
	was on it come to the nearest output that remains, whole where they fit. Only a
	headless output can be unplugged.

*output power* _name_|\* *on*|*off*
	Turns output _name_, or every output of the table, off (DPMS) or on again, as
	wlr-output-power-management does; swayidle runs it to blank the screens. A dark
	output keeps its panels and bubbles, and is still listed as enabled. Where the
	backend cannot turn an output off (headless, nested), it shows black. *stats* tells
	each output's *power*.

*interaction status*
	Every pointer's interaction mode (see *bubbles*(1)), where it is, whether a gesture is
	under way, the bubbles it has marked in group mode, the points of a stroke being drawn,
	for a finger whether it is down (*touching*),
	and its pie menu when one is open (centre, facing, path, items, whether drawn); how many
	menus were opened and drawn and how many marking gestures chose an item.

*laser status*
	Every laser pointer: its number, whether it comes from the camera or a script, where it
	points on the table, its button, and the latency from a camera frame's arrival to the
	pointer events injected for it (median, 95th percentile, over the last 1024 frames).

*laser calibrate* *red*|*green*
	Measures what the laser the camera sees now looks like as that colour (the first
	colour of a dual pointer, or its second, which holds the trigger): hold one laser on
	the table for a second. Its halo's colour is used from then on and kept in the
	*laser-colours* file (*bubbles*(5)); *sensing status* says how far along it is, and
	what was measured or why nothing was (no single dot in five seconds).

*laser play* _file.csv_
	Plays a scripted laser path through the lasers' pointer devices, the camera bypassed
	(for tests and demos): rows *t_ms,laser,x,y,button* (milliseconds from now, a laser
	number from 1, table coordinates, 0 or 1), in time order, an optional header line.
	Rows of the same time are one frame; each laser stays where its last row put it until
	the script ends, when the script's lasers go. A bad row is refused with its line
	number, and nothing plays.

*vnc connect* _host_[:_port_] [_password-file_]
	Starts *bubble-vnc*(1) for the VNC server at _host_ (a _port_ below 100 is a display
	number, 5900 + _port_; _host_::_port_ is a port as written). The remote desktop comes as
	a bubble of its own once connected. A server that asks for a password gets the first
	line of _password-file_; a password is never given on a command line.

*raise* _id_, *lower* _id_
	To the front or the back of the stack.

*clone* _id_ [_x_ _y_]
	A second bubble showing the same client, with the same shape and warp, its S centred
	at (_x_, _y_) (default: beside the original). Input in either reaches the client. The
	new bubble's id is printed (*--json*: its whole state).

*delete* _id_...
	Deletes the bubbles; when one id is unknown none is deleted. A client whose last
	bubble goes is asked to close, or keeps running hidden (*last-bubble* in
	*bubbles*(5)).

*cut* _id_...
	Takes the bubbles off the table into the cut buffer (replacing what it held); their
	clients keep running, hidden.

*paste* [_x_ _y_]
	Puts a copy of every bubble of the cut buffer back on the table, the first one's S
	centred at (_x_, _y_) (default: where it was cut). Any number of times: each paste
	gives new bubbles of the same clients.

*instantiate* _file_
	A new bubble from a closed curve traced on the table (a JSON array of [_x_, _y_]
	points in table coordinates): S is the curve, R its bounding box enlarged by a tenth
	on every side, filled by the next unassigned content (a client kept running after
	its last bubble was deleted, see *last-bubble* in *bubbles*(5)), or, when there is
	none, by a white light.

*cycle* _id_
	The bubble shows the next content on the table (in stacking order) instead of its
	own; its geometry is fitted to the new content.

*swap* _id_ _id_
	Two bubbles exchange their contents; each keeps its place.

*annotate* _id_ _file_ [*--width* _w_] [*--colour* _0xRRGGBB_]
	A stroke drawn on the bubble: a JSON array of [_x_, _y_] points in table coordinates
	(points off the bubble are left out). It is kept in the content's own coordinates, so
	every bubble showing that content draws it, warped with the content. Default: 4 pixels
	wide, red.

*clear-annotations* _id_
	Removes the strokes of the bubble's content.

*undo* _id_
	The bubble's shape, warp and pose as they were before its last operation (one level).

# EXIT STATUS

0 on success; 1 with a one-line error on standard error otherwise: the compositor refused
the request (an unknown bubble, a bad value) or cannot be reached, or the command line is
wrong (an unknown command, a missing argument, a word where a number belongs). With
*--json*, a refusal of the compositor's is also printed on standard output as
{"error": _message_, "code": _code_}, where _code_ is *invalid_argument* (the request was
wrong: an argument missing, misspelt or of the wrong kind, a word not among those the
operation takes), *unknown_bubble*, or *failed* (the operation refused what it was asked: a
value out of its range, no camera, no such output, a window that cannot be fullscreen).

# EXAMPLES

```
bubblectl list
bubblectl --json map 3 960 540
bubblectl edit 3 900 300 900 240
bubblectl rotate 3 15
```

# SEE ALSO

*bubbles*(1), *bubbles*(5)
