bubble-vnc(1)

# NAME

bubble-vnc - a remote desktop over VNC as a window, hence a bubble

# SYNOPSIS

*bubble-vnc* _host_[:_port_] [*--password-file* _file_] [*--jpeg-quality* _n_] [*--trace-pixel* _x_,_y_] [*--verbose*]

# DESCRIPTION

*bubble-vnc* connects to a VNC (RFB) server and shows its desktop as an ordinary Wayland
window, one remote pixel per surface pixel, so that *bubbles*(1) shows it in a bubble like
any other app and maps pointer input back through the inverse warp. It is how a laptop is
remoted onto the table without moving its apps or data.

Pointer motion, buttons and the wheel, keys (as keysyms; as QEMU extended key events with
the key's XT code as well when the server takes them and the keyboard is a physical one)
are sent to the server. The clipboard goes both ways: the server's cut text becomes the
seat's selection, and text another client selects while *bubble-vnc* has the keyboard focus
is sent to the server. The window follows the remote desktop's size when the server
changes it.

Network traffic runs on a thread of its own: the window keeps answering the compositor
whatever the network does. When the server goes away, or sends what cannot be decoded, the
last picture stays, dimmed, with a note saying why and when the next attempt is; attempts
follow each other after 0.25 s, doubling up to 8 s. Each new reason is printed once on
standard error. A server announcing a desktop larger than 7680x4320 pixels (or 8192 on a
side) is refused.

Encodings asked for, best first: tight, zrle, copyrect, hextile, raw. Pictures are kept
exact unless *--jpeg-quality* allows tight to use JPEG.

# ADDRESSES

_host_:_n_ with _n_ below 100 is display _n_, port 5900 + _n_, as vncviewer reads it;
_host_::_port_ and _host_:_port_ with a larger number are the port as written. No port is
display 0.

# OPTIONS

*--password-file* _file_
	The password, if the server asks for one: the file's first line. A warning is printed
	when others may read the file. Without this option the password is asked for on the
	terminal *bubble-vnc* was started from, if any. A password is never taken from the
	command line, where every user of the machine can read it, and never written to a log.

*--jpeg-quality* _n_
	Lets tight encoding use JPEG at quality _n_ (0 to 9): less traffic on slow links, at
	the cost of blurred fine print.

*--trace-pixel* _x_,_y_
	For every frame the compositor draws, prints *presented* _ns_ _0xRRGGBB_ on standard
	output: the time of the repaint (CLOCK_MONOTONIC, in nanoseconds, to the millisecond)
	and the colour of that remote pixel. This is how *make bench-vnc* times a change from
	the server to the table.

*--verbose*
	Prints libvncclient's own messages.

# EXIT STATUS

0 when the window was closed, 1 when the compositor went away or could not be reached,
2 for a wrong command line or an unreadable password file.

# SEE ALSO

*bubbles*(1), *bubblectl*(1)
