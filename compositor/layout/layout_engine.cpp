#include "layout_engine.hpp"

#include "convex_pieces.hpp"
#include "room_finder.hpp"

#include <box2d/b2_distance.h>
#include <box2d/box2d.h>

#include <algorithm>

namespace bubbles::layout {

using warp::Polygon;
using warp::Vec2;

namespace {

// Box2D's tolerances are tuned for bodies of 0.1 to 10 metres; a bubble of 100 to 1000
// pixels is 1 to 10 at this scale.
constexpr double metres_per_unit = 0.01;

b2Vec2 to_b2(const Vec2& p) {
    return {static_cast<float>(p.x() * metres_per_unit),
            static_cast<float>(p.y() * metres_per_unit)};
}
Vec2 from_b2(const b2Vec2& p) {
    return {double(p.x) / metres_per_unit, double(p.y) / metres_per_unit};
}

// Marks the fixtures of obstacle contours (the table's edge has none).
constexpr uintptr_t obstacle_fixture = 1;

// Interior points and points along the outline, at which a body feels the obstacles.
std::vector<Vec2> sample_points(const Polygon& outline, const std::vector<Polygon>& pieces) {
    std::vector<Vec2> samples;
    constexpr double along = 8;
    for (size_t i = 0; i < outline.size(); ++i) {
        const Vec2 &a = outline[i], &b = outline[(i + 1) % outline.size()];
        const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / along)));
        for (int k = 0; k < n; ++k) samples.push_back(a + (b - a) * (double(k) / n));
    }
    const warp::Rect box = warp::bounding_box(outline);
    const double area = std::abs(warp::signed_area(outline));
    const double spacing = std::max(12.0, std::sqrt(area / 150));
    for (double y = box.y0 + spacing / 2; y < box.y1; y += spacing)
        for (double x = box.x0 + spacing / 2; x < box.x1; x += spacing)
            for (const Polygon& piece : pieces)
                if (warp::polygon_contains(piece, {x, y})) {
                    samples.emplace_back(x, y);
                    break;
                }
    return samples;
}

} // namespace

struct LayoutEngine::Body {
    b2Body* body = nullptr;
    uint32_t id = 0;
    Polygon outline; // body frame, table units
    Polygon simple;  // the same, simplified: what collides
    std::vector<Vec2> samples;
    // This step's ways out of obstacles and other bubbles, weighted by depth.
    Vec2 way_out = Vec2::Zero();
    bool parting = false;
    bool pinned = false;
    bool dragged = false;
    Vec2 drag_target = Vec2::Zero();
    double drag_angle = 0;
    Vec2 drag_velocity = Vec2::Zero();
    int steps_since_drag = 0;
    // Stuck on something with no way out for this long (seconds), and whether the last look
    // for a better place found none.
    double stuck = 0;
    bool no_room = false;
    warp::Vec2 stuck_at = warp::Vec2::Zero(); // where it was when it got stuck
    bool escaping = false;                    // deep on an obstacle: its contours do not hold it
    // Flying to a place with room, through everything in the way.
    bool flying = false;
    Vec2 flight_target = Vec2::Zero();
};

// Switches off the contacts of deeply overlapping pairs, which would only lock them
// together, while they are steered apart, and those of bodies flying to a free place.
struct LayoutEngine::PartingPairs : b2ContactListener {
    std::vector<std::pair<const b2Body*, const b2Body*>> pairs;
    void PreSolve(b2Contact* contact, const b2Manifold*) override {
        b2Body* a = contact->GetFixtureA()->GetBody();
        b2Body* b = contact->GetFixtureB()->GetBody();
        for (b2Body* body : {a, b})
            if (const auto* own = reinterpret_cast<const Body*>(body->GetUserData().pointer);
                own && own->flying)
                contact->SetEnabled(false);
        // A body on an obstacle leaves it pushed by the obstacle's depth; the contour's edges,
        // met from inside, would only hold it.
        const auto escaping = [](b2Fixture* wall, b2Body* body) {
            const auto* own = reinterpret_cast<const Body*>(body->GetUserData().pointer);
            return wall->GetUserData().pointer == obstacle_fixture && own && own->escaping;
        };
        if (escaping(contact->GetFixtureA(), b) || escaping(contact->GetFixtureB(), a))
            contact->SetEnabled(false);
        for (const auto& [p, q] : pairs)
            if ((p == a && q == b) || (p == b && q == a)) contact->SetEnabled(false);
    }
};

