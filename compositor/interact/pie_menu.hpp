// The pie menu (paper 6): a hierarchical circular menu of the interaction modes, opened at
// empty table. Items sit in equal sectors around the centre, the first straight "up" for
// the person the menu faces; an item with a submenu opens it in place. Drawn with cairo and
// pango into a texture; chosen by pointing (a click on a sector) or by a marking gesture
// (Kurtenbach and Buxton: press, move in an item's direction, release), for which the menu
// need not be drawn at all.
#pragma once

#include "compositor/interact/mode.hpp"
#include "warp/geometry.hpp"

#include <optional>
#include <string>
#include <vector>

struct wlr_renderer;
struct wlr_texture;

namespace bubbles {

struct PieItem {
    std::string label;
    std::optional<Mode> mode;     // what choosing it does, or
    std::vector<PieItem> submenu; // the level it opens
};

class PieMenu {
public:
    static constexpr double inner_radius = 36, outer_radius = 160; // table pixels

    // The menu of every mode.
    static const std::vector<PieItem>& modes_menu();

    // Opens the top level at `centre`; `up` is the direction (radians, table coordinates,
    // y down) that is up for the person it faces.
    PieMenu(const warp::Vec2& centre, double up);
    ~PieMenu();
    PieMenu(const PieMenu&) = delete;
    PieMenu& operator=(const PieMenu&) = delete;

    const warp::Vec2& centre() const { return centre_; }
    double up() const { return up_; }
    // The item of the current level in the direction of `at` (beyond the inner radius; any
    // distance, for a marking gesture), or -1 at the centre.
    int item_toward(const warp::Vec2& at) const;
    // Whether `at` is on the drawn menu.
    bool contains(const warp::Vec2& at) const;
    const std::vector<PieItem>& items() const { return *level_; }
    // Goes into the item's submenu; false when it has none. A compound marking gesture
    // goes on from the point where it turned: the submenu is centred there.
    bool enter(int item);
    bool enter(int item, const warp::Vec2& centre);
    const std::string& path() const { return path_; }
    // The table box it covers.
    warp::Rect bounds() const;

    // The texture of the current level (made before a frame is rendered, never during one).
    void prepare(wlr_renderer* renderer);
    wlr_texture* texture() const { return texture_; }
    int highlighted() const { return highlighted_; }
    // The item under the pointer shows highlighted; true when that changed.
    bool highlight(int item);

private:
    warp::Vec2 centre_;
    double up_;
    const std::vector<PieItem>* level_;
    std::string path_;
    int highlighted_ = -1;
    wlr_texture* texture_ = nullptr;
    bool stale_ = true;
};

} // namespace bubbles
