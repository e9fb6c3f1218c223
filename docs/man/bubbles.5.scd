bubbles(5)

# NAME

bubbles - configuration of the bubbles compositor

# DESCRIPTION

*bubbles* reads the file given with *-c*, or else _$XDG_CONFIG_HOME/bubbles/config_
(_~/.config/bubbles/config_ when *XDG_CONFIG_HOME* is unset), or else _bubbles/config_ in
each directory of *XDG_CONFIG_DIRS* (_/etc/xdg_ when unset), or else the configuration
installed with the program (_$sysconfdir/xdg/bubbles/config_). The first file found is the
only one read. Without any file, the installed configuration applies as it is built into
the program: its key bindings, every other setting at its default. To make it yours, copy
the installed file to _~/.config/bubbles/config_ and edit it.

The file holds one directive a line: a name, then its arguments, separated by blanks. A line
that starts with *#* is a comment, and so is the rest of a line from a *#* that stands alone
between blanks outside quotes (so *background #202830* keeps its colour).

A line that cannot be understood is reported as _file_:_line_: _message_ and skipped; every
other line still applies and the compositor starts. *bubbles -C* checks a file without
starting. *SIGHUP* reloads the file and keeps every bubble.

# DIRECTIVES

*keyboard-layout* _layout_, *keyboard-variant* _variant_, *keyboard-options* _options_, *keyboard-model* _model_
	The XKB keymap of real keyboards (virtual keyboards bring their own). Defaults: the
	system's XKB defaults.

*repeat-rate* _keys-per-second_
	Key repeat rate, 0 to 1000. Default: 25.

*repeat-delay* _milliseconds_
	Delay before a held key repeats, 1 to 10000. Default: 600.

*focus-shape* *blob*|*kidney*|*star*|*rect*
	The focus shape S a new bubble starts with, fitted to its window. Default: *blob*.

*vdelta* _value_
	V_Δ of the hyperbolic projection (paper equation 3), 0.0001 to 1000000: small values
	clip the window to its focus shape, large ones give back the rectangle. Default: 0.12.

*warp-field* _columns_ _rows_
	The nodes of the potential field solved for each new bubble, 16 to 400 across and 12
	to 300 down: fewer make warps faster to solve and coarser (a slow machine, many
	bubbles), more make them finer. Default: 100 75.

*background* *#*_rrggbb_
	The colour of the table where no bubble is. Default: #202830.

*headless-size* _width_*x*_height_
	The size of headless outputs. Default: 1920x1080.

*xwayland* *on*|*off*
	Whether X11 applications can run (through Xwayland, started when the first one
	connects). Default: on.

*last-bubble* *close*|*hide*
	What happens to a client when its last bubble is deleted: it is asked to close, or it
	keeps running without a bubble. Default: close.

*lock-colour* _#rrggbb_
	What a locked output shows where the locker draws nothing: where it has no surface yet,
	or once it died without unlocking. Default: #000000.

*edge-scroll* *on*|*off*
	A pointer brought toward the outer edge of a bubble's context ring (the last 16
	pixels inside its outline) and resting there scrolls the content into S, as the
	focus-change operation does, easing in, until it moves away or the content's edge
	reaches S's edge (the content keeps covering S). Nothing scrolls while a button is
	held, while a menu or tooltip of the window is open, or while the pointer rests where
	it clicked: header bars, menu bars and toolbars there stay put. One scroll is one
	step for *undo*. Default: on.

*menu-delay* _milliseconds_
	How long a press held still at empty table (or on a bubble, in a mode that opens the
	menu there) waits before the pie menu is drawn, 0 to 10000. A mark, a press moved
	toward an item before then, chooses without the menu ever showing. Default: 300.

*edge-scroll-dwell* _seconds_
	How long the pointer rests at the edge before the scroll starts (0 to 10). Default:
	0.8.

*edge-scroll-speed* _pixels_
	How fast the content slides at full speed, in content pixels a second (1 to 20000).
	Default: 400.

