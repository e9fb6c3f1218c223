bubbles-sense(1)

# NAME

bubbles-sense - the table's sensing, offline: scan, simulate, calibrate

# SYNOPSIS

*bubbles-sense scan* *--input* _source_ (*--calibration* _file_ | *--period* _px_ *--orientation* _degrees_) *--out* _mask.png_ [*--phase* _radians_] [*--debug-dir* _dir_]

*bubbles-sense simulate* *--scene* _scene.json_ *--out* _dir_ [*--frames* _n_]

*bubbles-sense patterns* *--table* _w_x_h_ *--out* _dir_

*bubbles-sense calibrate* *--input* sim:_scene.json_|_dir_ *--table* _w_x_h_ *--out* _calibration.json_

*bubbles-sense track* *--input* _source_ [*--calibration* _file_] [*--colours* _file_] [*--rate* _fps_] [*--frames* _n_] *--out* _track.csv_

# DESCRIPTION

The sensing library of *bubbles*(1) as a command, for offline work and debugging.

*scan* runs the surface scanner on the first frame of _source_ (an image, a video file, a
camera device such as _/dev/video0_, or a simulated table *sim:*_scene.json_) and writes
the mask: white where the surface is not admissible for display (clutter, dark or uneven
surface, depth edges, shadows). With *--calibration* the picture is first warped onto the
table, and the mask is in table pixels; the stripes' period and orientation are then as the
projector drew them (8 and 0 unless given). Without one, the camera's picture is taken as the
table, and the stripes' period and orientation must be given in its pixels and degrees (0:
the light varies along x).
With *--phase*, surface whose stripes are shifted by more than _radians_ from the
table's (a flat raised object) is not admissible either. *--debug-dir* receives the
filter's response and the mask as PNGs.

*simulate* renders a scene's camera frames (camera\_NNNN.png) and their truth: the
non-admissible area (truth\_NNNN.png) and the laser dots (truth.json).

*patterns* writes the Gray-code patterns to project for calibration (pattern\_NN.png), at
the projector's (the table's) size; *calibrate* decodes the camera's pictures of them
(picture\_NN.png in _dir_, or taken by a simulated camera) into the camera→table
homography, written as JSON for *sensing-calibration* in *bubbles*(5); where the table is
not a plane, a per-pixel map goes beside it as _calibration.json_.map.

*track* follows the laser pointers in _source_ (an image sequence such as
_dir/f%04d.png_, a video file, a camera device, or *sim:*_scene.json_) as the compositor
does: dots found where the sensor saturates, their colour read from the halo (with
*--colours*, against the colours of a *laser-colours* file, see *bubbles*(5)), mapped to
the table through *--calibration*, tracked with Kalman filters per pointer, their triggers
decoded (blink or colour, see *bubbles*(5)). It writes one row per live track per frame,
under the header *frame,track,x,y,button* (x and y in table pixels, the camera's without a
calibration; button 0 or 1). Every frame of a file is tracked, in order, however long that
takes, its frames *--rate* apart (30 a second unless the file says), to its end or for
*--frames* frames; a simulated scene or a camera for *--frames* frames (300 by default).
The tracker's motion model counts in frames, so a file gives the same tracks at any
*--rate*; the rate only says how far apart they are in time.

# SCENES

A scene is a JSON object: *table* [_w_, _h_]; *stripes* {*period*, *orientation*,
*contrast*}; *table_albedo*; *ambient*; *parallax* and *shadow* (displacements per unit
of height, [_x_, _y_]); *camera* {*size*, *homography* (table to camera, 3 rows of 3),
*blur*, *noise*, *gain*}; *fps*; *seed*; *objects*, each a *box* [_x_, _y_, _w_, _h_],
*disc* [_x_, _y_, _r_] or *polygon* [[_x_, _y_], ...] with *albedo*, *height*,
*unevenness*, *appears*, *vanishes* (seconds), *velocity* [_x_, _y_] and *obstacle*
(false for what the truth leaves out); *content*, boxes the projector shows in a colour of
their own, each a *box* [_x_, _y_, _w_, _h_] and a *colour* [_r_, _g_, _b_] from 0 to 1 (a
saturated red widget, a white window); *lasers*, each with *at* and *velocity*, or a *path*
of timed way points [[_t_, _x_, _y_], ...] followed piecewise linearly (or, with *smooth*
true, as a curve through them whose velocity has no jumps), or a *lissajous* figure
{*centre*, *radius*, *frequency* (Hz), *phase* (radians), each [_x_, _y_]}; a *tremor*
of [_amplitude_, _low_, _high_] (a hand's shake, on each axis two sines of frequencies
between _low_ and _high_ Hz, together at most _amplitude_ pixels); *appears*, *vanishes*, a
*trigger* (*blink* or *colour*), *blink_off* and *blink_on* (frames), the seconds the
trigger is held as *presses* [[_from_, _to_], ...] and those the camera loses the dot as
*dropouts*; and how its dot looks to the camera: *colour* and *held_colour* [_r_, _g_, _b_] (what
each channel takes of its light, and of the second colour a colour trigger turns it),
*level* (the spot's peak in 8-bit levels: far above 255, a core that saturates every
channel), *spot* (its σ in camera pixels) and *bloom* [_σ_, _share_] (a wider halo, its
peak a share of the level). The defaults are a dot that saturates red alone.

# EXIT STATUS

0 on success; 2 with one line on standard error for bad input.

# SEE ALSO

*bubbles*(1), *bubbles*(5)
