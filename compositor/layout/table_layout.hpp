// The layout engine at work on the table: it keeps one rigid body per bubble in step with
// the bubble (a new outline after a warp or resize, a new place after a move), runs the
// simulation on a fixed time step from a timer of the main loop while anything moves, and
// puts the bodies' places back into the bubbles' poses. It sleeps when everything rests.
#pragma once

#include "compositor/util/timer.hpp"
#include "layout_engine.hpp"
#include "room_finder.hpp"
#include "sensing/obstacle_mask.hpp"

#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>

namespace bubbles {

class Server;
class Bubble;

class TableLayout {
public:
    explicit TableLayout(Server& server);

    // Something on the table changed: look at it at the next tick.
    void wake();
    // The configuration's layout settings (on reload too).
    void configure();
    bool enabled() const { return enabled_; }

    // Replaces the obstacles; an empty mask clears them.
    void set_obstacles(const sensing::ObstacleMask& mask);
    const sensing::ObstacleMask& obstacles() const { return mask_; }

    // Operations' backends: the ids must name bubbles on the table.
    void push(const Bubble& bubble, const warp::Vec2& velocity);
    void group(const std::vector<uint32_t>& ids);
    void ungroup(uint32_t id);
    std::vector<uint32_t> group_of(uint32_t id) const { return engine_.group_of(id); }
    void set_pinned(const Bubble& bubble, bool pinned);
    // A user's drag: the bubble goes to the pose, and keeps its velocity when released.
    void drag(const Bubble& bubble, const warp::Similarity& pose);
    void release(const Bubble& bubble);
    bool pinned(uint32_t id) const { return engine_.pinned(id); }

    // Where a new bubble of this outline (relative to its pose's translation) has the most
    // room on the given part of the table, or none when it fits nowhere.
    std::optional<warp::Vec2> roomiest(const warp::Polygon& outline, const warp::Rect& area,
                                       const Bubble* except) const;

    // Steps done so far, and whether the simulation is running now.
    uint64_t steps() const { return steps_; }
    bool running() const { return running_; }

private:
    void tick();
    // Auto-fit: a bubble that found no room shrinks until it fits somewhere; one that shrank
    // grows back once there is room for its size again.
    void fit_crowded();
    void grow_back();
    // Where there is room on the area, with the obstacles and every bubble but `except`.
    layout::RoomFinder finder_without(const Bubble* except, const warp::Rect& area) const;
    // Bodies for new and changed bubbles, none for those gone; true when any changed.
    bool sync();
    void write_back();

    struct Synced {
        uint64_t generation = 0;
        warp::Polygon outline; // body frame
        layout::BodyPose pose;
    };

    Server& server_;
    layout::LayoutEngine engine_;
    sensing::ObstacleMask mask_;
    std::map<uint32_t, Synced> synced_;
    Timer timer_;
    std::chrono::steady_clock::time_point last_tick_;
    double backlog_ = 0;                // simulated seconds owed
    std::map<uint32_t, double> shrunk_; // auto-fit: a bubble and the factor it shrank by
    std::vector<uint32_t> fitted_;      // crowded bubbles already tried since the last change
    bool enabled_ = true;
    bool auto_fit_ = false;
    bool running_ = false;
    bool moved_ = false; // since the layout was last handed over for saving
    uint64_t steps_ = 0;
};

} // namespace bubbles