*cursor-theme* _name_ [_size_]
	The cursor theme (an XCursor theme, as in _/usr/share/icons_) and its size in pixels
	(8 to 256; else *XCURSOR_SIZE* as bubbles was started with, else 24). The compositor
	draws it, gives its arrow to Xwayland for X windows that set no cursor of their own,
	and sets *XCURSOR_THEME* and *XCURSOR_SIZE* for the programs it starts. Applied again
	on reload. Default: *XCURSOR_THEME* as bubbles was started with, else the default
	theme.

*restore-match* *app-id-and-title*|*app-id*
	Which saved layout a returning app gets (layouts are kept in
	_$XDG_STATE_HOME/bubbles/layout.json_): the one saved for the same app id and window
	title, or for the same app id whatever the title is now (for apps that put changing
	things in their title, as terminals do). Default: app-id-and-title.

*layout* *on*|*off*
	Whether the layout engine runs: bubbles are rigid bodies that keep off obstacles, off
	each other and on the table; new bubbles go where there is most room. Off, bubbles stay
	exactly where they are put and may overlap. Default: on.

*auto-fit* *on*|*off*
	With the layout engine: a bubble that finds no free place large enough shrinks until
	it fits among the obstacles and the other bubbles (to a fifth of its size at most),
	and grows back once there is room again (when the obstacles change). Default: off.

*layout-damping* _per-second_
	How fast a moving bubble slows down (0 to 100): its speed falls by a factor e in
	1/_per-second_ seconds. Default: 3.

*obstacle-margin* _pixels_
	Free surface kept around every obstacle (0 to 200). Default: 8.

*bond-length* _pixels_
	Grouped bubbles are drawn together until their outlines are this close (0 to 2000).
	Default: 40.

*bond-stiffness* _hertz_
	The natural frequency of a group's elastic bonds (0.05 to 20). Default: 1.5.

*bond-damping* _ratio_
	The bonds' damping ratio (0 to 10; 1 is critically damped). Default: 0.8.

*sensing-camera* _source_|*off*
	The camera that looks at the table, for the sensing thread (paper 5.1): a V4L2 device
	(_/dev/video0_ or _0_), a video file, an image sequence (_frame\_%04d.png_), an image, or
	a simulated table (*sim:*_scene.json_, see *bubbles-sense*(1)). Its frames are scanned
	off the main loop; surface that does not show the projected stripes cleanly (clutter,
	dark or uneven objects, shadows of hands) becomes obstacles for the layout engine, in
	place of any mask loaded with *bubblectl obstacles load*. Without
	*sensing-calibration* the camera's picture is taken as the whole table. Who projects the
	stripes is *sensing-pattern*'s choice. A camera that is missing or stops is reported once and opened again
	with back-off; the compositor never waits for it. A video file or an image sequence
	plays once, at *sensing-camera-rate*, and its end is reported once. Without a
	calibration, a picture of another size than the table is stretched over the whole
	table. Laser dots in its frames become pointers (see LASER POINTERS). Default: off.

