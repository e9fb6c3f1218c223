bubbles(1)

# NAME

bubbles - a Wayland compositor whose windows are freeform display bubbles

# SYNOPSIS

*bubbles* [_options_]

# DESCRIPTION

*bubbles* is a Wayland compositor for projector-and-camera tabletops and ordinary PCs. Every
window of an ordinary application (xdg-shell or Xwayland) is shown as a display bubble: its
content is warped by a potential-field mapping so that a focus shape shows it undistorted and
the rest of the window is compressed into a context ring around it. Pointer and touch input
are mapped back through the inverse warp, so applications work normally inside their bubbles.

Started from a text console it runs on DRM through libseat; inside a Wayland or X11 session
it opens a window; with *WLR_BACKENDS=headless* it runs without any display.

When it is up, *bubbles* prints *WAYLAND_DISPLAY=*_name_ (and *DISPLAY=*_name_ when Xwayland
is on) on standard output, and exports *WAYLAND_DISPLAY*, *XDG_CURRENT_DESKTOP*,
*XDG_SESSION_TYPE*, *DISPLAY*, *XCURSOR_THEME* and *XCURSOR_SIZE* to the systemd user
manager and the D-Bus activation environment where they exist.

Menus, popovers and tooltips of a window are not warped: they show upright, one pixel to a
pixel, above the bubbles, hanging from the place where the bubble shows what opened them (a
button, the pointer), kept on the output there, and take clicks where they show.

# OPTIONS

*-s, --startup* _command_
	Runs _command_ with _/bin/sh_ once the compositor is up.

*-c, --config* _file_
	Reads _file_ instead of the default configuration (see *bubbles*(5)).

*-C, --check-config*
	Reports every problem of the configuration as _file_:_line_: _message_ and exits, with
	status 1 when there was one.

*-d, --debug*
	Logs everything, wlroots' messages included.

*-q, --quiet*
	Logs errors only.

*-v, --version*
	Prints the version and exits.

*-h, --help*
	Prints a short help and exits.

# POINTER

Clicks go to the application under the pointer, through the bubble's inverse warp; a click
raises its bubble and gives it the keyboard. Super and the left button held on a bubble drag
it: it follows the pointer, other bubbles give way, and when let go it glides on with the
drag's speed (with the layout engine on; see *layout* in *bubbles*(5)). Super and the right
button resize its window by the corner nearest the pointer, the opposite corner staying
where it is. An app that draws its own title bar and borders (client-side decorations)
moves and resizes its bubble the same way when they are dragged. Resting the pointer at a
bubble's outer edge scrolls its content into the focus (*edge-scroll*).

Laser pointers seen by the camera (*sensing-camera* in *bubbles*(5)) are pointers too: the
dot moves the pointer, the laser's trigger (its dot blinking, or turning green) is the left
button, and each laser's spot is drawn on the table in its own colour. Several lasers work
at once, sharing the seat or each with a seat of its own (*laser-seats*).

# KEYS

The configuration installed with *bubbles* binds the keys of a desktop session (*bind* in
*bubbles*(5) changes them): *Super+Return* a terminal (foot), *Super+d* a launcher
(fuzzel: type a program's name and press Return), *Super+q* closes the focused window,
*Alt+Tab* and *Alt+Shift+Tab* go through the bubbles, *Super+f* shows the focused bubble as
its whole window, unwarped, until pressed again, *Super+m* opens the pie menu,
*Super+[* and *Super+]* turn the focused bubble, *Super+=* and *Super+-* scale it,
*Super+z* undoes its last operation, *Super+Delete* deletes it, *Super+c* clones it,
*Super+Tab* shows the next content in it, *Super+Shift+c* reads the configuration again and
*Super+Shift+e* ends the session, *Super+l* locks it (swaylock, through ext-session-lock-v1:
input reaches the locker alone, no binding runs, and the session stays locked, showing the
*lock-colour*, should the locker die, until a new locker unlocks it). A launcher or panel on the layer shell that asks for the
keyboard gets it when it shows (or, on demand, when clicked), and the keyboard goes back to
the focused bubble when it goes.

# MODES AND THE PIE MENU

Every pointer (the mouse, each laser, each finger on a touch screen) has an interaction
mode of its own, chosen in the pie menu. The menu opens at empty table: a right click
(mouse), the trigger (laser), a long touch (a finger held still for half a second), or
*Super+m* at the pointer; a finger then taps its items. It faces the table edge nearest to where it opens, so its labels
are upright for the person standing there. Point at an item and click to choose it; an
item with an arrowhead at the rim opens its submenu in place; a click on the centre or
anywhere outside closes the menu and does nothing else. A marking gesture is quicker:
press at empty table, move in the direction of an item and release at once; the menu is
not even drawn. For an item of a submenu, stroke toward the submenu (80 pixels or more),
then on toward the item, and release: a compound mark. Held still for a moment during a
press, the menu (or the submenu the mark has reached) shows. The current mode shows in a
small badge beside the pointer (none in *navigate*).

*Navigate*
	Input goes to the app under the pointer, through the inverse warp (the default).

*Transform ▸ Move*
	Drag a bubble; others give way, and let go it glides on with the layout engine.

*Transform ▸ Rotate*
	Drag about a bubble: it turns about its centre by the angle the drag sweeps.

*Transform ▸ Scale*
	Drag away from a bubble's centre to enlarge it, towards it to shrink it.

*Transform ▸ Push*
	Flick a bubble: it flies off with the flick's velocity.

*Delete*
	Click a bubble to delete it.

*Clone*
	Drag from a bubble: a copy appears where you let go.

*View ▸ Focus*
	Drag a bubble's content under its focus (focus change).

*View ▸ Potential*
	Drag down on a bubble to widen its context ring (lower V_Δ), up to narrow it.

*View ▸ Align*
	Drag the rectangle R of a bubble about its focus: taken inside the focus, the content
	moves under it; taken in the context ring, it turns and zooms about the focus's centre,
	the point taken staying under the pointer (rectangle alignment).

*Shape ▸ Trace*
	Draw a closed curve on empty table: it becomes a new bubble with that focus shape,
	showing content that waits for a bubble, or a light (a curve that goes on past where it
	began is closed where it first crosses itself). On a table with no bubble at all every
	pointer traces without the menu, in navigate mode: the mouse with its left button, a
	laser with its trigger held and moved beyond the menu's inner ring; a laser's trigger
	pulled without moving still opens the menu. In trace mode a laser traces the same way.

*Shape ▸ Freeform*
	Drag a point of a bubble's focus outline: the outline follows (the paper's equation 5),
	drawn as dots, and the bubble is warped through it on a coarser grid while you drag;
	let go, the full warp is computed. An outline that would cross itself is refused and
	the old one stays.