LayoutEngine::LayoutEngine(LayoutParams params)
    : params_(params)
    , world_(std::make_unique<b2World>(b2Vec2(0, 0)))
    , parting_(std::make_unique<PartingPairs>()) {
    world_->SetContactListener(parting_.get());
    world_->SetAllowSleeping(true);
    world_->SetContinuousPhysics(true);
}

LayoutEngine::~LayoutEngine() = default;

void LayoutEngine::set_params(const LayoutParams& params) {
    params_ = params;
    for (auto& [id, b] : bodies_) {
        b->body->SetLinearDamping(static_cast<float>(params_.damping));
        b->body->SetAngularDamping(static_cast<float>(params_.damping));
        b->body->SetFixedRotation(!params_.rotation);
        b->body->SetAwake(true);
    }
    rebuild_walls();
}

void LayoutEngine::set_table(const warp::Rect& table) {
    table_ = table;
    rebuild_walls();
}

void LayoutEngine::set_obstacles(std::shared_ptr<const ObstacleField> obstacles) {
    obstacles_ = std::move(obstacles);
    rebuild_walls();
}

void LayoutEngine::rebuild_walls() {
    if (walls_) world_->DestroyBody(walls_);
    walls_ = nullptr;
    b2BodyDef def;
    def.type = b2_staticBody;
    walls_ = world_->CreateBody(&def);
    const auto add_loop = [&](const Polygon& loop, bool obstacle) {
        std::vector<b2Vec2> v;
        for (const Vec2& p : loop) v.push_back(to_b2(p));
        b2ChainShape chain;
        chain.CreateLoop(v.data(), static_cast<int32>(v.size()));
        b2FixtureDef f;
        f.shape = &chain;
        f.friction = 0;
        f.userData.pointer = obstacle ? obstacle_fixture : 0;
        walls_->CreateFixture(&f);
    };
    if (table_.valid()) {
        // Free surface (the table's inside) to the right of each edge.
        const warp::Rect& t = table_;
        add_loop({{t.x0, t.y0}, {t.x0, t.y1}, {t.x1, t.y1}, {t.x1, t.y0}}, false);
    }
    if (obstacles_)
        for (const Polygon& contour : obstacles_->contours()) add_loop(contour, true);
    // What stood still may now sit on an obstacle, and what found no room may find some.
    for (auto& [id, b] : bodies_) {
        b->body->SetAwake(true);
        b->no_room = false;
    }
}

LayoutEngine::Body* LayoutEngine::find(uint32_t id) {
    const auto it = bodies_.find(id);
    return it == bodies_.end() ? nullptr : it->second.get();
}
const LayoutEngine::Body* LayoutEngine::find(uint32_t id) const {
    const auto it = bodies_.find(id);
    return it == bodies_.end() ? nullptr : it->second.get();
}

