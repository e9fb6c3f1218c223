// The layout engine of paper sections 5.2, 5.3 and 6.2: every bubble is a rigid body in a 2D
// simulation (Box2D) on the table. Obstacles (clutter, shadows) are static contours that
// bubbles cannot enter and a depth field that pushes out a bubble already on one; bubbles
// collide with each other; grouped bubbles are held by elastic bonds; a push gives a bubble
// a velocity; damping brings everything to rest. Table units are pixels; the engine knows
// nothing of the compositor.
#pragma once

#include "obstacle_field.hpp"
#include "warp/geometry.hpp"

#include <cstdint>
#include <map>
#include <memory>
#include <vector>

class b2World;
class b2Body;

namespace bubbles::layout {

struct LayoutParams {
    double step = 1.0 / 120;     // seconds of simulated time per step
    double damping = 3.0;        // 1/s: a pushed bubble's speed falls by e each third of a second
    double margin = 8;           // table units kept free around obstacles
    double bond_length = 40;     // grouped bubbles' outlines are drawn to within this
    double bond_frequency = 1.5; // Hz: a bond's stiffness
    double bond_damping = 0.8;   // a bond's damping ratio (1: critically damped)
    double max_speed = 3000;     // table units per second: the fastest push
    double escape_speed = 400;   // the speed a bubble leaves an obstacle it sits on
    bool rotation = false;       // whether collisions may turn bubbles
};

struct BodyPose {
    warp::Vec2 position = warp::Vec2::Zero();
    double angle = 0;
};

class LayoutEngine {
public:
    explicit LayoutEngine(LayoutParams params = {});
    ~LayoutEngine();
    LayoutEngine(const LayoutEngine&) = delete;
    LayoutEngine& operator=(const LayoutEngine&) = delete;

    const LayoutParams& params() const { return params_; }
    // Takes effect for bonds and bodies at once; the step length as well.
    void set_params(const LayoutParams& params);
    // The table's extent: walls keep every bubble inside.
    void set_table(const warp::Rect& table);
    const warp::Rect& table() const { return table_; }
    // Replaces the obstacles (null: none). The old contours are removed and the new ones
    // added between two steps, so no step sees a half-built world.
    void set_obstacles(std::shared_ptr<const ObstacleField> obstacles);
    const ObstacleField* obstacles() const { return obstacles_.get(); }

    // A bubble's body: its outline relative to the body's position, in the body's frame
    // (table units, unrotated), and where the body is. Adding an existing id replaces its
    // shape and keeps its motion. False when the outline has no area.
    bool set_body(uint32_t id, const warp::Polygon& outline, const BodyPose& pose);
    void remove_body(uint32_t id);
    bool has_body(uint32_t id) const { return bodies_.count(id) != 0; }
    // Puts the body somewhere else, at rest (a user moved it).
    void teleport(uint32_t id, const BodyPose& pose);
    // A pinned body stays where it is; others collide with it as with a wall.
    void set_pinned(uint32_t id, bool pinned);
    bool pinned(uint32_t id) const;
    // The body follows a user's drag: it goes where it is told, pushes others aside and is
    // not pushed back. Released, it keeps the drag's velocity.
    void drag(uint32_t id, const BodyPose& target);
    void release(uint32_t id);
    // Gives the body a velocity (table units per second, capped at max_speed).
    void push(uint32_t id, const warp::Vec2& velocity);
    // Elastic bonds between every pair of a group; a body is in one group at most.
    void group(const std::vector<uint32_t>& ids);
    void ungroup(uint32_t id);
    // The other members of the body's group (empty when it is in none).
    std::vector<uint32_t> group_of(uint32_t id) const;

    // Advances the simulation by one fixed step.
    void step();
    // Nothing moves and nothing would move: the caller may stop stepping until it changes
    // something.
    bool at_rest() const;
    BodyPose pose(uint32_t id) const;
    warp::Vec2 velocity(uint32_t id) const;
    // The body's outline in table coordinates, as simulated.
    warp::Polygon outline(uint32_t id) const;
    // The closest distance between two bodies' outlines (0 when they touch or overlap).
    double distance(uint32_t a, uint32_t b) const;
    // Bodies that overlap something and found no place with room: they rest where they are.
    std::vector<uint32_t> crowded() const;
    size_t body_count() const { return bodies_.size(); }
    size_t fixture_count() const;

private:
    struct Body;
    struct PartingPairs;
    void rebuild_walls();
    void apply_escape(Body& body);
    void apply_bonds();
    void apply_separation();
    void steer(b2Body& body, const warp::Vec2& direction, bool wake);
    // A body stuck where it is flies to the nearest place with room; it lands there, or
    // wherever a user puts it meanwhile.
    void relocate(Body& body);
    void fly(Body& body);
    void land(Body& body);
    Body* find(uint32_t id);
    const Body* find(uint32_t id) const;

    LayoutParams params_;
    std::unique_ptr<b2World> world_;
    std::unique_ptr<PartingPairs> parting_;
    b2Body* walls_ = nullptr; // the table's edges and the obstacles' contours
    warp::Rect table_;
    std::shared_ptr<const ObstacleField> obstacles_;
    std::map<uint32_t, std::unique_ptr<Body>> bodies_;
    std::map<uint32_t, uint32_t> group_of_; // body → group number
    uint32_t next_group_ = 1;
};

} // namespace bubbles::layout
