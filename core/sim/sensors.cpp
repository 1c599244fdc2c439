// The sonar, infrared and tactile rings: ray and beam models, noise, dropout.
#include "core/sim/sensors.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/random.h"
#include "core/sim/units.h"

namespace samuel::core {

namespace {
constexpr double kSpacing = 2.0 * units::kPi / kRangeSensors;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Sonar groups of spec §3: forward 15,0,1; left 2-6; rear 7,8,9; right 10-14.
double groupMin(const std::array<double, kRangeSensors>& r, int first, int count) {
    double m = kInf;
    for (int k = 0; k < count; ++k) m = std::min(m, r[(first + k) % kRangeSensors]);
    return m;
}
}  // namespace

SensorArray::SensorArray(const Task& task, const Layout& layout, const Profile& profile, Rng* noise)
    : task_(task), profile_(profile), noise_(noise) {
    const auto n = layout.boxes.size();
    x0_.resize(n), y0_.resize(n), x1_.resize(n), y1_.resize(n), refl_.resize(n);
    rx0_.resize(n), ry0_.resize(n), rx1_.resize(n), ry1_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Box& b = layout.boxes[i];
        x0_[i] = b.minX(), y0_[i] = b.minY(), x1_[i] = b.maxX(), y1_[i] = b.maxY();
        refl_[i] = profile.ir.reflectanceMin;
        if (noise && profile.ir.reflectanceMax > profile.ir.reflectanceMin)
            refl_[i] = noise->uniform(profile.ir.reflectanceMin, profile.ir.reflectanceMax);
    }
    double brightest = profile.ir.wallReflectance;
    for (double r : refl_) brightest = std::max(brightest, r);
    for (double r : refl_) sqrtRefl_.push_back(std::sqrt(r));
    sqrtWall_ = std::sqrt(profile.ir.wallReflectance);
    sonar_ = makeBeam(profile.sonar);
    ir_ = makeBeam(profile.ir);
    rayOnly_ = !sonar_.beam && !ir_.beam && profile.deterministic();
    // A surface farther than this from the centre reads beyond the maximum (an inch to spare
    // for rounding): the sonar's range, and the IR's as the brightest surface stretches it.
    sonarReach_ = task.robotRadius + kSonarMax + 1.0;
    irReach_ = task.robotRadius + kIrMax * std::sqrt(brightest) + 1.0;
    // A box any ray of a cone can hit overlaps the cone; a hundredth of a radian more keeps the
    // test on the safe side of rounding.
    const double half = 0.5 * units::degToRad(std::max(sonar_.beam ? profile.sonar.beamWidth : 0.0,
                                                       ir_.beam ? profile.ir.beamWidth : 0.0)) +
                        0.01;
    coneCos_ = std::cos(half), coneSin_ = std::sin(half);
    setsFit_ = n <= 64;
}

double SensorArray::finish(const RangeSensorModel& m, double reading, double minRange,
                           double maxRange) {
    if (noise_) {
        if (m.dropout > 0 && noise_->chance(m.dropout)) return maxRange;
        if (reading < maxRange && (m.noiseSd > 0 || m.noiseFraction > 0))
            reading += noise_->normal() * (m.noiseSd + m.noiseFraction * reading);
    }
    return std::clamp(reading, minRange, maxRange);
}

SensorArray::Beam SensorArray::makeBeam(const RangeSensorModel& m) {
    Beam b;
    b.beam = m.model == "beam";
    const int rays = b.beam ? m.beamRays : 1;
    const double width = units::degToRad(m.beamWidth);
    for (int k = 0; k < rays; ++k) {
        const double off = rays == 1 ? 0.0 : width * (k / double(rays - 1) - 0.5);
        b.cos.push_back(std::cos(off));
        b.sin.push_back(std::sin(off));
    }
    // An echo returns while the incidence stays within the cutoff; 90 degrees: always.
    if (b.beam && m.specularCutoff < 90) b.cosCutoff = std::cos(units::degToRad(m.specularCutoff));
    return b;
}