bool LayoutEngine::set_body(uint32_t id, const Polygon& outline, const BodyPose& pose) {
    const Polygon simple = simplify_outline(outline, 0.5, 1.0, 64);
    const std::vector<Polygon> pieces = convex_pieces(simple, b2_maxPolygonVertices, 4.0);
    if (pieces.empty()) return false;

    Body* b = find(id);
    if (!b) {
        auto made = std::make_unique<Body>();
        b2BodyDef def;
        def.type = b2_dynamicBody;
        def.position = to_b2(pose.position);
        def.angle = static_cast<float>(pose.angle);
        def.linearDamping = static_cast<float>(params_.damping);
        def.angularDamping = static_cast<float>(params_.damping);
        def.fixedRotation = !params_.rotation;
        def.userData.pointer = reinterpret_cast<uintptr_t>(made.get());
        made->id = id;
        made->body = world_->CreateBody(&def);
        b = made.get();
        bodies_[id] = std::move(made);
    } else {
        for (b2Fixture* f = b->body->GetFixtureList(); f;) {
            b2Fixture* next = f->GetNext();
            b->body->DestroyFixture(f);
            f = next;
        }
    }
    for (const Polygon& piece : pieces) {
        b2Vec2 v[b2_maxPolygonVertices];
        for (size_t i = 0; i < piece.size(); ++i) v[i] = to_b2(piece[i]);
        b2PolygonShape shape;
        shape.Set(v, static_cast<int32>(piece.size()));
        b2FixtureDef f;
        f.shape = &shape;
        f.density = 1;
        f.friction = 0;
        f.restitution = 0;
        b->body->CreateFixture(&f);
    }
    b->outline = outline;
    b->simple = simple;
    b->samples = sample_points(simple, pieces);
    // A new shape may fit where the old one did not.
    b->no_room = false;
    b->stuck = 0;
    b->body->SetAwake(true);
    return true;
}

void LayoutEngine::remove_body(uint32_t id) {
    Body* b = find(id);
    if (!b) return;
    ungroup(id);
    world_->DestroyBody(b->body);
    bodies_.erase(id);
    // Its place is free now.
    for (auto& [other, o] : bodies_) o->no_room = false;
}

void LayoutEngine::teleport(uint32_t id, const BodyPose& pose) {
    Body* b = find(id);
    if (!b) return;
    land(*b);
    b->body->SetTransform(to_b2(pose.position), static_cast<float>(pose.angle));
    b->body->SetLinearVelocity({0, 0});
    b->body->SetAngularVelocity(0);
    b->body->SetAwake(true);
}

void LayoutEngine::set_pinned(uint32_t id, bool pinned) {
    Body* b = find(id);
    if (!b || b->pinned == pinned) return;
    land(*b);
    b->pinned = pinned;
    b->body->SetType(pinned ? b2_staticBody : (b->dragged ? b2_kinematicBody : b2_dynamicBody));
    b->body->SetAwake(true);
}

bool LayoutEngine::pinned(uint32_t id) const {
    const Body* b = find(id);
    return b && b->pinned;
}

void LayoutEngine::drag(uint32_t id, const BodyPose& target) {
    Body* b = find(id);
    if (!b) return;
    land(*b);
    if (b->dragged) {
        const double seconds = std::max(1, b->steps_since_drag) * params_.step;
        b->drag_velocity = (target.position - b->drag_target) / seconds;
    } else {
        b->drag_velocity = Vec2::Zero();
    }
    b->dragged = true;
    b->drag_target = target.position;
    b->drag_angle = target.angle;
    b->steps_since_drag = 0;
    if (!b->pinned) b->body->SetType(b2_kinematicBody);
    b->body->SetAwake(true);
}

void LayoutEngine::release(uint32_t id) {
    Body* b = find(id);
    if (!b || !b->dragged) return;
    b->dragged = false;
    if (b->pinned) return;
    b->body->SetType(b2_dynamicBody);
    // A drag that has stopped for a moment before the release throws nothing.
    const Vec2 v = b->steps_since_drag * params_.step > 0.1 ? Vec2::Zero() : b->drag_velocity;
    push(id, v);
}

void LayoutEngine::push(uint32_t id, const Vec2& velocity) {
    Body* b = find(id);
    if (!b || b->pinned || b->dragged || !warp::is_finite(velocity)) return;
    land(*b);
    Vec2 v = velocity;
    if (v.norm() > params_.max_speed) v *= params_.max_speed / v.norm();
    b->body->SetLinearVelocity(to_b2(v));
    b->body->SetAwake(true);
}

