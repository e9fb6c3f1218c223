#include "bubble.hpp"

#include <algorithm>

namespace bubbles {

warp::Shape default_focus_shape(const std::string& name, double width, double height) {
    const warp::Rect R = warp::Rect::from_size(width, height);
    if (name == "rect") {
        // A rectangle inset from R, so that a context ring remains.
        const double mx = width * 0.12, my = height * 0.12;
        auto s = warp::Shape::make(
            {{mx, my}, {width - mx, my}, {width - mx, height - my}, {mx, height - my}});
        if (s) return *s;
    }
    return warp::demo_shape(name == "rect" ? "blob" : name, R);
}

const char* region_name(BubbleRegion region) {
    switch (region) {
    case BubbleRegion::focus:
        return "S";
    case BubbleRegion::context:
        return "C";
    case BubbleRegion::none:
        break;
    }
    return "none";
}

Bubble::Bubble(uint32_t id, Content& content, std::string focus_shape, warp::WarpParams params)
    : id_(id)
    , content_(&content)
    , focus_shape_(std::move(focus_shape))
    , params_(params) {}

warp::BubbleGeometry plain_geometry(double w, double h, const warp::WarpParams& p) {
    warp::BubbleGeometry g{w,  h,  *warp::Shape::make({{0, 0}, {w, 0}, {w, h}, {0, h}}),
                           {}, {}, warp::Vec2::Zero()};
    // A ring one grid cell wide outside the window, where there is nothing to show: so the
    // grid's lines fall on the window's edges and every cell of it is shown 1:1 (a cell
    // across the edge would blend the identity with the ring).
    const double mx = w / std::max(1, p.grid_W - 3), my = h / std::max(1, p.grid_H - 3);
    g.R = {-mx, -my, w + mx, h + my};
    return g;
}

bool Bubble::update_size(int width, int height) {
    if (width < 8 || height < 8) return false;
    if (warp_ && geometry_->content_w == width && geometry_->content_h == height) return false;
    // The warping grid follows the window's size, about one vertex every 20 content pixels
    // up to the default 40×30: a small window with the full grid would spend its frame on
    // the set-up of triangles a few pixels large.
    const auto vertices = [](double extent, int lo, int hi) {
        return std::clamp(static_cast<int>(std::lround(extent / 20.0)) + 1, lo, hi);
    };
    warp::WarpParams params = params_;
    params.grid_W = vertices(width, 10, 40);
    params.grid_H = vertices(height, 8, 30);
    if (is_plain()) {
        // Plain view (a fullscreen window too) stays plain at the new size.
        geometry_.emplace(plain_geometry(width, height, params));
    } else {
        // A shape the user made is kept, scaled to the new size; otherwise the default shape
        // is fitted again.
        warp::Shape S = default_focus_shape(focus_shape_, width, height);
        if (shaped_by_user_ && geometry_) {
            warp::Polygon pts;
            for (const auto& p : geometry_->S.points())
                pts.push_back(
                    {p.x() * width / geometry_->content_w, p.y() * height / geometry_->content_h});
            if (auto scaled = warp::Shape::make(std::move(pts))) S = std::move(*scaled);
        }
        auto g = warp::BubbleGeometry::make(width, height, std::move(S));
        if (!g) {
            wlr_log(WLR_ERROR, "bubble %u: no geometry for %dx%d: %s", id_, width, height,
                    g.error().message.c_str());
            return false;
        }
        geometry_.emplace(std::move(*g));
    }
    params_ = params;
    ++generation_; // even should the warp fail: the placement is new
    recompute();
    return warp_.has_value();
}

std::optional<warp::Error> Bubble::reshape(warp::BubbleGeometry geometry, warp::WarpParams params) {
    if (auto err = params.check()) return err;
    // The warp depends on S, R and the parameters only: a new focus offset or placement (a
    // focus change, an edge scroll) keeps it, and costs no solve.
    if (warp_ && geometry_ && !previewing_ && params == params_ &&
        geometry.R.x0 == geometry_->R.x0 && geometry.R.y0 == geometry_->R.y0 &&
        geometry.R.x1 == geometry_->R.x1 && geometry.R.y1 == geometry_->R.y1 &&
        geometry.S.points() == geometry_->S.points()) {
        geometry_.emplace(std::move(geometry));
        ++generation_;
        return std::nullopt;
    }
    auto w = warper_.compute(geometry.S, geometry.R, params);
    if (!w) return w.error();
    previewing_ = false;
    if (geometry_ && !(geometry.S.points() == geometry_->S.points())) shaped_by_user_ = true;
    geometry_.emplace(std::move(geometry));
    params_ = params;
    warp_ = std::move(*w);
    inverse_ = std::make_unique<warp::InverseLookup>(warp_->mesh);
    ++generation_;
    return std::nullopt;
}

std::optional<warp::Error> Bubble::preview(const warp::Shape& S, const warp::WarpParams& params) {
    if (!geometry_) return warp::Error{warp::ErrorCode::bad_parameter, "no content yet"};
    if (auto err = params.check()) return err;
    auto w = warper_.compute(S, geometry_->R, params);
    if (!w) return w.error();
    warp_ = std::move(*w);
    inverse_ = std::make_unique<warp::InverseLookup>(warp_->mesh);
    previewing_ = true;
    ++generation_;
    return std::nullopt;
}

void Bubble::end_preview() {
    if (!previewing_) return;
    previewing_ = false;
    recompute();
}

void Bubble::adopt(const Bubble& other) {
    focus_shape_ = other.focus_shape_;
    shaped_by_user_ = other.shaped_by_user_;
    pose_ = other.pose_;
    if (other.geometry_) {
        geometry_ = other.geometry_;
        params_ = other.params_;
        // The same geometry and parameters make the same warp: a clone (a paste) shows at
        // once instead of solving the field again. A preview's reduced grid is no finished
        // warp, so that one is solved.
        if (other.warp_ && !other.previewing_) {
            warp_ = other.warp_;
            inverse_ = std::make_unique<warp::InverseLookup>(warp_->mesh);
            previewing_ = false;
        } else {
            recompute();
        }
    }
    ++generation_;
}

void Bubble::set_content(Content& content) {
    content_ = &content;
    const wlr_box geo = content.geometry();
    // A size different from the old content's makes update_size refit the geometry.
    if (geometry_ && (geometry_->content_w != geo.width || geometry_->content_h != geo.height)) {
        warp_.reset();
        update_size(geo.width, geo.height);
        if (!warp_) recompute();
    }
    ++generation_;
}

bool Bubble::undo() {
    if (!undo_ || !undo_->geometry) return false;
    State before = std::move(*undo_);
    undo_.reset();
    restore(std::move(before));
    return true;
}

void Bubble::restore(State state) {
    if (!state.geometry) return;
    geometry_ = std::move(state.geometry);
    params_ = state.params;
    pose_ = state.pose;
    shaped_by_user_ = state.shaped_by_user;
    recompute();
    ++generation_;
}

void Bubble::recompute() {
    auto w = warper_.compute(geometry_->S, geometry_->R, params_);
    if (!w) {
        // The old warp (if any) stays: the bubble keeps being drawn as it was.
        wlr_log(WLR_ERROR, "bubble %u: warp failed: %s", id_, w.error().message.c_str());
        return;
    }
    warp_ = std::move(*w);
    inverse_ = std::make_unique<warp::InverseLookup>(warp_->mesh);
    previewing_ = false;
    ++generation_;
}

ContentHit Bubble::hit(const warp::Vec2& table) const {
    ContentHit h;
    if (!warp_) return h;
    // The warped point (u, v), in the content frame where the mesh lives.
    const warp::Vec2 uv = content_to_table().inverse().apply(table);
    const auto content = inverse_->content_at(uv);
    if (!content) return h;
    h.content = *content;
    h.surface = geometry_->surface_point(*content);
    h.region = geometry_->S.contains(uv) ? BubbleRegion::focus : BubbleRegion::context;
    return h;
}

std::optional<warp::Vec2> Bubble::table_point(const warp::Vec2& surface_content) const {
    if (!warp_) return std::nullopt;
    const auto uv = warp_->mesh.forward(surface_content + geometry_->focus_offset);
    if (!uv) return std::nullopt;
    return content_to_table().apply(*uv);
}

BubbleRegion Bubble::region_of_content(const warp::Vec2& surface_content) const {
    if (!warp_) return BubbleRegion::none;
    const warp::Vec2 p = surface_content + geometry_->focus_offset;
    if (!geometry_->R.contains(p)) return BubbleRegion::none;
    return geometry_->S.contains(p) ? BubbleRegion::focus : BubbleRegion::context;
}

const warp::Polygon& Bubble::outline_table() const {
    if (outline_generation_ == generation_) return outline_;
    outline_.clear();
    if (warp_) {
        const warp::Similarity m = content_to_table();
        for (const auto& p : warp_->mesh.outline()) outline_.push_back(m.apply(p));
    }
    outline_generation_ = generation_;
    return outline_;
}

warp::Rect Bubble::table_bounds() const {
    const warp::Polygon& outline = outline_table();
    if (outline.empty()) return {};
    return warp::bounding_box(outline);
}

} // namespace bubbles
