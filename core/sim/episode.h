#pragma once
/// The episode runner: one trial of the task with a controller, up to maxSteps decisions.

#include <cstdint>
#include <string_view>
#include <vector>

#include "core/rules/attributes.h"
#include "core/sim/layout.h"
#include "core/sim/profile.h"
#include "core/sim/sensors.h"
#include "core/sim/task.h"

namespace samuel::core {

/// One velocity-mode command, in/s and deg/s.
struct Action {
    double speed = 0;
    double turn = 0;
    bool operator==(const Action&) const = default;
};

/// How a rule came to fire.
enum class MatchKind : std::uint8_t { None, Full, Partial };

/// A controller's answer for one decision, with what produced it (for traces).
struct Decision {
    Action action;
    int speedRule = -1;  ///< rule that set speed, -1 when held or not rule-based
    int turnRule = -1;   ///< rule that set turn
    MatchKind match = MatchKind::None;
    bool operator==(const Decision&) const = default;
};

/// Maps virtual sensors to actions. One instance per episode at a time (not thread-safe).
class Controller {
public:
    virtual ~Controller() = default;
    /// Called before each episode with a seed for the controller's own choices.
    virtual void beginEpisode(std::uint64_t seed) { (void)seed; }
    /// Called before each decide with the raw rings; rule sets see only the virtual sensors.
    virtual void observe(const RawSensors& raw) { (void)raw; }
    /// Decides the next action; `previous` is the action in force.
    virtual Decision decide(const SensorState& sensors, const Action& previous) = 0;
};

/// How an episode ended.
enum class Outcome : std::uint8_t { Success, Collision, Timeout };
/// "success", "collision" or "timeout".
std::string_view outcomeName(Outcome o);

/// The result of one trial.
struct EpisodeResult {
    Outcome outcome = Outcome::Timeout;
    int steps = 0;             ///< decisions used
    double payoff = 0;         ///< performance measure in [0, 1]
    double finalDistance = 0;  ///< in, robot centre to goal
    bool operator==(const EpisodeResult&) const = default;
};

/// Everything about one decision step, for views, replay and tests.
struct TraceStep {
    int step = 0;
    Pose truePose;  ///< at sensing time
    Pose odometry;  ///< the robot's own estimate at sensing time
    RawSensors raw;
    SensorState sensors{};
    Decision decision;
    bool operator==(const TraceStep&) const = default;
};

/// A recorded episode.
struct Trace {
    Layout layout;
    std::vector<TraceStep> steps;
    Pose finalPose;
    std::uint32_t finalTactile = 0;
    EpisodeResult result;
    bool operator==(const Trace&) const = default;
};

/// Payoff of spec §4 for an outcome.
double payoff(const Task& task, Outcome outcome, int steps, double finalDistance);

/// Runs one trial. `noiseSeed` drives every random knob of the profile (and, through its own
/// sub-stream, the draw of a ranged profile's keys for this episode); `controllerSeed`
/// goes to the controller. When trace is given, it receives every step.
EpisodeResult runEpisode(const Task& task, const Profile& profile, const Layout& layout,
                         Controller& controller, std::uint64_t noiseSeed,
                         std::uint64_t controllerSeed, Trace* trace = nullptr);

/// The hand-coded controller for tests and benchmarks: head for the goal, veer from close
/// sonar readings.
class HeadingController : public Controller {
public:
    Decision decide(const SensorState& s, const Action& previous) override;
};

}  // namespace samuel::core
