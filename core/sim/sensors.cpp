// The sonar, infrared and tactile rings: ray and beam models, noise, dropout.
#include "sim/sensors.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "random.h"
#include "sim/units.h"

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
    for (std::size_t i = 0; i < n; ++i) {
        const Box& b = layout.boxes[i];
        x0_[i] = b.minX(), y0_[i] = b.minY(), x1_[i] = b.maxX(), y1_[i] = b.maxY();
        refl_[i] = profile.ir.reflectanceMin;
        if (noise && profile.ir.reflectanceMax > profile.ir.reflectanceMin)
            refl_[i] = noise->uniform(profile.ir.reflectanceMin, profile.ir.reflectanceMax);
    }
    sonarBeam_ = profile.sonar.model == "beam";
    irBeam_ = profile.ir.model == "beam";
    rayOnly_ = !sonarBeam_ && !irBeam_ && profile.deterministic();
}

double SensorArray::cast(double x, double y, double dx, double dy, double* incidence,
                         double* reflectance) const {
    // Walls: the ray starts inside the room and leaves through the nearest wall.
    const double tx = dx > 0 ? (task_.roomWidth - x) / dx : dx < 0 ? -x / dx : kInf;
    const double ty = dy > 0 ? (task_.roomHeight - y) / dy : dy < 0 ? -y / dy : kInf;
    double best = std::max(0.0, std::min(tx, ty));
    bool hitX = tx <= ty;  // normal along x
    int hitBox = -1;
    const double ix = dx != 0 ? 1.0 / dx : kInf;
    const double iy = dy != 0 ? 1.0 / dy : kInf;
    for (std::size_t i = 0; i < x0_.size(); ++i) {
        // Slab test; t_near is the entry distance.
        double ax = (x0_[i] - x) * ix, bx = (x1_[i] - x) * ix;
        double ay = (y0_[i] - y) * iy, by = (y1_[i] - y) * iy;
        if (ax > bx) std::swap(ax, bx);
        if (ay > by) std::swap(ay, by);
        if (std::isnan(ax)) ax = -kInf, bx = kInf;  // ray parallel and inside the slab
        if (std::isnan(ay)) ay = -kInf, by = kInf;
        const double tnear = std::max(ax, ay);
        const double tfar = std::min(bx, by);
        if (tnear <= tfar && tfar >= 0 && tnear < best) {
            best = std::max(tnear, 0.0);
            hitX = ax >= ay;
            hitBox = static_cast<int>(i);
        }
    }
    if (incidence) *incidence = std::acos(std::min(1.0, std::fabs(hitX ? dx : dy)));
    if (reflectance) *reflectance = hitBox >= 0 ? refl_[hitBox] : profile_.ir.wallReflectance;
    return best;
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

double SensorArray::readRing(const RangeSensorModel& m, bool beam, const Pose& pose, double dir,
                             double maxRange, double minRange, bool ir) {
    const double r = task_.robotRadius;
    const int rays = beam ? m.beamRays : 1;
    const double width = units::degToRad(m.beamWidth);
    const double cutoff = units::degToRad(m.specularCutoff);
    double nearest = kInf;
    for (int k = 0; k < rays; ++k) {
        const double off = rays == 1 ? 0.0 : width * (k / double(rays - 1) - 0.5);
        const double a = dir + off;
        double inc = 0, refl = 1;
        const double t = cast(pose.x, pose.y, std::cos(a), std::sin(a), &inc, &refl);
        if (beam && inc > cutoff) continue;  // specular: the echo misses the transducer
        double d = t - r;
        if (ir) d /= std::sqrt(refl);  // intensity ~ reflectance / d^2
        nearest = std::min(nearest, d);
    }
    if (!(nearest < maxRange)) nearest = maxRange;
    return finish(m, nearest, minRange, maxRange);
}

void SensorArray::read(const Pose& pose, RawSensors& out) {
    if (rayOnly_) {
        // The paper's setting: one ray per bearing serves both rings.
        const double r = task_.robotRadius;
        static const double kc = std::cos(kSpacing), ks = std::sin(kSpacing);
        double c = std::cos(pose.theta), s = std::sin(pose.theta);
        for (int i = 0; i < kRangeSensors; ++i) {
            const double d = cast(pose.x, pose.y, c, s) - r;
            const double nc = c * kc - s * ks;  // rotate by one transducer spacing
            s = s * kc + c * ks;
            c = nc;
            out.sonar[i] = std::clamp(d, kSonarMin, kSonarMax);
            out.ir[i] = std::clamp(d, 0.0, kIrMax);
        }
        return;
    }
    for (int i = 0; i < kRangeSensors; ++i) {
        const double a = pose.theta + i * kSpacing;
        out.sonar[i] = readRing(profile_.sonar, sonarBeam_, pose, a, kSonarMax, kSonarMin, false);
        out.ir[i] = readRing(profile_.ir, irBeam_, pose, a, kIrMax, 0.0, true);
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
