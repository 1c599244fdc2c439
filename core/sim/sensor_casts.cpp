// Casting rays in the room: the general cast, the paper's single rays, and the beam models'
// casts over the boxes within a ring's reach.
#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "core/sim/sensors.h"
#include "core/sim/units.h"

namespace samuel::core {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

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

// The boxes each transducer of each ring can see from this pose (after placeBoxes); the
// axes are the transducers' directions. A box's directions from the centre are the arc from
// its clockwise-most silhouette corner u to its counter-clockwise-most v (under 180 degrees,
// the centre being outside it); widened by the cone's half width on each side, transducer i
// sees the box when its axis lies within that arc.
void SensorArray::placeSets(const Pose& pose, const Axes& axisC, const Axes& axisS) {
    const double wall =
        std::min({pose.x, pose.y, task_.roomWidth - pose.x, task_.roomHeight - pose.y});
    wallGap_ = wall;
    sonarWall_ = wall <= sonarReach_;
    irWall_ = wall <= irReach_;
    const BoxSet all = setsFit_ ? 0 : ~BoxSet{0};  // more than 64 boxes: every box, always
    sonarSet_.fill(all), irSet_.fill(all);
    if (!setsFit_) return;
    for (std::size_t b = 0; b < rx0_.size(); ++b) {
        const double x0 = rx0_[b], x1 = rx1_[b], y0 = ry0_[b], y1 = ry1_[b];
        const double gx = std::max({x0, 0.0, -x1}), gy = std::max({y0, 0.0, -y1});
        const double gap2 = gx * gx + gy * gy;
        const BoxSet sonarBit = gap2 <= sonarReach_ * sonarReach_ ? BoxSet{1} << b : 0;
        const BoxSet irBit = gap2 <= irReach_ * irReach_ ? BoxSet{1} << b : 0;
        if (!(sonarBit | irBit)) continue;
        const int col = x0 > 0 ? 0 : x1 < 0 ? 2 : 1;  // box east of, around, west of the centre
        const int row = y0 > 0 ? 0 : y1 < 0 ? 2 : 1;  // north of, around, south of
        static constexpr int kCorner[3][3][4] = {
            {{1, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 1, 1}},  // east: NE, E, SE
            {{1, 0, 0, 0}, {0, 0, 0, 0}, {0, 1, 1, 1}},  // around: N, inside, S
            {{1, 1, 0, 0}, {1, 1, 1, 0}, {0, 1, 1, 0}},  // west: NW, W, SW
        };
        const int* k = kCorner[col][row];
        const double ux = k[0] ? x1 : x0, uy = k[1] ? y1 : y0;
        const double vx = k[2] ? x1 : x0, vy = k[3] ? y1 : y0;
        // u turned clockwise and v counter-clockwise by the cone's half width.
        const double wux = ux * coneCos_ + uy * coneSin_, wuy = uy * coneCos_ - ux * coneSin_;
        const double wvx = vx * coneCos_ - vy * coneSin_, wvy = vy * coneCos_ + vx * coneSin_;
        // Inside the box, or a widened arc of 180 degrees or more: every transducer.
        const bool every = (col == 1 && row == 1) || wux * wvy - wuy * wvx <= 0;
        for (int i = 0; i < kRangeSensors; ++i) {
            const double c = axisC[std::size_t(i)], s = axisS[std::size_t(i)];
            if (!every && !(wux * s - wuy * c >= 0 && c * wvy - s * wvx >= 0)) continue;
            sonarSet_[std::size_t(i)] |= sonarBit;
            irSet_[std::size_t(i)] |= irBit;
        }
    }
}

// cast() after placeBoxes(pose) over the boxes of a set, in order: the nearest entry, the first
// at a tie, the wall unless a box is strictly nearer. Every box left out reads beyond the
// ring's maximum or is missed (see BoxSet), so the reading is that of the whole room.
double SensorArray::castSome(BoxSet boxes, const Pose& pose, double dx, double dy,
                             double* cosIncidence, double* sqrtReflectance) const {
    if (dx == 0 || dy == 0) {  // slabs of zero width: the general cast
        double refl = 1;
        const double t = cast(pose.x, pose.y, dx, dy, cosIncidence, &refl);
        *sqrtReflectance = std::sqrt(refl);
        return t;
    }
    // The boxes first, from infinity: the nearest entry, the first at a tie. cast() starts
    // from the wall instead; a box beats the wall there exactly when its entry is nearer than
    // the wall, which the wall's exit settles after (or the nearest wall of all, unseen).
    bool hitX = false;
    double best = kInf, entry = kInf;
    int hitBox = -1;
    if (boxes) {
        const double ix = 1.0 / dx, iy = 1.0 / dy;
        auto test = [&](std::size_t i) {  // cast()'s slab test on the placed boxes, op for op
            const double ax = rx0_[i] * ix, bx = rx1_[i] * ix;
            const double ay = ry0_[i] * iy, by = ry1_[i] * iy;
            const double nx = std::min(ax, bx), ny = std::min(ay, by);
            const double tnear = std::max(nx, ny);
            const double tfar = std::min(std::max(ax, bx), std::max(ay, by));
            if (tnear <= tfar && tfar >= 0 && tnear < best) {
                best = std::max(tnear, 0.0);
                entry = tnear;
                hitX = nx >= ny;
                hitBox = static_cast<int>(i);
            }
        };
        if (setsFit_)
            for (BoxSet left = boxes; left; left &= left - 1)
                test(static_cast<std::size_t>(std::countr_zero(left)));
        else
            for (std::size_t i = 0; i < rx0_.size(); ++i) test(i);
    }
    if (hitBox < 0 || !(entry < wallGap_)) {
        bool wallX = false;
        const double wall = wallExit(pose.x, pose.y, dx, dy, wallX);
        if (!(hitBox >= 0 && entry < wall)) best = wall, hitX = wallX, hitBox = -1;
    }
    *cosIncidence = std::min(1.0, std::fabs(hitX ? dx : dy));
    *sqrtReflectance = hitBox >= 0 ? sqrtRefl_[static_cast<std::size_t>(hitBox)] : sqrtWall_;
    return best;
}

}  // namespace samuel::core
