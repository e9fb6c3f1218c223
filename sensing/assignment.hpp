// Optimal assignment of rows to columns (the Hungarian method, in the shortest augmenting
// path form of Jonker and Volgenant). OpenCV has no public solver for it, and the problems
// here are tiny (laser tracks against the dots of one frame), so a plain O(n³) one serves.
#pragma once

#include <vector>

namespace bubbles::sensing {

// cost is rows × columns (row-major, any sizes); entries at or above `forbidden` may not be
// chosen. Returns, per row, the column it gets or -1, so that the sum of the chosen costs is
// least among the assignments that match as many rows as possible.
std::vector<int> assign_min_cost(const std::vector<std::vector<double>>& cost, double forbidden);

} // namespace bubbles::sensing