*sensing-calibration* _file_|*none*
	The camera→table calibration written by *bubbles-sense calibrate*: frames are warped
	onto the table before they are scanned, and the stripes' period is then in table
	pixels. A file that cannot be read keeps sensing off, with the reason in *bubblectl
	sensing status*. Default: none (the camera's picture is taken as the table).

*sensing-pattern* *external*|*interleaved*|*scan*
	Who projects the stripes the camera looks for. *external*: a projector of their own
	(or, in a simulated scene, the scene's stripes). *interleaved*: the compositor itself,
	in pattern frames between the table's ordinary frames, at *sensing-pattern-rate*; the
	camera must take its pictures during them (a camera triggered by the projector), and
	on anything but a fast DLP projector people see the stripes flicker. *scan*: the
	compositor shows the stripes alone, all the time, while the table is being scanned
	(the bubbles are not shown meanwhile); set it back to another mode and reload to see
	them again. A simulated camera takes the pattern frames as the compositor drew them.
	Default: external.

*sensing-pattern-period* _pixels_
	The pattern frames' stripe period in output pixels (2 to 1000). Default: 24.

*sensing-pattern-rate* _per-second_
	Pattern frames a second (1 to 60). Each one makes the next ordinary frame a full
	repaint. Default: 15.

*sensing-stripe-period* _pixels_
	The projected stripes' period as the camera sees them (2 to 1000). Default: 8.

*sensing-stripe-orientation* _degrees_
	Their orientation; 0 means the light varies along the camera's x (vertical stripes).
	Default: 0.

*sensing-phase* _radians_
	Surface whose stripes are shifted by more than this from the table's is an obstacle
	too: a flat raised object such as a book (0 to 3.1416; 0 turns it off). Default: 0.

*sensing-threshold* _fraction_
	Surface answering the stripe filter less than this fraction of free surface's is an
	obstacle (0.01 to 1). Default: 0.4.

*sensing-camera-rate* _per-second_
	The frame rate at which video files and image sequences play (1 to 1000); a camera
	gives its own. The blink trigger's rhythm is counted in these frames. Default: 30.

*sensing-scan* *on*|*off*
	With *off* the camera serves the laser pointers alone: no obstacle mask comes from it
	and nothing is scanned. Default: on.

# LASER POINTERS

Every laser dot the camera sees is tracked (Kalman filters per track, dots assigned to
tracks optimally, a track born after 2 frames, coasting through lost frames) and becomes a
pointer device of the compositor: it moves the pointer, its trigger is the left button, and
apps get its events through the bubble's inverse warp like a mouse's. Each laser's spot is
drawn on the table in a colour of its own; *bubblectl laser status* lists them.

The camera: set its exposure so that the projector's brightest white stays below
saturation. Then a laser's core is the only thing in the picture that saturates, and a
saturated red widget on the table is never taken for a dot. A real laser saturates every
channel at its core (a red one looks white there), so the dot's colour is read from its
halo, where no channel saturates: what each channel rose by there against what the table
showed before the dot came. Red and green lasers work as they are, over red, white or grey
content; a laser of another hue is measured with *bubblectl laser calibrate red*|*green*
(hold it on the table for a second) and the measurement kept in the *laser-colours* file
(below).

The trigger: a dual-mode pointer's second button shows in one of two ways. *Blink*: while
it is held the dot goes off and on at a steady rhythm (*laser-blink*, 3 frames off and 3 on
by default, at the camera's rate); the first gap shaped like a blink presses the button,
and the dot staying on (or away) for longer than a phase releases it. A single lost frame is
never a press. *Colour*: a green dot means the button is held.

Calibration: with *sensing-calibration* dots are mapped onto the table through the
homography, and through the per-pixel map where the table is not planar (*bubblectl
sensing calibrate* makes one).

*laser-trigger* *blink*|*colour*|*both*
	How the trigger shows. Default: both.

*laser-blink* _off_ _on_
	The blink rhythm in camera frames: _off_ 2 to 30, _on_ 1 to 30. Default: 3 3.

*laser-lost-frames* _n_
	A track that misses this many frames in a row ends (1 to 1000; never fewer than a
	blink's off phase and one). A laser whose track is gone lets go of its button.
	Default: 10.

*laser-smoothing* *off*|*on* [_min-cutoff_ _beta_]
	A One Euro filter (Casiez et al. 2012) on the laser cursors, on top of the Kalman
	filter: a resting cursor trembles less, a moving one does not lag. _min-cutoff_ in Hz
	(above 0 to 100, default 1), _beta_ 0 to 10 (default 0.007). Default: off.

*laser-seats* *shared*|*own*
	With *shared* every laser is a pointer of the one seat, as a second mouse would be. With
	*own* each laser has a _wl\_seat_ of its own (named laser-_n_) with its own pointer
	focus, so that two people click into two apps in the same frames. Apps that act on one
	seat only see lasers on their own seats as nothing: GTK 3 binds every seat but acts on
	the buttons of the first one alone, so use *shared* for GTK apps. Default: shared.

*exec* _command_
	Runs _command_ with _/bin/sh_ when the compositor starts (not on reload). May be given
	any number of times.

*privileged-clients* _program_...
	The only programs that are offered the globals which see or drive the whole session:
	the control protocol (*bubblectl*), screencopy (*grim*), export-dmabuf, data-control
	(*wl-copy*), virtual keyboards (*wtype*) and pointers, foreign-toplevel management
	(task bars), input methods, output management (*wlr-randr*, *kanshi*) and power
	(*wlopm*), gamma control
	and the input inhibitor (*swaylock*). Each _program_ is an absolute path; a client is
	the program its process runs (_/proc/PID/exe_, links resolved), so a script counts as
	its interpreter. Several lines add up; on reload the new list applies to clients
	that connect from then on. Without the directive every client that is not sandboxed
	is offered them. A sandboxed client (a Flatpak app: _/.flatpak-info_ in its root) is
	never offered them, listed or not.

The file *laser-colours* in *$XDG_STATE_HOME*/bubbles (*~/.local/state/bubbles*) keeps
the measured colours, one line each: *red*|*green* _r_ _g_ _b_, what the laser adds to the
camera's red, green and blue (a direction: three numbers from 0 up, not all 0); lines
starting with *#* are comments, and a colour the file does not name keeps its default (red
1 0.28 0.2, green 0.2 1 0.35). It is read when sensing starts; a bad line is named with the
file and its line on standard error, and the default colours are used.

# POINTING DEVICES

*input* _devices_ _setting_ _value_
	A libinput setting for touchpads, mice and touch screens, applied when a device
	appears and on reload; one setting a line, and lines for the same _devices_ add up.
	_devices_ is *\** (every one), *type:touchpad*, *type:pointer* (a mouse, a
	trackball), *type:touch* (a touch screen), or one device by the name libinput gives
	it. A device takes the *\** lines, then its kind's, then its own: the most
	particular wins. What no line sets is left as libinput has it. Devices that are not
	libinput's (virtual pointers, lasers) have no such settings. The installed
	configuration turns tapping on for touchpads.

	*tap* *enabled*|*disabled*
		A tap is a click (two fingers: right, three: middle).
	*natural_scroll* *enabled*|*disabled*
		The content follows the fingers.
	*dwt* *enabled*|*disabled*
		The touchpad is off while you type.
	*left_handed* *enabled*|*disabled*
		The left and right buttons swap.
	*middle_emulation* *enabled*|*disabled*
		Both buttons at once are the middle one.
	*accel_profile* *flat*|*adaptive*
		Pointer acceleration: none, or by the speed of the motion.
	*pointer_accel* _speed_
		From -1 (slowest) to 1 (fastest).
	*scroll_method* *none*|*two_finger*|*edge*|*on_button_down*
		How a touchpad or mouse scrolls.

# OUTPUTS

*output* _name_ _setting_...
	Settings for the output called _name_ (as *wlr-randr* lists them: *HDMI-A-1*,
	*HEADLESS-1*), applied when it appears and on reload; several on a line, and lines
	for the same output add up. A line with a bad setting is reported and applies not at
	all. What wlr-output-management clients (*wlr-randr*, *kanshi*) set later applies on
	top, until the next reload.

	*mode* _size_[*@*_hz_]
		_size_ is _width_ by _height_ in pixels, as *1920x1080*; a mode of that size (and
		rate) the output lists, or a custom one where it lists none (a headless output).
	*scale* _factor_
		0.25 to 10; apps on it are told to render at that scale.
	*transform* *normal*|*90*|*180*|*270*|*flipped*|*flipped-90*|*flipped-180*|*flipped-270*
		The output's rotation (a portrait monitor, a projector on its side, or one hung
		from the ceiling: *180*), mirrored for the *flipped* ones (a rear projector, or a
		projector over a mirror); the table shows on it as on a normal one, upright and
		readable to whoever sees it the way the output is mounted.
	*position* _x_*,*_y_
		Its place in the layout, in logical pixels; otherwise each output goes to the
		right of the last.
	*enable*, *disable*
		An output that is disabled shows nothing and takes no bubble.

# KEY BINDINGS

*bind* _keys_ _action_
	_keys_ are modifiers and a key joined by *+* (*Super+Shift+e*). Pressing the key with
	exactly those modifiers does the action, and the key goes to no app. Modifiers are *Super* (or *Logo*, *Mod4*), *Shift*, *Ctrl* (*Control*) and *Alt*
	(*Mod1*), any number of them; the key is an xkbcommon key name
	(*Return*, *q*, *Tab*, *F1*, *bracketleft*, *Delete*), in any case. A key matches by what
	it gives at its first level too, so *Alt+Shift+Tab* is Tab with Shift whatever the
	layout makes of it. Caps Lock and Num Lock change no binding. A later *bind* of the same
	keys replaces the earlier one; *SIGHUP* or the *reload* action reads them again.
	While the window with the keyboard inhibits shortcuts (keyboard-shortcuts-inhibit: a
	VNC viewer, a virtual machine), no binding runs and the keys go to it; VT switching and
	*Ctrl+Alt+Backspace* still work.

	Actions:

	*exec* _command_
		Runs _command_ with _/bin/sh_.
	*close*
		Asks the focused window to close (as its own close button would).
	*focus next*, *focus prev*
		The keyboard to the next (or previous) bubble in stacking order, which comes to
		the front; *next* again and again goes through every bubble.
	*plain*
		The focused bubble shows its whole window, unwarped, upright and at its size, on
		top; again, and it is warped and placed as before.
	*menu*
		The pie menu at the pointer (see *bubbles*(1)).
	*reload*, *exit*
		Reads this file again; ends the session.
	_operation_ [_arguments_]
		A bubble operation on the focused bubble, with the arguments *bubblectl*(1) takes
		after the bubble's id: *rotate* _degrees_, *scale* _factor_, *aspect* _ratio_,
		*vdelta* _V_, *ddelta* _D_, *move* _x_ _y_, *focus* _dx_ _dy_, *push* _vx_ _vy_,
		*align* [_dx_ [_dy_ [_zoom_ [_degrees_]]]], *mode* _name_, *pin* *on*|*off*,
		*clone* [_x_ _y_], *delete*, *cut*, *paste* (at the pointer), *cycle*, *undo*,
		*raise*, *lower*, *ungroup*, *clear-annotations*, *fullscreen* *on*|*off*,
		*maximize* *on*|*off*. A key does exactly what the same *bubblectl* command
		does: both run the operation the same way.

	A binding with an unknown modifier, key name or action, or the wrong arguments, is
	reported with its file and line and skipped.

The installed configuration binds:

[[ *Keys*
:- *Action*
|  Super+Return
:  exec foot (a terminal)
|  Super+d
:  exec fuzzel (a launcher: type a program's name, Return)
|  Super+q
:  close
|  Alt+Tab, Alt+Shift+Tab
:  focus next, focus prev
|  Super+f
:  plain
|  Super+m
:  menu
|  Super+bracketleft, Super+bracketright
:  rotate -15, rotate 15
|  Super+equal, Super+minus
:  scale 1.1, scale 0.9
|  Super+z
:  undo
|  Super+Delete
:  delete
|  Super+c
:  clone
|  Super+Tab
:  cycle
|  Super+l
:  exec swaylock -f -c 202830 (the lock screen: input reaches it alone, no binding runs)
|  Super+Shift+c
:  reload
|  Super+Shift+e
:  exit

Ctrl+Alt+BackSpace always ends the compositor, and Ctrl+Alt+F1 to F12 switch virtual
terminals on a DRM session; no binding changes them.

# EXAMPLE

```
# A German keyboard, star-shaped bubbles, a terminal at start, two more keys.
keyboard-layout de
keyboard-options ctrl:nocaps
focus-shape star
vdelta 0.2
exec foot
bind Super+t exec weston-terminal
bind Super+r rotate 90
```

# SEE ALSO

*bubbles*(1), *bubblectl*(1)
