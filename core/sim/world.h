#pragma once
/// The Nomad 200 in a Box2D world: a disc driven in velocity mode among static walls and
/// boxes. One world per episode; never shared between threads.

#include <cstdint>
#include <memory>

#include "sim/layout.h"
#include "sim/profile.h"
#include "sim/sensors.h"

class b2World;
class b2Body;

namespace samuel::core {

/// What the tactile ring felt during one drive() call.
struct Contact {
    std::uint32_t segments = 0;  ///< segments whose force passed the threshold
    double peakForce = 0;        ///< N, largest contact force seen
    bool touched = false;        ///< any contact at all, fired or not
};

/// The physical robot and room.
class RobotWorld {
public:
    RobotWorld(const Task& task, const Layout& layout, const Profile& profile);
    ~RobotWorld();
    RobotWorld(const RobotWorld&) = delete;
    RobotWorld& operator=(const RobotWorld&) = delete;

    /// True pose in inches and radians.
    Pose pose() const;

    /// Drives with translation `speed` (in/s) and rotation `turn` (deg/s) for `duration`
    /// seconds in physics sub-steps of at most the profile's sub-step; stops early at a
    /// contact that fires the tactile ring. Returns what the ring felt.
    Contact drive(double speed, double turn, double duration);

private:
    class Listener;
    const Profile& profile_;
    std::unique_ptr<b2World> world_;
    std::unique_ptr<Listener> listener_;
    b2Body* robot_ = nullptr;
};

}  // namespace samuel::core
