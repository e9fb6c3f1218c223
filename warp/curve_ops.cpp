#include "curve_ops.hpp"

#include <cmath>

namespace bubbles::warp {

namespace {
constexpr double domain_margin = 4; // content pixels between S and ∂R
}

Polygon freeform_preview(const Shape& S, const Vec2& L0, const Vec2& Lt) {
    Polygon out = S.points();
    const Vec2 drag = Lt - L0;
    const double sigma = drag.norm();
    if (!is_finite(L0) || !is_finite(Lt) || !(sigma > 0)) return out;
    for (Vec2& P : out) {
        const double w = std::exp(-(P - L0).squaredNorm() / (2 * sigma * sigma));
        P += w * drag;
    }
    return out;
}

Result<Shape> freeform_commit(const Shape& S, const Vec2& L0, const Vec2& Lt, const Rect& R) {
    if (!is_finite(L0) || !is_finite(Lt))
        return Error{ErrorCode::non_finite, "edit points must be finite numbers"};
    if ((Lt - L0).norm() == 0) return S;
    const double spacing = S.perimeter() / static_cast<double>(S.size());
    auto edited = Shape::make(freeform_preview(S, L0, Lt));
    if (!edited) return edited.error();
    Shape resampled = edited->resampled_by_spacing(spacing);
    if (auto err = check_inside(resampled, R)) return *err;
    return resampled;
}

Rect field_domain(double content_w, double content_h, const Shape& S, double margin) {
    const Rect content = Rect::from_size(content_w, content_h);
    return content.united(S.bounds().grown(margin));
}

Result<BubbleGeometry> BubbleGeometry::make(double content_w, double content_h, Shape S) {
    const Rect R = Rect::from_size(content_w, content_h);
    if (!R.valid()) return Error{ErrorCode::bad_rect, "content size must be finite and > 0"};
    if (auto err = check_inside(S, R)) return *err;
    return BubbleGeometry{content_w, content_h, std::move(S), R, Similarity{}, Vec2::Zero()};
}

Result<BubbleGeometry> align_rectangle(const BubbleGeometry& g, const Alignment& a) {
    if (!std::isfinite(a.dx) || !std::isfinite(a.dy) || !std::isfinite(a.angle) ||
        !std::isfinite(a.zoom))
        return Error{ErrorCode::non_finite, "alignment values must be finite numbers"};
    if (!(a.zoom > 1e-3 && a.zoom < 1e3))
        return Error{ErrorCode::bad_parameter, "zoom must be between 0.001 and 1000"};
    const Vec2 pivot = g.content_to_local.apply(g.S.centroid());
    // delta(p) = pivot + zoom·Rot(angle)·(p − pivot) + (dx, dy)
    Similarity delta{a.zoom, a.angle, Vec2::Zero()};
    delta.translation = pivot + Vec2(a.dx, a.dy) - delta.apply(pivot);
    BubbleGeometry out = g;
    out.content_to_local = delta.compose(g.content_to_local);
    // S keeps its place in the local frame; in content coordinates it moves the other way.
    const Similarity to_content = out.content_to_local.inverse().compose(g.content_to_local);
    Polygon pts;
    pts.reserve(g.S.size());
    for (const Vec2& p : g.S.points()) pts.push_back(to_content.apply(p));
    auto S = Shape::make(std::move(pts));
    if (!S) return S.error();
    out.S = std::move(S).value();
    out.R = field_domain(g.content_w, g.content_h, out.S,
                         domain_margin * std::max(1.0, 1 / out.content_to_local.scale));
    return out;
}

BubbleGeometry change_focus(const BubbleGeometry& g, const Vec2& L0, const Vec2& Lt, double gain) {
    BubbleGeometry out = g;
    if (!is_finite(L0) || !is_finite(Lt) || !std::isfinite(gain)) return out;
    // The drag is in the local frame; the offset is in content pixels.
    const Similarity to_content = g.content_to_local.inverse();
    const Vec2 v = gain * (to_content.apply(Lt) - to_content.apply(L0));
    out.focus_offset += v;
    out.focus_offset.x() = std::clamp(out.focus_offset.x(), -g.content_w, g.content_w);
    out.focus_offset.y() = std::clamp(out.focus_offset.y(), -g.content_h, g.content_h);
    return out;
}

Result<double> vary_delta(double current, double factor, double lo, double hi) {
    if (!std::isfinite(current) || !std::isfinite(factor) || !(factor > 0))
        return Error{ErrorCode::bad_parameter, "factor must be a finite number > 0"};
    return std::clamp(current * factor, lo, hi);
}

} // namespace bubbles::warp
