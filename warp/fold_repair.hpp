// Where the context ring is compressed hard (a small V_Δ or D_Δ), neighbouring rows of the
// warping grid land closer together than the sagitta of the chords between their vertices
// on the curved ring, so the piecewise-linear mesh folds although the mapping does not. A
// finer grid does not help: the rows' spacing shrinks with it. Sliding the vertices of the
// folded triangles along their own field lines, by a bounded amount, restores the
// triangles' orientation while every vertex stays on the line the mapping put it on.
#pragma once

#include "geometry.hpp"
#include "warp_mesh.hpp"

#include <functional>
#include <vector>

namespace bubbles::warp {

struct FoldRepair {
    int folds_before = 0;
    int folds_after = 0;
    int vertices_moved = 0;
    double largest_move = 0; // content pixels
};

// How far a vertex may slide along its line: towards S, and away from it (the ring's outer
// limit, so the context keeps its width). A zero direction keeps the vertex in place.
struct Slide {
    Vec2 towards_focus = Vec2::Zero();
    double inwards = 0, outwards = 0; // content pixels, ≥ 0
};

// warped: the W×H grid's warped points, row by row, changed in place. slide(k) is asked
// only for vertices of folded triangles.
FoldRepair settle_folds(int W, int H, const Rect& R, std::vector<Vec2>& warped,
                        const std::function<Slide(size_t)>& slide);

} // namespace bubbles::warp
