// The robot and the room in Box2D: driving, sub-steps and contacts.
#include "sim/world.h"

#include <box2d/box2d.h>

#include <cmath>

#include "sim/units.h"

namespace samuel::core {

// Sums the normal impulses on the robot during one sub-step.
class RobotWorld::Listener : public b2ContactListener {
public:
    void PostSolve(b2Contact* contact, const b2ContactImpulse* impulse) override {
        double sum = 0;
        for (int i = 0; i < impulse->count; ++i) sum += impulse->normalImpulses[i];
        impulses[contact] += sum;  // keyed by contact, read back after the sub-step
    }
    struct Entry {
        b2Contact* contact;
        double impulse;
    };
    // A tiny flat map: the robot touches at most a handful of things at once.
    struct Map {
        Entry e[8];
        int n = 0;
        double& operator[](b2Contact* c) {
            for (int i = 0; i < n; ++i)
                if (e[i].contact == c) return e[i].impulse;
            if (n == 8) return e[7].impulse;
            e[n] = {c, 0.0};
            return e[n++].impulse;
        }
        double get(b2Contact* c) const {
            for (int i = 0; i < n; ++i)
                if (e[i].contact == c) return e[i].impulse;
            return 0.0;
        }
    } impulses;
};

RobotWorld::RobotWorld(const Task& task, const Layout& layout, const Profile& profile)
    : profile_(profile),
      world_(std::make_unique<b2World>(b2Vec2(0, 0))),
      listener_(std::make_unique<Listener>()) {
    using units::inToM;
    world_->SetContactListener(listener_.get());
    b2BodyDef groundDef;
    b2Body* ground = world_->CreateBody(&groundDef);
    const float w = static_cast<float>(inToM(task.roomWidth));
    const float h = static_cast<float>(inToM(task.roomHeight));
    const b2Vec2 corners[4] = {{0, 0}, {w, 0}, {w, h}, {0, h}};
    for (int i = 0; i < 4; ++i) {
        b2EdgeShape edge;
        edge.SetTwoSided(corners[i], corners[(i + 1) % 4]);
        ground->CreateFixture(&edge, 0.0f);
    }
    for (const Box& b : layout.boxes) {
        b2PolygonShape shape;
        const auto half = static_cast<float>(inToM(b.side / 2));
        shape.SetAsBox(half, half, b2Vec2(float(inToM(b.cx)), float(inToM(b.cy))), 0.0f);
        ground->CreateFixture(&shape, 0.0f);
    }
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position.Set(float(inToM(task.startX)), float(inToM(task.startY)));
    def.angle = float(units::degToRad(task.startHeading));
    def.bullet = true;
    robot_ = world_->CreateBody(&def);
    b2CircleShape disc;
    disc.m_radius = float(inToM(task.robotRadius));
    b2FixtureDef fix;
    fix.shape = &disc;
    fix.density = float(profile.robotMass / (units::kPi * disc.m_radius * disc.m_radius));
    fix.friction = 0.3f;
    robot_->CreateFixture(&fix);
}

RobotWorld::~RobotWorld() = default;

Pose RobotWorld::pose() const {
    const b2Vec2 p = robot_->GetPosition();
    return {units::mToIn(p.x), units::mToIn(p.y), units::wrapRad(robot_->GetAngle())};
}

Contact RobotWorld::drive(double speed, double turn, double duration) {
    Contact result;
    const double omega = units::degToRad(turn);
    const double v = units::inToM(speed);
    const int steps = std::max(1, static_cast<int>(std::ceil(duration / profile_.substep - 1e-9)));
    const double dt = duration / steps;
    const double threshold = profile_.tactileForceThreshold;
    for (int s = 0; s < steps; ++s) {
        // Velocity mode: the drive holds the commanded rates; the turret follows the heading.
        const double a = robot_->GetAngle() + 0.5 * omega * dt;
        robot_->SetLinearVelocity(b2Vec2(float(v * std::cos(a)), float(v * std::sin(a))));
        robot_->SetAngularVelocity(float(omega));
        listener_->impulses.n = 0;
        world_->Step(float(dt), 6, 2);
        for (b2ContactEdge* ce = robot_->GetContactList(); ce; ce = ce->next) {
            b2Contact* c = ce->contact;
            if (!c->IsTouching() || c->GetManifold()->pointCount == 0) continue;
            result.touched = true;
            const double force = listener_->impulses.get(c) / dt;
            result.peakForce = std::max(result.peakForce, force);
            if (threshold > 0 && force < threshold) continue;
            b2WorldManifold wm;
            c->GetWorldManifold(&wm);
            const b2Vec2 centre = robot_->GetPosition();
            const b2Vec2 d = wm.points[0] - centre;
            const double bearing = std::atan2(d.y, d.x) - robot_->GetAngle();
            result.segments |= 1u << tactileSegment(bearing);
        }
        if (result.segments) break;
    }
    return result;
}

}  // namespace samuel::core