*Group*
	Click bubbles to mark them (ringed with orange dots): the marked bubbles are bonded
	into a group at once, and drift together. The first click on a bubble that is in a
	group marks the whole group, to add to it or take from it; click a marked bubble again
	to take it out. A press at empty table ends the marking.

*Content ▸ Cut*
	Click a bubble to take it off the table into the cut buffer; its app keeps running.

*Content ▸ Paste*
	Click anywhere: what was cut last is put there, as often as you click.

*Content ▸ Cycle*
	Click a bubble: it shows the next content on the table instead of its own.

*Content ▸ Annotate*
	Draw on a bubble: the stroke stays on its content and shows on every bubble of it.

# SIGNALS

*SIGHUP* re-reads the configuration (the file *-c* named, or the search of *bubbles*(5)
anew, so that a file written since the start is found); every bubble stays. *SIGINT* and *SIGTERM* end the
compositor. Ctrl+Alt+BackSpace ends it too (not while the session is locked); Ctrl+Alt+F1...F12 switch virtual terminals on a
DRM session.

# ENVIRONMENT

*WLR_BACKENDS*, *WLR_RENDERER*, *WLR_HEADLESS_OUTPUTS*, *WLR_LIBINPUT_NO_DEVICES*
	As for every wlroots compositor: *WLR_BACKENDS=headless WLR_RENDERER=pixman* runs
	without a display or GPU.

*XDG_CONFIG_HOME*, *XDG_CONFIG_DIRS*
	Where the configuration is looked for (see *bubbles*(5)).

*XDG_SESSION_TYPE*
	Set to *wayland* for everything *bubbles* starts, whatever session it was started
	from: Qt 5 reads it to choose its Wayland platform (Qt's *qtwayland5*), where it would
	otherwise go to Xwayland.

*XCURSOR_THEME*, *XCURSOR_SIZE*
	The cursor theme the compositor draws, unless *cursor-theme* names one; set for what it
	starts to the theme and size in use.

# FILES

_$XDG_CONFIG_HOME/bubbles/config_, _$XDG_CONFIG_DIRS/bubbles/config_
	The configuration; the one installed is _$sysconfdir/xdg/bubbles/config_, and it is
	built into the program for when there is no file at all.

_$XDG_STATE_HOME/bubbles/laser-colours_
	The laser colours measured by *bubblectl laser calibrate* (see *bubbles*(5)), read when
	sensing starts.

_$XDG_STATE_HOME/bubbles/layout.json_ (_~/.local/state/bubbles/layout.json_)
	Every bubble's shape, warp and pose, its content's annotations, whether it is pinned,
	its group, and whether it is in the cut buffer; written atomically a moment after each
	change (and where the layout engine brings bubbles to rest) and given back to the same
	app (app_id and title, or app_id alone with *restore-match app-id*; same window size)
	when it comes back, also after a crash. Lights are saved with their colour and
	intensity and lit again at the next start; one put out stays out. A corrupt file is
	reported, moved aside as _layout.json.corrupt_, and the compositor starts with defaults.
	When the file cannot be written (a full disk), the last layout saved stays as it was,
	the error is logged once, and saving is tried again every 2 seconds until it works.

_share/wayland-sessions/bubbles.desktop_
	The session entry display managers offer.

# SEE ALSO

*bubbles*(5), *bubblectl*(1), *warp-tool*(1)
