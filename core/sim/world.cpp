// The robot and the room in Box2D: driving, sub-steps, contacts, and open floor without it.
#include "core/sim/world.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>

#include "core/sim/units.h"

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

namespace {
// Box2D makes a contact only when the disc comes within its radius plus the polygon skin
// (b2_polygonRadius, 0.01 m = 0.39 in) of a shape; a drive that keeps a full inch more than
// that from everything cannot touch anything.
constexpr double kOpenFloorMarginIn = 1.0;
}  // namespace

RobotWorld::RobotWorld(const Task& task, const Layout& layout, const Profile& profile)
    : task_(task),
      profile_(profile),
      boxes_(layout.boxes),
      x_(float(units::inToM(task.startX))),
      y_(float(units::inToM(task.startY))),
      angle_(float(units::degToRad(task.startHeading))) {}

RobotWorld::~RobotWorld() = default;

void RobotWorld::buildEngine() {
    using units::inToM;
    world_ = std::make_unique<b2World>(b2Vec2(0, 0));
    listener_ = std::make_unique<Listener>();
    world_->SetContactListener(listener_.get());
    b2BodyDef groundDef;
    b2Body* ground = world_->CreateBody(&groundDef);
    const float w = static_cast<float>(inToM(task_.roomWidth));
    const float h = static_cast<float>(inToM(task_.roomHeight));
    const b2Vec2 corners[4] = {{0, 0}, {w, 0}, {w, h}, {0, h}};
    for (int i = 0; i < 4; ++i) {
        b2EdgeShape edge;
        edge.SetTwoSided(corners[i], corners[(i + 1) % 4]);
        ground->CreateFixture(&edge, 0.0f);
    }
    for (const Box& b : boxes_) {
        b2PolygonShape shape;
        const auto half = static_cast<float>(inToM(b.side / 2));
        shape.SetAsBox(half, half, b2Vec2(float(inToM(b.cx)), float(inToM(b.cy))), 0.0f);
        ground->CreateFixture(&shape, 0.0f);
    }
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position.Set(x_, y_);
    def.angle = angle_;
    def.bullet = true;
    robot_ = world_->CreateBody(&def);
    b2CircleShape disc;
    disc.m_radius = float(inToM(task_.robotRadius));
    b2FixtureDef fix;
    fix.shape = &disc;
    fix.density = float(profile_.robotMass / (units::kPi * disc.m_radius * disc.m_radius));
    fix.friction = 0.3f;
    robot_->CreateFixture(&fix);
    engineStale_ = false;
}

Pose RobotWorld::pose() const {
    return {units::mToIn(x_), units::mToIn(y_), units::wrapRad(angle_)};
}

// True when no wall or box surface lies within `reach` inches of the robot's centre.
bool RobotWorld::nothingWithin(double reach) const {
    const double px = units::mToIn(x_), py = units::mToIn(y_);
    if (std::min({px, py, task_.roomWidth - px, task_.roomHeight - py}) <= reach) return false;
    for (const Box& b : boxes_) {
        const double dx = std::max({b.minX() - px, 0.0, px - b.maxX()});
        const double dy = std::max({b.minY() - py, 0.0, py - b.maxY()});
        if (dx * dx + dy * dy <= reach * reach) return false;
    }
    return true;
}

Contact RobotWorld::drive(double speed, double turn, double duration) {
    Contact result;
    const double omega = units::degToRad(turn);
    const double v = units::inToM(speed);
    const int steps = std::max(1, static_cast<int>(std::ceil(duration / profile_.substep - 1e-9)));
    const double dt = duration / steps;
    const double threshold = profile_.tactileForceThreshold;
    const bool open = shortcut_ && nothingWithin(task_.robotRadius + std::fabs(speed) * duration +
                                                 kOpenFloorMarginIn);
    for (int s = 0; s < steps; ++s) {
        // Velocity mode: the drive holds the commanded rates; the turret follows the heading.
        const double a = double(angle_) + 0.5 * omega * dt;
        const b2Vec2 vel(float(v * std::cos(a)), float(v * std::sin(a)));
        if (open) {
            // What b2World::Step does to a free body with no damping or gravity, in its own
            // single precision: c += h v, a += h w.
            const float h = float(dt);
            x_ += h * vel.x;
            y_ += h * vel.y;
            angle_ += h * float(omega);
            engineStale_ = true;
            ++openSteps_;
            continue;
        }
        if (!world_) buildEngine();
        if (engineStale_) robot_->SetTransform(b2Vec2(x_, y_), angle_);
        engineStale_ = false;
        robot_->SetLinearVelocity(vel);
        robot_->SetAngularVelocity(float(omega));
        listener_->impulses.n = 0;
        world_->Step(float(dt), 6, 2);
        ++engineSteps_;
        x_ = robot_->GetPosition().x, y_ = robot_->GetPosition().y, angle_ = robot_->GetAngle();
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