void LayoutEngine::group(const std::vector<uint32_t>& ids) {
    const uint32_t g = next_group_++;
    for (uint32_t id : ids) {
        if (!find(id)) continue;
        ungroup(id);
        group_of_[id] = g;
        find(id)->body->SetAwake(true);
    }
}

void LayoutEngine::ungroup(uint32_t id) {
    const auto it = group_of_.find(id);
    if (it == group_of_.end()) return;
    const uint32_t g = it->second;
    group_of_.erase(it);
    // A group of one is no group.
    std::vector<uint32_t> rest;
    for (const auto& [member, group] : group_of_)
        if (group == g) rest.push_back(member);
    if (rest.size() == 1) group_of_.erase(rest[0]);
}

std::vector<uint32_t> LayoutEngine::group_of(uint32_t id) const {
    std::vector<uint32_t> out;
    const auto it = group_of_.find(id);
    if (it == group_of_.end()) return out;
    for (const auto& [member, group] : group_of_)
        if (group == it->second && member != id) out.push_back(member);
    return out;
}

namespace {

struct Closest {
    double distance = 1e300;
    Vec2 on_a = Vec2::Zero(), on_b = Vec2::Zero();
};

// The closest points of two bodies' shapes, the polygons themselves (without Box2D's skin).
Closest closest_points(const b2Body& a, const b2Body& b) {
    Closest best;
    for (const b2Fixture* fa = a.GetFixtureList(); fa; fa = fa->GetNext())
        for (const b2Fixture* fb = b.GetFixtureList(); fb; fb = fb->GetNext()) {
            b2DistanceInput in;
            in.proxyA.Set(fa->GetShape(), 0);
            in.proxyB.Set(fb->GetShape(), 0);
            in.transformA = a.GetTransform();
            in.transformB = b.GetTransform();
            in.useRadii = false;
            b2SimplexCache cache;
            cache.count = 0;
            b2DistanceOutput out;
            b2Distance(&out, &cache, &in);
            const double d = double(out.distance) / metres_per_unit;
            if (d < best.distance) best = {d, from_b2(out.pointA), from_b2(out.pointB)};
        }
    return best;
}

} // namespace

void LayoutEngine::apply_bonds() {
    const double omega = 2 * M_PI * params_.bond_frequency;
    for (auto ia = group_of_.begin(); ia != group_of_.end(); ++ia) {
        std::vector<uint32_t> members = group_of(ia->first);
        const double share = 1.0 / std::max<size_t>(1, members.size());
        for (auto ib = std::next(ia); ib != group_of_.end(); ++ib) {
            if (ib->second != ia->second) continue;
            b2Body* a = find(ia->first)->body;
            b2Body* b = find(ib->first)->body;
            if (!a->IsAwake() && !b->IsAwake()) continue;
            const Closest c = closest_points(*a, *b);
            if (c.distance <= params_.bond_length || c.distance <= 0) continue;
            const Vec2 n = (c.on_b - c.on_a) / c.distance;
            const Vec2 va = from_b2(a->GetLinearVelocity()), vb = from_b2(b->GetLinearVelocity());
            const double ma = a->GetType() == b2_dynamicBody ? double(a->GetMass()) : 0;
            const double mb = b->GetType() == b2_dynamicBody ? double(b->GetMass()) : 0;
            if (ma + mb <= 0) continue;
            // A pinned or dragged end is infinitely heavy: the other end takes all the pull.
            const double m = ma > 0 && mb > 0 ? ma * mb / (ma + mb) : std::max(ma, mb);
            const double stretch = c.distance - params_.bond_length;
            const double separating = (vb - va).dot(n);
            const double f =
                share * m *
                (omega * omega * stretch + 2 * params_.bond_damping * omega * separating);
            const Vec2 force = n * f * metres_per_unit;
            const b2Vec2 fb2(static_cast<float>(force.x()), static_cast<float>(force.y()));
            a->ApplyForce(fb2, to_b2(c.on_a), false);
            b->ApplyForce(-fb2, to_b2(c.on_b), false);
        }
    }
}

