#pragma once
/// Hand-coded reactive controllers that are not rule sets: reference points for what a
/// reactive behaviour can reach in a task, beside the learned rule sets (docs/results.md).

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/sim/episode.h"

namespace samuel::core {

/// Gap seeking on the whole sonar and IR ring: of the 16 sonar directions whose ray and both
/// neighbours are clear, head for the one nearest the goal, and never turn toward a flank
/// that the near sensors say is close. Sees what the virtual sensors hide: one reading per
/// direction rather than the minimum of a group.
class GapController : public Controller {
public:
    /// Tuned by random search on 600 layouts of the paper task (docs/results.md).
    struct Params {
        double clearAhead = 80;  ///< in: a direction is open when its sonar reads more
        double clearSide = 30;   ///< in: ...and both neighbouring sonars read more than this
        double gain = 1.75;      ///< turn (deg/s) per degree between heading and chosen direction
        double flank = 14;       ///< in: a flank reading below this forbids turning toward it
    };
    GapController() = default;
    explicit GapController(Params p) : p_(p) {}
    void observe(const RawSensors& raw) override { raw_ = raw; }
    Decision decide(const SensorState& s, const Action& previous) override;

private:
    Params p_;
    RawSensors raw_;
};

/// The best reactive behaviour found on the virtual sensors alone (what rules see), with
/// one thing rules cannot say: when both sides are blocked it turns toward the side whose
/// sonar reads farther. Steers for the goal in proportion to the bearing, turns hard toward
/// the goal's side when something is ahead, stops when the infrared says it is close, and
/// never turns toward a flank the infrared says is close.
class SideAwareController : public Controller {
public:
    /// Tuned by random search on 600 layouts of the paper task (docs/results.md).
    struct Params {
        double blocked = 21;       ///< in: forward sonar below this means something is ahead
        double stop = 8;           ///< in: forward IR below this stops the robot
        double gain = 0.75;        ///< turn (deg/s) per degree of bearing on open floor
        double flank = 12;         ///< in: side IR below this forbids turning toward that side
        double sideOpen = 102;     ///< in: a side whose sonar reads more is free to turn into
        double hardTurn = 40;      ///< deg/s when something is ahead
        bool compareSides = true;  ///< false: when both sides are blocked, turn toward the goal
    };
    SideAwareController() = default;
    explicit SideAwareController(Params p) : p_(p) {}
    Decision decide(const SensorState& s, const Action& previous) override;

private:
    Params p_;
};

/// Names accepted by makeBaseline: "heading", "gap", "side-aware", "side-aware-no-compare".
std::vector<std::string_view> baselineNames();

/// The names as one comma-separated list, for help texts and errors.
std::string baselineNameList();

/// A new controller by name, or nullptr for an unknown name.
std::unique_ptr<Controller> makeBaseline(std::string_view name);

}  // namespace samuel::core
