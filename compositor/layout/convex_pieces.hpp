// A bubble's outline as the convex pieces a rigid-body engine collides. Box2D takes convex
// polygons of at most eight vertices; outlines of freeform bubbles are concave. No packaged
// library decomposes polygons short of CGAL, a large dependency for one small function, so
// this is an ear-clipping triangulation merged back into convex pieces (Hertel–Mehlhorn):
// at most four times the optimal number of pieces, and fast for the few dozen vertices an
// outline keeps after simplification.
#pragma once

#include "warp/geometry.hpp"

#include <vector>

namespace bubbles::layout {

// Drops vertices that lie within `tolerance` of the simplified outline (Douglas–Peucker),
// then merges vertices closer than `weld` and repeats with a coarser tolerance until at most
// `max_vertices` remain. The result keeps the input's orientation.
warp::Polygon simplify_outline(const warp::Polygon& outline, double tolerance, double weld,
                               size_t max_vertices);

// Convex pieces covering a simple polygon (either orientation); each is counter-clockwise in
// a y-up frame (positive signed area), has at most max_piece_vertices vertices and an area of
// at least min_area. Empty for a degenerate polygon.
std::vector<warp::Polygon> convex_pieces(const warp::Polygon& polygon, size_t max_piece_vertices,
                                         double min_area);

} // namespace bubbles::layout