// The nearest echo of one transducer whose axis points along (c, s).
double SensorArray::readRing(const RangeSensorModel& m, const Beam& beam, BoxSet boxes, bool seen,
                             const Pose& pose, double c, double s, double maxRange, double minRange,
                             bool ir) {
    const double r = task_.robotRadius;
    double nearest = kInf;
    for (std::size_t k = 0; seen && k < beam.cos.size(); ++k) {
        // The axis turned by the ray's offset (exactly the axis for a single ray).
        const double dx = c * beam.cos[k] - s * beam.sin[k];
        const double dy = s * beam.cos[k] + c * beam.sin[k];
        double cosInc = 1, sqrtRefl = 1;
        const double t = castSome(boxes, pose, dx, dy, &cosInc, &sqrtRefl);
        if (cosInc < beam.cosCutoff) continue;  // specular: the echo misses the transducer
        double d = t - r;
        if (ir) d /= sqrtRefl;  // intensity ~ reflectance / d^2
        nearest = std::min(nearest, d);
    }
    if (!(nearest < maxRange)) nearest = maxRange;
    return finish(m, nearest, minRange, maxRange);
}

void SensorArray::read(const Pose& pose, RawSensors& out) {
    placeBoxes(pose);
    if (rayOnly_) {
        // The paper's setting: one ray per bearing serves both rings.
        const double r = task_.robotRadius;
        static const double kc = std::cos(kSpacing), ks = std::sin(kSpacing);
        double c = std::cos(pose.theta), s = std::sin(pose.theta);
        for (int i = 0; i < kRangeSensors; ++i) {
            const double d = range(pose, c, s) - r;
            const double nc = c * kc - s * ks;  // rotate by one transducer spacing
            s = s * kc + c * ks;
            c = nc;
            out.sonar[i] = std::clamp(d, kSonarMin, kSonarMax);
            out.ir[i] = std::clamp(d, 0.0, kIrMax);
        }
        return;
    }
    Axes axisC, axisS;  // one axis per bearing, for both rings
    for (int i = 0; i < kRangeSensors; ++i) {
        const double a = pose.theta + i * kSpacing;
        axisC[std::size_t(i)] = std::cos(a), axisS[std::size_t(i)] = std::sin(a);
    }
    placeSets(pose, axisC, axisS);
    for (int i = 0; i < kRangeSensors; ++i) {
        const double c = axisC[std::size_t(i)], s = axisS[std::size_t(i)];
        const BoxSet so = sonarSet_[i], ir = irSet_[i];
        out.sonar[i] = readRing(profile_.sonar, sonar_, so, so || sonarWall_, pose, c, s, kSonarMax,
                                kSonarMin, false);
        out.ir[i] = readRing(profile_.ir, ir_, ir, ir || irWall_, pose, c, s, kIrMax, 0.0, true);
    }
}

int tactileSegment(double bearing) {
    double deg = units::radToDeg(bearing);
    deg = std::fmod(deg, 360.0);
    if (deg < 0) deg += 360.0;
    return std::min(kTactileSegments - 1, static_cast<int>(deg / (360.0 / kTactileSegments)));
}

SensorState virtualSensors(const RawSensors& raw, const Pose& odometry, const Task& task, int step,
                           double speed) {
    SensorState s{};
    auto set = [&](Attr a, double v) { s[static_cast<std::size_t>(a)] = v; };
    set(Attr::ForwardSonar, groupMin(raw.sonar, 15, 3));
    set(Attr::LeftSonar, groupMin(raw.sonar, 2, 5));
    set(Attr::RearSonar, groupMin(raw.sonar, 7, 3));
    set(Attr::RightSonar, groupMin(raw.sonar, 10, 5));
    set(Attr::ForwardIr, groupMin(raw.ir, 15, 3));
    set(Attr::LeftIr, groupMin(raw.ir, 2, 5));
    set(Attr::RearIr, groupMin(raw.ir, 7, 3));
    set(Attr::RightIr, groupMin(raw.ir, 10, 5));
    set(Attr::Time, step);
    set(Attr::Speed, speed);
    const double gx = task.goalX - odometry.x;
    const double gy = task.goalY - odometry.y;
    set(Attr::Range, std::hypot(gx, gy));
    set(Attr::Bearing, units::wrapDeg(units::radToDeg(std::atan2(gy, gx) - odometry.theta)));
    return s;
}

}  // namespace samuel::core
