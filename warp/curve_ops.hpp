// The warping operations of paper section 6.1 as pure geometry: freeform editing of S,
// rectangle alignment, focus change and potential variation. The compositor's operations
// call these and nothing else computes them.
#pragma once

#include "error.hpp"
#include "shape.hpp"

namespace bubbles::warp {

// Equation 5: every curve point moves by a Gaussian-weighted share of the drag L_t − L₀,
// with σ(t) = ‖L_t − L₀‖. The preview while dragging; it may not be a valid shape.
Polygon freeform_preview(const Shape& S, const Vec2& L0, const Vec2& Lt);

// Applies the drag on release: the deformed curve is resampled at the original spacing and
// validated. A curve that would intersect itself, or leave R, is refused (the caller keeps
// the old one). A drag of length zero returns S unchanged.
Result<Shape> freeform_commit(const Shape& S, const Vec2& L0, const Vec2& Lt, const Rect& R);

// Where a bubble's content sits relative to its focus shape.
struct BubbleGeometry {
    double content_w = 0, content_h = 0; // client content, pixels
    Shape S;                             // focus shape, content coordinates
    Rect R;                              // field domain, content coordinates; ⊇ content
    Similarity content_to_local;         // content coordinates → the bubble's local frame
    Vec2 focus_offset = Vec2::Zero();    // texture displacement of focus change (eq. 6)

    // Default geometry: R is the content rectangle, S as given, identity placement.
    static Result<BubbleGeometry> make(double content_w, double content_h, Shape S);
    // Texture (surface) coordinates of a content-frame point.
    Vec2 surface_point(const Vec2& content) const { return content - focus_offset; }
};

// The smallest R that holds the content and S with a margin on every side.
Rect field_domain(double content_w, double content_h, const Shape& S, double margin);

// Rectangle alignment: R (with the content) is moved by (dx, dy), zoomed by zoom and
// spun by angle radians around S's centre of mass, all in the bubble's local frame, while
// S stays where it is on the table. R grows to keep S inside.
struct Alignment {
    double dx = 0, dy = 0, zoom = 1, angle = 0;
};
Result<BubbleGeometry> align_rectangle(const BubbleGeometry& g, const Alignment& a);

// Focus change (equation 6): the content slides under S by v = gain · (L_t − L₀), given in
// the local frame. The offset is limited so that some content always stays inside R.
BubbleGeometry change_focus(const BubbleGeometry& g, const Vec2& L0, const Vec2& Lt,
                            double gain = 1.0);

// Potential variation: V_Δ (or D_Δ) scaled by factor and kept in [lo, hi].
inline constexpr double min_V_delta = 1e-4, max_V_delta = 1e6;
Result<double> vary_delta(double current, double factor, double lo, double hi);

} // namespace bubbles::warp
