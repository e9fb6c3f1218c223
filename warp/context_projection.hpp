// Context handling of paper 4.1: the hyperbolic projections that compress R \ S into the
// context ring C.
#pragma once

#include <cmath>

namespace bubbles::warp {

// Equation 3: the potential a point of potential V_P moves to, for V_focus = V_S > V_P.
inline double project_potential(double V_focus, double V_P, double V_delta) {
    const double d = V_focus - V_P;
    return V_focus - d / std::sqrt((d / V_delta) * (d / V_delta) + 1);
}

// Equation 4: the distance from S along the field line that a point at distance D_PS moves
// to; it never exceeds D_delta, the constrained width of C.
inline double project_distance(double D_PS, double D_delta) {
    return D_PS / std::sqrt((D_PS / D_delta) * (D_PS / D_delta) + 1);
}

} // namespace bubbles::warp
