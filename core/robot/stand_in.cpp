// The robot stand-in: a simulated Nomad 200 with a base's safety (clamp, watchdog, e-stop).
#include "core/robot/stand_in.h"

#include <algorithm>
#include <cmath>

namespace samuel::core::robot {

namespace {
constexpr double kSubStep = 0.1;  // s: fine enough for the profile's contacts and the watchdog
}

StandIn::StandIn(const Task& task, const Profile& profile, std::uint64_t noiseSeed)
    : task_(task), base_(profile), profile_(profile), noise_(noiseSeed) {
    startTrial(0);
    status_.running = false;  // nothing runs until a trial is asked for
}

StandIn::~StandIn() = default;

void StandIn::startTrial(std::uint64_t layoutSeed) {
    layout_ = generateLayout(task_, layoutSeed);
    world_.reset(), sensors_.reset();  // they hold profile_
    profile_ = drawProfile(base_, deriveSeed(layoutSeed, Stream::ProfileDraw));
    world_ = std::make_unique<RobotWorld>(task_, layout_, profile_);
    sensors_ = std::make_unique<SensorArray>(task_, layout_, profile_,
                                             profile_.deterministic() ? nullptr : &noise_);
    command_ = {};
    sinceCommand_ = 1e9;
    tactile_ = 0;
    status_ = {};
    status_.running = true;
    status_.layoutSeed = layoutSeed;
    status_.distance = std::hypot(task_.goalX - task_.startX, task_.goalY - task_.startY);
}

void StandIn::command(const Action& a) {
    if (estop_) return;
    if (!std::isfinite(a.speed) || !std::isfinite(a.turn)) return;
    command_.speed = std::clamp(a.speed, task_.minSpeed, task_.maxSpeed);
    command_.turn = std::clamp(a.turn, -task_.maxTurn, task_.maxTurn);
    sinceCommand_ = 0;
}

void StandIn::engageEstop() {
    estop_ = true;
    command_ = {};
}

void StandIn::clearEstop() {
    estop_ = false;
}

Action StandIn::applied() const {
    if (estop_ || !status_.running || sinceCommand_ > watchdogTimeout) return {};
    return command_;
}

void StandIn::advance(double seconds) {
    while (seconds > 1e-12 && status_.running) {
        // The watchdog is checked every sub-step, so the wheels stop within one of them.
        const double dt = std::min({seconds, kSubStep,
                                    sinceCommand_ <= watchdogTimeout
                                        ? std::max(watchdogTimeout - sinceCommand_, 1e-3)
                                        : kSubStep});
        const Action a = applied();
        const Contact c = world_->drive(a.speed, a.turn, dt);
        sinceCommand_ += dt;
        seconds -= dt;
        status_.elapsed += dt;
        const Pose p = world_->pose();
        status_.distance = std::hypot(task_.goalX - p.x, task_.goalY - p.y);
        if (c.segments) {
            tactile_ = c.segments;
            status_.running = false;
            status_.outcome = Outcome::Collision;
        } else if (status_.distance <= task_.goalRadius) {
            status_.running = false;
            status_.outcome = Outcome::Success;
        } else if (status_.elapsed >= task_.maxSteps * task_.decisionPeriod - 1e-9) {
            status_.running = false;
            status_.outcome = Outcome::Timeout;
        }
    }
}

RawSensors StandIn::sense() {
    RawSensors raw;
    sensors_->read(world_->pose(), raw);
    raw.tactile = tactile_;
    return raw;
}

Odometry StandIn::odometry() const {
    Odometry o;
    o.pose = world_->pose();
    o.speed = applied().speed;
    return o;
}

}  // namespace samuel::core::robot