void LayoutEngine::apply_escape(Body& b) {
    b2Body& body = *b.body;
    b.escaping = false;
    if (body.GetType() != b2_dynamicBody || !body.IsAwake()) return;
    const b2Transform& t = body.GetTransform();
    Vec2 push = Vec2::Zero();
    int inside = 0;
    double deepest = 0;
    for (const Vec2& s : b.samples) {
        const Vec2 p = from_b2(b2Mul(t, to_b2(s)));
        double depth = 0;
        Vec2 away = Vec2::Zero();
        if (table_.valid() && !table_.contains(p)) {
            const Vec2 in = table_.clamp(p);
            depth = (in - p).norm();
            away = (in - p) / depth;
        } else if (obstacles_) {
            const ObstacleField::WayOut w = obstacles_->way_out(p);
            depth = w.depth;
            away = w.direction;
        }
        if (depth <= 0) continue;
        ++inside;
        deepest = std::max(deepest, depth);
        push += away * depth;
    }
    b.escaping = deepest > 6;
    if (inside == 0) return;
    // Sitting on an obstacle is no rest, unless there is no room anywhere else.
    if (!b.no_room) body.SetAwake(true);
    // On a ridge of the depth field the pushes cancel: leave the way the body faces.
    b.way_out += push.norm() > 1e-9 ? Vec2(push / inside) : Vec2(1, 0);
}

namespace {

struct WayOut {
    Vec2 push = Vec2::Zero(); // the points' votes for a way out
    double votes = 0;         // how loud they were, together
    double deepest = 0;
};

// How one body's sample points lie in another's outline, and which way they would leave.
WayOut way_out(const std::vector<Vec2>& samples, const b2Body& own, const Polygon& other_outline,
               const b2Body& other) {
    WayOut w;
    const b2Transform& t = own.GetTransform();
    const b2Transform& to = other.GetTransform();
    Polygon outline;
    for (const Vec2& p : other_outline) outline.push_back(from_b2(b2Mul(to, to_b2(p))));
    const warp::Rect box = warp::bounding_box(outline);
    for (const Vec2& s : samples) {
        const Vec2 p = from_b2(b2Mul(t, to_b2(s)));
        if (!box.contains(p) || !warp::polygon_contains(outline, p)) continue;
        // The nearest point of the other outline is the shortest way out.
        const Vec2 exit = warp::nearest_boundary_point(outline, p);
        const double depth = (exit - p).norm();
        // Each point votes for its way out, the shallow ones loudest: a bubble inside a
        // larger one then leaves by the nearer side rather than being drawn to the middle.
        if (depth > 1e-9) {
            w.push += (exit - p) / (depth * (depth + 1));
            w.votes += 1 / (depth + 1);
        }
        w.deepest = std::max(w.deepest, depth);
    }
    return w;
}

} // namespace

void LayoutEngine::steer(b2Body& body, const Vec2& direction, bool wake) {
    if (body.GetType() != b2_dynamicBody) return;
    // Steers the velocity towards the direction at escape speed; the gain makes that take
    // about a tenth of a second.
    const Vec2 dv = direction * params_.escape_speed - from_b2(body.GetLinearVelocity());
    const Vec2 f = dv * (10.0 * double(body.GetMass()) * metres_per_unit);
    body.ApplyForceToCenter({static_cast<float>(f.x()), static_cast<float>(f.y())}, wake);
}

