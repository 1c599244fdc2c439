// The sonar, infrared and tactile rings: ray and beam models, noise, dropout.
#include "core/sim/sensors.h"

#include <algorithm>
#include <cmath>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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
    sonar_ = makeBeam(profile.sonar);
    ir_ = makeBeam(profile.ir);
    rayOnly_ = !sonar_.beam && !ir_.beam && profile.deterministic();
}

// Walls: the ray starts inside the room and leaves through the nearest wall; hitX says
// whether that wall's normal is along x. The one wall test of every cast.
double SensorArray::wallExit(double x, double y, double dx, double dy, bool& hitX) const {
    const double tx = dx > 0 ? (task_.roomWidth - x) / dx : dx < 0 ? -x / dx : kInf;
    const double ty = dy > 0 ? (task_.roomHeight - y) / dy : dy < 0 ? -y / dy : kInf;
    hitX = tx <= ty;
    return std::max(0.0, std::min(tx, ty));
}

double SensorArray::cast(double x, double y, double dx, double dy, double* cosIncidence,
                         double* reflectance) const {
    bool hitX = false;  // normal along x
    double best = wallExit(x, y, dx, dy, hitX);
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
    if (cosIncidence) *cosIncidence = std::min(1.0, std::fabs(hitX ? dx : dy));
    if (reflectance) *reflectance = hitBox >= 0 ? refl_[hitBox] : profile_.ir.wallReflectance;
    return best;
}

// The casts of one read share its pose: the boxes relative to it are computed once. The
// arithmetic is cast()'s own, operation for operation, so the readings are the same.
void SensorArray::placeBoxes(const Pose& pose) {
    for (std::size_t i = 0; i < x0_.size(); ++i) {
        rx0_[i] = x0_[i] - pose.x, rx1_[i] = x1_[i] - pose.x;
        ry0_[i] = y0_[i] - pose.y, ry1_[i] = y1_[i] - pose.y;
    }
}

// cast() without incidence or reflectance, after placeBoxes(pose): the nearest hit is a
// minimum, so the slab test needs no branches (and the compiler may vectorise it).
double SensorArray::range(const Pose& pose, double dx, double dy) const {
    if (dx == 0 || dy == 0) return cast(pose.x, pose.y, dx, dy);  // slabs of zero width
    bool hitX = false;
    double best = wallExit(pose.x, pose.y, dx, dy, hitX);
    const double ix = 1.0 / dx, iy = 1.0 / dy;
    std::size_t i = 0;
#if defined(__SSE2__)
    // Two boxes at a time. _mm_min_pd(b, a) is std::min(a, b) and _mm_max_pd(b, a) is
    // std::max(a, b), lane for lane, so every value is the scalar loop's.
    const __m128d vix = _mm_set1_pd(ix), viy = _mm_set1_pd(iy);
    const __m128d zero = _mm_setzero_pd(), inf = _mm_set1_pd(kInf);
    __m128d nearest = inf;
    for (; i + 2 <= rx0_.size(); i += 2) {
        const __m128d ax = _mm_mul_pd(_mm_loadu_pd(&rx0_[i]), vix);
        const __m128d bx = _mm_mul_pd(_mm_loadu_pd(&rx1_[i]), vix);
        const __m128d ay = _mm_mul_pd(_mm_loadu_pd(&ry0_[i]), viy);
        const __m128d by = _mm_mul_pd(_mm_loadu_pd(&ry1_[i]), viy);
        const __m128d tnear = _mm_max_pd(_mm_min_pd(by, ay), _mm_min_pd(bx, ax));
        const __m128d tfar = _mm_min_pd(_mm_max_pd(by, ay), _mm_max_pd(bx, ax));
        const __m128d hit = _mm_and_pd(_mm_cmple_pd(tnear, tfar), _mm_cmpge_pd(tfar, zero));
        const __m128d t = _mm_max_pd(zero, tnear);
        nearest = _mm_min_pd(_mm_or_pd(_mm_and_pd(hit, t), _mm_andnot_pd(hit, inf)), nearest);
    }
    alignas(16) double lanes[2];
    _mm_store_pd(lanes, nearest);
    best = std::min({best, lanes[0], lanes[1]});
#endif
    for (; i < rx0_.size(); ++i) {
        const double ax = rx0_[i] * ix, bx = rx1_[i] * ix;
        const double ay = ry0_[i] * iy, by = ry1_[i] * iy;
        const double tnear = std::max(std::min(ax, bx), std::min(ay, by));
        const double tfar = std::min(std::max(ax, bx), std::max(ay, by));
        best = std::min(best, tnear <= tfar && tfar >= 0 ? std::max(tnear, 0.0) : kInf);
    }
    return best;
}

// cast() after placeBoxes(pose), with what the beam models need of the surface hit.
double SensorArray::castPlaced(const Pose& pose, double dx, double dy, double* cosIncidence,
                               double* reflectance) const {
    if (dx == 0 || dy == 0) return cast(pose.x, pose.y, dx, dy, cosIncidence, reflectance);
    bool hitX = false;
    double best = wallExit(pose.x, pose.y, dx, dy, hitX);
    int hitBox = -1;
    const double ix = 1.0 / dx, iy = 1.0 / dy;
    for (std::size_t i = 0; i < rx0_.size(); ++i) {
        const double ax = rx0_[i] * ix, bx = rx1_[i] * ix;
        const double ay = ry0_[i] * iy, by = ry1_[i] * iy;
        const double nx = std::min(ax, bx), ny = std::min(ay, by);
        const double tnear = std::max(nx, ny);
        const double tfar = std::min(std::max(ax, bx), std::max(ay, by));
        if (tnear <= tfar && tfar >= 0 && tnear < best) {
            best = std::max(tnear, 0.0);
            hitX = nx >= ny;
            hitBox = static_cast<int>(i);
        }
    }
    *cosIncidence = std::min(1.0, std::fabs(hitX ? dx : dy));
    *reflectance = hitBox >= 0 ? refl_[hitBox] : profile_.ir.wallReflectance;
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
double SensorArray::readRing(const RangeSensorModel& m, const Beam& beam, const Pose& pose,
                             double c, double s, double maxRange, double minRange, bool ir) {
    const double r = task_.robotRadius;
    double nearest = kInf;
    for (std::size_t k = 0; k < beam.cos.size(); ++k) {
        // The axis turned by the ray's offset (exactly the axis for a single ray).
        const double dx = c * beam.cos[k] - s * beam.sin[k];
        const double dy = s * beam.cos[k] + c * beam.sin[k];
        double cosInc = 1, refl = 1;
        const double t = castPlaced(pose, dx, dy, &cosInc, &refl);
        if (cosInc < beam.cosCutoff) continue;  // specular: the echo misses the transducer
        double d = t - r;
        if (ir) d /= std::sqrt(refl);  // intensity ~ reflectance / d^2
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
    for (int i = 0; i < kRangeSensors; ++i) {
        const double a = pose.theta + i * kSpacing;
        const double c = std::cos(a), s = std::sin(a);  // one axis for both rings
        out.sonar[i] = readRing(profile_.sonar, sonar_, pose, c, s, kSonarMax, kSonarMin, false);
        out.ir[i] = readRing(profile_.ir, ir_, pose, c, s, kIrMax, 0.0, true);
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
