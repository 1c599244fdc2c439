// One episode: sense, decide, drive, until success, collision or timeout.
#include "core/sim/episode.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/random.h"
#include "core/sim/units.h"
#include "core/sim/world.h"

namespace samuel::core {

std::string_view outcomeName(Outcome o) {
    switch (o) {
        case Outcome::Success:
            return "success";
        case Outcome::Collision:
            return "collision";
        case Outcome::Timeout:
            return "timeout";
    }
    return "?";
}

double payoff(const Task& task, Outcome outcome, int steps, double finalDistance) {
    const PayoffSpec& p = task.payoff;
    switch (outcome) {
        case Outcome::Success:
            return p.successBase - p.successStepWeight * steps / double(task.maxSteps);
        case Outcome::Collision:
            return p.collisionPayoff;
        case Outcome::Timeout: {
            const double d0 = std::hypot(task.goalX - task.startX, task.goalY - task.startY);
            return p.timeoutWeight * std::max(0.0, 1.0 - finalDistance / d0);
        }
    }
    return 0;
}

namespace {

double distanceToGoal(const Task& t, const Pose& p) {
    return std::hypot(t.goalX - p.x, t.goalY - p.y);
}

// Dead reckoning: the wheels report the commanded share of the true motion (slip hides the
// rest), plus heading drift and a scale error.
void integrateOdometry(Pose& odom, const Pose& before, const Pose& after, double slip,
                       double turnSlip, const Profile& profile, Rng* noise) {
    const double dx = after.x - before.x, dy = after.y - before.y;
    const double c = std::cos(before.theta), s = std::sin(before.theta);
    double fwd = (c * dx + s * dy) / (1.0 - slip);
    double side = (-s * dx + c * dy) / (1.0 - slip);
    double dth = units::wrapRad(after.theta - before.theta) / (1.0 - turnSlip);
    if (noise) {
        if (profile.odometryScaleSd > 0) {
            const double k = 1.0 + profile.odometryScaleSd * noise->normal();
            fwd *= k, side *= k;
        }
        if (profile.odometryDriftSd > 0)
            dth += units::degToRad(profile.odometryDriftSd) * noise->normal();
    }
    const double oc = std::cos(odom.theta), os = std::sin(odom.theta);
    odom.x += oc * fwd - os * side;
    odom.y += os * fwd + oc * side;
    odom.theta = units::wrapRad(odom.theta + dth);
}

Action limitAction(const Task& task, const Profile& profile, Action want, const Action& prev) {
    want.speed = std::clamp(want.speed, task.minSpeed, task.maxSpeed);
    want.turn = std::clamp(want.turn, -task.maxTurn, task.maxTurn);
    if (profile.accelLimit > 0) {
        const double dv = profile.accelLimit * task.decisionPeriod;
        want.speed = std::clamp(want.speed, prev.speed - dv, prev.speed + dv);
    }
    if (profile.turnAccelLimit > 0) {
        const double dw = profile.turnAccelLimit * task.decisionPeriod;
        want.turn = std::clamp(want.turn, prev.turn - dw, prev.turn + dw);
    }
    return want;
}

}  // namespace

namespace {

// One decision period of driving: the command reaches the wheels after the link's delay
// (until then the last one holds), both scaled by this period's wheel slip.
struct Drive {
    Contact contact;
    double slip = 0, turnSlip = 0;
};
Drive driveOneDecision(RobotWorld& world, const Task& task, const Profile& profile, Rng* noise,
                       const Action& prev, const Action& next) {
    double delay = profile.delay;
    if (noise && profile.delayJitter > 0)
        delay += noise->uniform(-profile.delayJitter, profile.delayJitter);
    delay = std::clamp(delay, 0.0, 0.95 * task.decisionPeriod);
    Drive d;
    d.slip = noise && profile.slipMax > 0 ? noise->uniform(0, profile.slipMax) : 0;
    d.turnSlip = noise && profile.turnSlipMax > 0 ? noise->uniform(0, profile.turnSlipMax) : 0;
    if (delay > 0)
        d.contact = world.drive(prev.speed * (1 - d.slip), prev.turn * (1 - d.turnSlip), delay);
    if (!d.contact.segments)
        d.contact = world.drive(next.speed * (1 - d.slip), next.turn * (1 - d.turnSlip),
                                task.decisionPeriod - delay);
    return d;
}

// The episode's noise stream, when its profile needs one.
std::optional<Rng> noiseStream(const Profile& p, std::uint64_t seed) {
    if (p.deterministic() && p.delay == 0) return std::nullopt;
    return Rng(seed);
}

void beginTrace(Trace& trace, const Layout& layout, const Task& task) {
    trace.layout = layout;
    trace.steps.clear();
    trace.steps.reserve(task.maxSteps);
}

}  // namespace

EpisodeResult runEpisode(const Task& task, const Profile& given, const Layout& layout,
                         Controller& controller, std::uint64_t noiseSeed,
                         std::uint64_t controllerSeed, Trace* trace) {
    // A ranged profile is drawn from a stream of its own beside the noise stream, so a fixed
    // profile's episode draws exactly the numbers it always did.
    std::optional<Profile> drawn;
    if (given.ranged()) drawn = drawProfile(given, deriveSeed(noiseSeed, Stream::ProfileDraw));
    const Profile& profile = drawn ? *drawn : given;
    std::optional<Rng> noiseRng = noiseStream(profile, noiseSeed);
    Rng* noise = noiseRng ? &*noiseRng : nullptr;
    RobotWorld world(task, layout, profile);
    SensorArray sensors(task, layout, profile, noise);
    const bool perfectOdometry = profile.perfectOdometry();
    controller.beginEpisode(controllerSeed);
    if (trace) beginTrace(*trace, layout, task);

    Pose odom = world.pose();
    Action prev;
    RawSensors raw;
    EpisodeResult result;
    std::uint32_t tactile = 0;
    for (int step = 0; step < task.maxSteps; ++step) {
        const Pose now = world.pose();
        sensors.read(now, raw);
        raw.tactile = tactile;
        const SensorState vs = virtualSensors(raw, odom, task, step, prev.speed);
        controller.observe(raw);
        Decision d = controller.decide(vs, prev);
        d.action = limitAction(task, profile, d.action, prev);
        if (trace) trace->steps.push_back({step, now, odom, raw, vs, d});

        const Drive drive = driveOneDecision(world, task, profile, noise, prev, d.action);
        const Contact& contact = drive.contact;
        const Pose after = world.pose();
        if (perfectOdometry)
            odom = after;
        else
            integrateOdometry(odom, now, after, drive.slip, drive.turnSlip, profile, noise);
        tactile = contact.segments;
        prev = d.action;
        result.steps = step + 1;
        result.finalDistance = distanceToGoal(task, after);
        if (contact.segments) {
            result.outcome = Outcome::Collision;
            break;
        }
        if (result.finalDistance <= task.goalRadius) {
            result.outcome = Outcome::Success;
            break;
        }
        result.outcome = Outcome::Timeout;
    }
    result.payoff = payoff(task, result.outcome, result.steps, result.finalDistance);
    if (trace) {
        trace->finalPose = world.pose();
        trace->finalTactile = tactile;
        trace->result = result;
    }
    return result;
}

Decision HeadingController::decide(const SensorState& s, const Action& previous) {
    (void)previous;
    auto at = [&](Attr a) { return s[static_cast<std::size_t>(a)]; };
    Decision d;
    const double front = at(Attr::ForwardSonar);
    const double left = at(Attr::LeftSonar);
    const double right = at(Attr::RightSonar);
    const double bearing = at(Attr::Bearing);
    d.action.speed = front < 12 ? 0.0 : 5.0;
    d.action.turn = std::clamp(bearing * 2.0, -40.0, 40.0);
    if (front < 30)
        d.action.turn = left > right ? 40.0 : -40.0;
    else if (left < 10)
        d.action.turn = -20.0;
    else if (right < 10)
        d.action.turn = 20.0;
    return d;
}

}  // namespace samuel::core