void LayoutEngine::apply_separation() {
    // Box2D resolves shallow contacts well, but bubbles dropped on top of each other
    // (pasted, cloned, restored) overlap deeply, and then the contacts of their convex
    // pieces push every which way and cancel. Such pairs have their contacts switched off
    // and are steered apart, each the shortest way out of the other, until only shallow
    // contact is left.
    parting_->pairs.clear();
    std::vector<std::pair<Body*, Body*>> pairs;
    for (b2Contact* c = world_->GetContactList(); c; c = c->GetNext()) {
        if (!c->IsTouching()) continue;
        b2Body* a = c->GetFixtureA()->GetBody();
        b2Body* b = c->GetFixtureB()->GetBody();
        if (a == walls_ || b == walls_ || a == b) continue;
        auto* ba = reinterpret_cast<Body*>(a->GetUserData().pointer);
        auto* bb = reinterpret_cast<Body*>(b->GetUserData().pointer);
        if (ba->flying || bb->flying) continue;
        if (ba->id > bb->id) std::swap(ba, bb);
        pairs.emplace_back(ba, bb);
    }
    // In id order, so that the same world always steps the same way.
    const auto ids = [](const std::pair<Body*, Body*>& p) {
        return std::pair(p.first->id, p.second->id);
    };
    std::sort(pairs.begin(), pairs.end(),
              [&](const auto& x, const auto& y) { return ids(x) < ids(y); });
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    constexpr double shallow = 6; // table units of overlap that contacts resolve alone
    for (auto [a, b] : pairs) {
        const WayOut a_in_b = way_out(a->samples, *a->body, b->simple, *b->body);
        const WayOut b_in_a = way_out(b->samples, *b->body, a->simple, *a->body);
        if (std::max(a_in_b.deepest, b_in_a.deepest) < shallow) continue;
        parting_->pairs.emplace_back(a->body, b->body);
        Vec2 apart = a_in_b.push - b_in_a.push;
        // Votes that cancel (one bubble in the middle of the other) say nothing: part them
        // along the line between their centres, or, right on top of each other, along x.
        if (apart.norm() < 0.2 * (a_in_b.votes + b_in_a.votes))
            apart = from_b2(a->body->GetWorldCenter() - b->body->GetWorldCenter());
        if (apart.norm() < 2) apart = Vec2(-1, 0);
        apart.normalize();
        const double depth = std::max(a_in_b.deepest, b_in_a.deepest);
        a->way_out += apart * depth;
        b->way_out -= apart * depth;
        a->parting = b->parting = true;
    }
}

void LayoutEngine::relocate(Body& b) {
    std::vector<Polygon> others;
    for (const auto& [id, o] : bodies_) {
        if (o.get() == &b) continue;
        Polygon outline;
        // One already flying takes up room where it is going.
        b2Transform t = o->body->GetTransform();
        if (o->flying) t.p = to_b2(o->flight_target);
        for (const Vec2& p : o->simple) outline.push_back(from_b2(b2Mul(t, to_b2(p))));
        others.push_back(std::move(outline));
    }
    Polygon shape; // turned as the body is, about its position
    const b2Rot turn(b.body->GetAngle());
    for (const Vec2& p : b.simple) shape.push_back(from_b2(b2Mul(turn, to_b2(p))));
    const RoomFinder finder(table_, obstacles_.get(), others);
    const auto room = finder.nearest(shape, from_b2(b.body->GetPosition()));
    if (!room) {
        // The table is full: the body may rest where it is until something changes.
        b.stuck = 0;
        b.no_room = true;
        return;
    }
    b.stuck = 0;
    b.flying = true;
    b.flight_target = *room;
    b.body->SetType(b2_kinematicBody);
}

