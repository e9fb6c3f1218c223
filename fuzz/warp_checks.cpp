#include "warp_checks.hpp"

#include "fuzz_target.hpp"

#include <cmath>

namespace bubbles::fuzz {

namespace {

warp::WarpParams small_params(uint8_t selector) {
    const warp::ContextMode modes[] = {warp::ContextMode::potential, warp::ContextMode::distance,
                                       warp::ContextMode::convex};
    const auto solver = selector & 4 ? warp::SolverKind::paper : warp::SolverKind::fast;
    warp::WarpParams params = warp::pipeline_defaults(solver);
    params.field_M = 24;
    params.field_N = 18;
    params.grid_W = 10;
    params.grid_H = 8;
    params.mode = modes[selector % 3];
    params.V_delta = 0.02 + 0.05 * ((selector >> 3) & 7);
    params.max_iterations = 20000;
    return params;
}

} // namespace

void check_mapping(const warp::Warp& warp, const std::vector<warp::Vec2>& points) {
    const warp::InverseLookup inverse(warp.mesh);
    const warp::Rect& R = warp.mesh.rect();
    const double slack = 1e-6 * (R.width() + R.height());
    for (const auto& p : points) {
        if (const auto uv = warp.mesh.forward(p)) {
            require(warp::is_finite(*uv), "the forward map of a point in R is finite");
            require(R.contains(*uv, slack), "the forward map keeps a point in R");
        }
        if (const auto xy = inverse.content_at(p)) {
            require(warp::is_finite(*xy), "the inverse map of a point on the bubble is finite");
            require(R.contains(*xy, slack), "the inverse map gives a point of R");
        }
    }
}

void check_warp(warp::Warper& warper, const warp::Shape& S, const warp::Rect& R, uint8_t selector) {
    const auto result = warper.compute(S, R, small_params(selector));
    if (!result) {
        require(!result.error().message.empty(), "a refused warp says why");
        return;
    }
    const warp::Warp& warp = *result;
    const double slack = 1e-6 * (R.width() + R.height());
    for (const auto& uv : warp.mesh.warped()) {
        require(warp::is_finite(uv), "every warped vertex is finite");
        require(R.contains(uv, slack), "every warped vertex lies in R");
    }
    std::vector<warp::Vec2> probes = S.points();
    for (const auto& xy : warp.mesh.content_points()) probes.push_back(xy);
    probes.push_back(R.center());
    check_mapping(warp, probes);
}

} // namespace bubbles::fuzz
