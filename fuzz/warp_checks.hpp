// The warp's promises for any shape it accepts: every warped vertex finite and inside R, the
// forward map and its inverse on the mesh finite wherever they answer, on a grid small
// enough that a fuzzer runs thousands of shapes a second.
#pragma once

#include "warp/warp.hpp"

namespace bubbles::fuzz {

// Warps S in R in the mode the selector picks (the potential, distance and convex context
// mappings, with either solver) and checks the result.
void check_warp(warp::Warper& warper, const warp::Shape& S, const warp::Rect& R, uint8_t selector);

// Maps the points forward and back through the warp and checks the answers.
void check_mapping(const warp::Warp& warp, const std::vector<warp::Vec2>& points);

} // namespace bubbles::fuzz
