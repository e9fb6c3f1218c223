// A display bubble: one content, warped by the potential-field mapping of paper 4.1 and
// placed on the table by a pose. The same warp mesh serves drawing and input.
#pragma once

#include "content.hpp"
#include "warp/curve_ops.hpp"
#include "warp/warp.hpp"

#include <cstdint>
#include <memory>
#include <optional>

namespace bubbles {

// Where a table point falls on a bubble.
enum class BubbleRegion { none, focus, context };

struct ContentHit {
    BubbleRegion region = BubbleRegion::none;
    warp::Vec2 content = warp::Vec2::Zero(); // the mesh's content frame
    warp::Vec2 surface = warp::Vec2::Zero(); // the same less the focus offset: the client's frame
};

// How much of the table a window asked to fill (xdg-shell): none, the table less the
// panels (maximised), or its whole output (fullscreen).
enum class WindowFill { none, table, output };

// Plain view's geometry for a window of w × h: S is the whole window, R a grid cell wider on
// every side, so the window shows 1:1.
warp::BubbleGeometry plain_geometry(double w, double h, const warp::WarpParams& params);

class Bubble {
public:
    Bubble(uint32_t id, Content& content, std::string focus_shape, warp::WarpParams params);

    uint32_t id() const { return id_; }
    Content& content() const { return *content_; }

    // Follows the content's size: a new size gives a new R and the focus shape fitted to it.
    // Returns true when the warp changed.
    bool update_size(int width, int height);
    bool has_warp() const { return warp_.has_value(); }
    // Gives the bubble new geometry (S, R, placement, focus offset) and warp parameters. The
    // warp is computed first; when that fails nothing changes and the error says why.
    std::optional<warp::Error> reshape(warp::BubbleGeometry geometry, warp::WarpParams params);
    // Shows S warped with `params` (the paper's reduced grid while a freeform drag goes on)
    // until end_preview or the next reshape. The geometry and parameters (what is saved, and
    // what a commit starts from) stay as they were.
    std::optional<warp::Error> preview(const warp::Shape& S, const warp::WarpParams& params);
    // Back to the warp of the geometry (nothing when no preview shows).
    void end_preview();
    bool previewing() const { return previewing_; }
    // Takes over another bubble's geometry, parameters and pose (a clone starts so).
    void adopt(const Bubble& other);
    // Shows another content; the geometry is fitted to its size (a user's shape scaled).
    void set_content(Content& content);

    // What an operation changes, kept so that the last one can be undone.
    struct State {
        std::optional<warp::BubbleGeometry> geometry;
        warp::WarpParams params;
        warp::Similarity pose;
        bool shaped_by_user;
    };
    State state() const { return {geometry_, params_, pose_, shaped_by_user_}; }
    void remember(State before) {
        if (undo_held_ && undo_taken_) return;
        undo_ = std::move(before);
        undo_taken_ = true;
    }
    // While a gesture holds the undo, only its first change is remembered: undo goes back to
    // before the whole drag, not just its last motion.
    void hold_undo(bool held) {
        undo_held_ = held;
        undo_taken_ = false;
    }
    // Restores the state before the last operation; false when there is none.
    bool undo();
    // Puts a state back (the one before plain view).
    void restore(State state);
    // Plain view (Operations::plain): the state it will go back to.
    std::optional<State>& plain_before() { return plain_before_; }
    bool is_plain() const { return plain_before_.has_value(); }
    // Maximised or fullscreen: how, and the window's size before, to go back to.
    struct Filled {
        WindowFill fill;
        int width, height;
        bool was_pinned; // it is pinned while it fills its box
    };
    std::optional<Filled>& filled() { return filled_; }
    WindowFill fill() const { return filled_ ? filled_->fill : WindowFill::none; }
    const warp::Warp& warp() const { return *warp_; }
    // Valid once the bubble has a warp.
    const warp::BubbleGeometry& geometry() const { return *geometry_; }
    const warp::WarpParams& params() const { return params_; }

    // Local frame → table.
    const warp::Similarity& pose() const { return pose_; }
    void set_pose(const warp::Similarity& pose) {
        pose_ = pose;
        ++generation_;
    }
    // Changes whenever the warp or the pose does: what was computed from both can be kept
    // while it stays the same.
    uint64_t generation() const { return generation_; }
    // Content coordinates → table: the bubble's local placement, then its pose.
    warp::Similarity content_to_table() const {
        return geometry_ ? pose_.compose(geometry_->content_to_local) : pose_;
    }

    // Inverse mapping for input: table → pose⁻¹ → M⁻¹ → content coordinates.
    ContentHit hit(const warp::Vec2& table) const;
    // The forward mapping for a point of the content (texture) frame: focus offset, M, pose.
    // None outside R.
    std::optional<warp::Vec2> table_point(const warp::Vec2& surface_content) const;
    BubbleRegion region_of_content(const warp::Vec2& surface_content) const;
    // ∂C₂ in table coordinates, kept until the warp or the pose changes (the pointer asks
    // for it on every motion).
    const warp::Polygon& outline_table() const;
    // The table box that the bubble covers (empty without a warp).
    warp::Rect table_bounds() const;

private:
    void recompute();

    uint32_t id_;
    Content* content_;
    std::string focus_shape_;
    bool shaped_by_user_ = false; // S was edited: a resize scales it rather than replacing it
    warp::WarpParams params_;
    std::optional<warp::BubbleGeometry> geometry_;
    warp::Similarity pose_;
    warp::Warper warper_;
    std::optional<warp::Warp> warp_;
    std::unique_ptr<warp::InverseLookup> inverse_;
    uint64_t generation_ = 0;
    std::optional<State> undo_;
    bool previewing_ = false;
    std::optional<State> plain_before_;
    std::optional<Filled> filled_;
    bool undo_held_ = false, undo_taken_ = false;
    mutable warp::Polygon outline_;
    mutable std::optional<uint64_t> outline_generation_;
};

// The focus shape a new bubble of the given content size starts with.
warp::Shape default_focus_shape(const std::string& name, double width, double height);

const char* region_name(BubbleRegion region);

} // namespace bubbles
