#pragma once
/// The Nomad 200 in a Box2D world: a disc driven in velocity mode among static walls and
/// boxes. One world per episode; never shared between threads. In open floor, where nothing
/// can touch the robot during a drive, the motion Box2D would integrate is computed directly
/// and the engine is not stepped (nor built, until the robot first nears something).

#include <cstdint>
#include <memory>
#include <vector>

#include "core/sim/layout.h"
#include "core/sim/profile.h"
#include "core/sim/sensors.h"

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

    /// Whether drives in open floor skip the engine (the default). Off, every sub-step is
    /// stepped by Box2D: the reference the shortcut is tested and benchmarked against.
    void setOpenFloorShortcut(bool enabled) { shortcut_ = enabled; }

    /// Sub-steps Box2D has stepped so far, and sub-steps integrated in open floor without it.
    long engineSteps() const { return engineSteps_; }
    long openSteps() const { return openSteps_; }

private:
    class Listener;
    void buildEngine();
    bool nothingWithin(double reach) const;
    const Task& task_;
    const Profile& profile_;
    std::vector<Box> boxes_;
    // The body's state exactly as Box2D holds it (metres, radians, single precision).
    float x_ = 0, y_ = 0, angle_ = 0;
    bool engineStale_ = false;  // the body lags x_, y_, angle_
    bool shortcut_ = true;
    long engineSteps_ = 0, openSteps_ = 0;
    std::unique_ptr<b2World> world_;
    std::unique_ptr<Listener> listener_;
    b2Body* robot_ = nullptr;
};

}  // namespace samuel::core