void LayoutEngine::fly(Body& b) {
    constexpr double flight_speed = 1500; // table units per second
    const Vec2 at = from_b2(b.body->GetPosition());
    const Vec2 to = b.flight_target - at;
    const double d = to.norm();
    if (d < 0.5) {
        b.flying = false;
        b.body->SetType(b2_dynamicBody);
        b.body->SetLinearVelocity({0, 0});
        b.body->SetAwake(true);
        return;
    }
    const double speed = std::min(flight_speed, d / params_.step);
    b.body->SetLinearVelocity(to_b2(to / d * speed));
}

void LayoutEngine::land(Body& b) {
    if (!b.flying) return;
    b.flying = false;
    b.stuck = 0;
    b.body->SetType(b.pinned ? b2_staticBody : b2_dynamicBody);
}

void LayoutEngine::step() {
    apply_bonds();
    apply_separation();
    for (auto& [id, b] : bodies_) {
        if (b->dragged && !b->pinned) {
            const Vec2 at = from_b2(b->body->GetPosition());
            b->body->SetLinearVelocity(to_b2((b->drag_target - at) / params_.step));
            b->body->SetAngularVelocity(
                static_cast<float>((b->drag_angle - double(b->body->GetAngle())) / params_.step));
            ++b->steps_since_drag;
        } else {
            apply_escape(*b);
        }
    }
    // One steer a body, towards the sum of its ways out: pulled both ways by two bubbles it
    // lies between, it waits for them to leave first. One that stays stuck flies elsewhere.
    for (auto& [id, b] : bodies_) {
        if (b->flying) {
            fly(*b);
            continue;
        }
        const bool overlapping = b->way_out.norm() > 1e-9;
        if (overlapping) steer(*b->body, b->way_out.normalized(), b->parting);
        b->way_out = Vec2::Zero();
        b->parting = false;
        if (b->body->GetType() != b2_dynamicBody) continue;
        // Stuck: half a second overlapping something without getting anywhere.
        const Vec2 at = from_b2(b->body->GetPosition());
        if (!overlapping) {
            b->stuck = 0;
            continue;
        }
        if (b->stuck == 0) b->stuck_at = at;
        b->stuck += params_.step;
        if (b->stuck < 0.5) continue;
        if ((at - b->stuck_at).norm() < 30)
            relocate(*b);
        else
            b->stuck = 0;
    }
    world_->Step(static_cast<float>(params_.step), 8, 3);
}

bool LayoutEngine::at_rest() const {
    for (const auto& [id, b] : bodies_) {
        if (b->dragged || b->flying) return false;
        if (b->body->GetType() == b2_dynamicBody && b->body->IsAwake()) return false;
    }
    return true;
}

BodyPose LayoutEngine::pose(uint32_t id) const {
    const Body* b = find(id);
    if (!b) return {};
    return {from_b2(b->body->GetPosition()), double(b->body->GetAngle())};
}

Vec2 LayoutEngine::velocity(uint32_t id) const {
    const Body* b = find(id);
    return b ? from_b2(b->body->GetLinearVelocity()) : Vec2(Vec2::Zero());
}

Polygon LayoutEngine::outline(uint32_t id) const {
    Polygon out;
    const Body* b = find(id);
    if (!b) return out;
    const b2Transform& t = b->body->GetTransform();
    for (const Vec2& p : b->outline) out.push_back(from_b2(b2Mul(t, to_b2(p))));
    return out;
}

double LayoutEngine::distance(uint32_t a, uint32_t b) const {
    const Body *ba = find(a), *bb = find(b);
    if (!ba || !bb) return 0;
    return closest_points(*ba->body, *bb->body).distance;
}

std::vector<uint32_t> LayoutEngine::crowded() const {
    std::vector<uint32_t> out;
    for (const auto& [id, b] : bodies_)
        if (b->no_room) out.push_back(id);
    return out;
}

size_t LayoutEngine::fixture_count() const {
    size_t n = 0;
    for (const auto& [id, b] : bodies_)
        for (const b2Fixture* f = b->body->GetFixtureList(); f; f = f->GetNext()) ++n;
    return n;
}

} // namespace bubbles::layout
