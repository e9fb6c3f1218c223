warp-tool(1)

# NAME

warp-tool - compute the bubble warp of a focus shape

# SYNOPSIS

*warp-tool map* --shape _FILE.json_ [_OPTIONS_] [--json]

*warp-tool invert* --shape _FILE.json_ --points _FILE.json_ [_OPTIONS_] [--json]

# DESCRIPTION

*warp-tool* computes the mapping M of a bubble: the content rectangle R is warped so that
the focus shape S keeps its content undistorted and the rest is compressed into a context
ring C around it.

*map* prints the warping grid: _grid_ [W, H], _content_ (the content points, row by row),
_warped_ (their images) and _outline_ (the border of the bubble, ∂C₂).

*invert* maps each point [u, v] of the points file back to its content point [x, y], or
null where the point lies outside the bubble.

The shape file is {"rect":[w,h], "shape":[[x,y],...]} in content pixels. The shape must be
a simple polygon of at least three points with an area, inside the rectangle.

# OPTIONS

*--field* _M_x_N_
	Nodes of the potential field (default 100x75).

*--grid* _W_x_H_
	Vertices of the warping grid (default 40x30).

*--vdelta* _V_
	Context by potential difference (equation 3 of the paper). The potentials are
	V_S = 0.1 on S and V_R = 0 on the border of R; small values clip to S, large ones
	give back the rectangle (default 0.12).

*--ddelta* _D_
	Context of constrained width: no content point lies farther than D pixels from S
	along its field line (equation 4).

*--mode* _potential_|_distance_|_convex_
	The context projection; *convex* replaces field lines by rays through the centre of
	mass of S, meant for convex shapes.

*--solver* _paper_|_fast_
	*paper*: successive over-relaxation with Chebyshev acceleration and Euler tracing,
	as in the paper. *fast* (default): multigrid-preconditioned conjugate gradients and
	adaptive Runge-Kutta tracing.

*--json*
	Print JSON; otherwise a one-line summary.

# EXIT STATUS

0 on success. 2 on bad input, with one line on standard error that names the problem.

# SEE ALSO

*warp-viz*, *warp-bench* (both print --help).
