// Shapes straight from bytes (pairs of floats after R's size, then a mode byte), so that
// the fuzzer reaches the geometry's corner cases (slivers, spikes, collinear runs,
// denormals, NaN, infinities) without first learning JSON. Every outline is either refused
// by Shape::make_inside with a reason or warped with the warp's promises kept.
#include "fuzz_target.hpp"
#include "warp_checks.hpp"

#include <cstring>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace bubbles;
    static warp::Warper warper;
    if (size < 1 + 2 * sizeof(float)) return 0;
    const uint8_t selector = data[0];
    ++data;
    --size;
    auto next = [&] {
        float f = 0;
        std::memcpy(&f, data, sizeof f);
        data += sizeof f;
        size -= sizeof f;
        return static_cast<double>(f);
    };
    const double w = next(), h = next();
    warp::Polygon outline;
    while (size >= 2 * sizeof(float) && outline.size() < 256) {
        const double x = next(), y = next();
        outline.push_back({x, y});
    }
    const warp::Rect R = warp::Rect::from_size(w, h);
    auto S = warp::Shape::make_inside(std::move(outline), R);
    if (!S) {
        fuzz::require(!S.error().message.empty(), "a refused outline says why");
        return 0;
    }
    fuzz::check_warp(warper, *S, R, selector);
    return 0;
}
