// Layouts that survive a restart: each bubble's geometry (S, R, placement, focus offset),
// warp parameters, pose, pin and group, and the lights themselves, saved under
// $XDG_STATE_HOME/bubbles/ and given back to the same app (app_id and title) when it comes back.
// Writes are atomic (a temporary file, fsync, rename), so a crash leaves the old layout or the new
// one, never a broken one.
#pragma once

#include "warp/curve_ops.hpp"
#include "warp/warp.hpp"

#include <optional>
#include <string>
#include <vector>

namespace bubbles {

struct SavedBubble {
    std::string app_id, title;
    double content_w = 0, content_h = 0;
    warp::Polygon shape;
    warp::Rect rect;
    warp::Similarity placement; // content → local
    warp::Vec2 focus_offset = warp::Vec2::Zero();
    double V_delta = 0.12, D_delta = 40;
    std::string mode = "potential";
    warp::Similarity pose;
    struct Stroke {
        warp::Polygon points; // content coordinates
        uint32_t rgb = 0;
        double width = 4;
    };
    std::vector<Stroke> strokes; // the content's annotations
    bool pinned = false;
    bool cut = false; // in the cut buffer rather than on the table
    // The layout engine's group, named by its members (empty: none), so that the name is
    // the same whichever session saved it.
    std::string group;
    // A light has no app that comes back: the compositor lights it again from this.
    struct Light {
        uint32_t rgb = 0xffffff;
        double intensity = 1;
    };
    std::optional<Light> light;
};

class LayoutStore {
public:
    // The file in dir, or in $XDG_STATE_HOME/bubbles (~/.local/state/bubbles) when dir is empty.
    explicit LayoutStore(std::string dir = {});

    const std::string& path() const { return path_; }
    // Reads the file; a corrupt one is reported in error, moved aside, and nothing is read.
    std::vector<SavedBubble> load(std::string& error) const;
    // Writes the whole layout atomically; false with a message on failure.
    bool save(const std::vector<SavedBubble>& bubbles, std::string& error) const;

private:
    std::string dir_, path_;
};

} // namespace bubbles
