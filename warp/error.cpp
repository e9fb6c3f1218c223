#include "error.hpp"

namespace bubbles::warp {

const char* error_code_name(ErrorCode code) {
    switch (code) {
    case ErrorCode::too_few_points:
        return "too-few-points";
    case ErrorCode::zero_area:
        return "zero-area";
    case ErrorCode::self_intersection:
        return "self-intersection";
    case ErrorCode::non_finite:
        return "non-finite";
    case ErrorCode::shape_outside_rect:
        return "shape-outside-rect";
    case ErrorCode::bad_rect:
        return "bad-rect";
    case ErrorCode::bad_parameter:
        return "bad-parameter";
    }
    return "unknown";
}

} // namespace bubbles::warp
