// Hand-coded reactive controllers, the baselines of the chart and the results.
#include "core/sim/baselines.h"

#include <algorithm>
#include <cmath>

namespace samuel::core {

namespace {
double at(const SensorState& s, Attr a) {
    return s[static_cast<std::size_t>(a)];
}

double wrapDeg(double d) {
    return std::remainder(d, 360.0);  // into [-180, 180]
}

// Turns toward a close flank are cut to straight ahead; very close ones push away.
double guardFlanks(double turn, double left, double right, double flank) {
    if (left < flank / 2 && right < flank / 2) return 0;  // squeezed: turn toward neither
    if (left < flank) turn = std::min(turn, left < flank / 2 ? -20.0 : 0.0);
    if (right < flank) turn = std::max(turn, right < flank / 2 ? 20.0 : 0.0);
    return turn;
}
}  // namespace

Decision GapController::decide(const SensorState& s, const Action& previous) {
    (void)previous;
    const double bearing = at(s, Attr::Bearing);
    constexpr double kSector = 360.0 / kRangeSensors;
    double bestCost = 1e9, target = 0;
    for (int k = 0; k < kRangeSensors; ++k) {
        const auto& sonar = raw_.sonar;
        const bool open = sonar[k] > p_.clearAhead &&
                          sonar[(k + 1) % kRangeSensors] > p_.clearSide &&
                          sonar[(k + kRangeSensors - 1) % kRangeSensors] > p_.clearSide;
        if (!open) continue;
        const double dir = k * kSector;
        // Within an open sector any heading will do: take the one closest to the goal,
        // measuring the goal's offset from the sector's axis the short way round.
        const double rel = wrapDeg(bearing - dir);
        const double within = std::clamp(rel, -kSector / 2, kSector / 2);
        const double cost = std::fabs(rel - within);
        if (cost < bestCost) bestCost = cost, target = wrapDeg(dir + within);
    }
    Decision d;
    if (bestCost > 1e8) {
        d.action = {0, 40};  // boxed in: pivot until a gap opens
    } else {
        d.action.speed = raw_.sonar[0] < 8 ? 0 : 5;
        d.action.turn = std::clamp(target * p_.gain, -40.0, 40.0);
    }
    auto nearest = [&](std::initializer_list<int> ks) {
        double m = 1e9;
        for (int k : ks) m = std::min({m, raw_.sonar[k], raw_.ir[k]});
        return m;
    };
    d.action.turn =
        guardFlanks(d.action.turn, nearest({1, 2, 3, 4}), nearest({15, 14, 13, 12}), p_.flank);
    return d;
}

Decision SideAwareController::decide(const SensorState& s, const Action& previous) {
    (void)previous;
    const double bearing = at(s, Attr::Bearing);
    const double left = at(s, Attr::LeftSonar), right = at(s, Attr::RightSonar);
    Decision d;
    d.action.speed = 5;
    d.action.turn = std::clamp(bearing * p_.gain, -40.0, 40.0);
    if (at(s, Attr::ForwardSonar) < p_.blocked) {
        const double toGoal = bearing >= 0 ? p_.hardTurn : -p_.hardTurn;
        const double goalSide = bearing >= 0 ? left : right;
        const double otherSide = bearing >= 0 ? right : left;
        // Toward the goal's side unless it is closed: then the other side if open, else the
        // freer side when comparing.
        d.action.turn = toGoal;
        if (goalSide <= p_.sideOpen) {
            if (otherSide > p_.sideOpen)
                d.action.turn = -toGoal;
            else if (p_.compareSides)
                d.action.turn = left > right ? p_.hardTurn : -p_.hardTurn;
        }
        if (at(s, Attr::ForwardIr) < p_.stop) d.action.speed = 0;
    }
    d.action.turn = guardFlanks(d.action.turn, at(s, Attr::LeftIr), at(s, Attr::RightIr), p_.flank);
    return d;
}

std::vector<std::string_view> baselineNames() {
    return {"heading", "gap", "side-aware", "side-aware-no-compare"};
}

std::string baselineNameList() {
    std::string out;
    for (auto n : baselineNames()) out += (out.empty() ? "" : ", ") + std::string(n);
    return out;
}

std::unique_ptr<Controller> makeBaseline(std::string_view name) {
    if (name == "heading") return std::make_unique<HeadingController>();
    if (name == "gap") return std::make_unique<GapController>();
    if (name == "side-aware") return std::make_unique<SideAwareController>();
    if (name == "side-aware-no-compare") {
        // Without the comparison, the search preferred a short 'open side' reach.
        SideAwareController::Params p;
        p.compareSides = false;
        p.sideOpen = 18;
        p.gain = 0.5;
        return std::make_unique<SideAwareController>(p);
    }
    return nullptr;
}

}  // namespace samuel::core
