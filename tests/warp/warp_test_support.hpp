#pragma once

#include "warp/warp.hpp"

#include <gtest/gtest.h>

namespace bubbles::warp::testing {

inline const Rect test_rect = Rect::from_size(800, 600);

inline Warp compute_or_fail(const Shape& S, const WarpParams& p, const Rect& R = test_rect) {
    Warper w;
    auto r = w.compute(S, R, p);
    if (!r) ADD_FAILURE() << r.error().message;
    return std::move(r).value();
}

inline WarpParams fast_params(ContextMode mode = ContextMode::potential,
                              double delta = WarpParams{}.V_delta) {
    WarpParams p = pipeline_defaults(SolverKind::fast);
    p.mode = mode;
    if (mode == ContextMode::potential)
        p.V_delta = delta;
    else
        p.D_delta = delta;
    return p;
}

} // namespace bubbles::warp::testing
