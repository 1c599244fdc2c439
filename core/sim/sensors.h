#pragma once
/// Range and contact sensors of the Nomad 200 (spec §2) and the virtual sensors (spec §3).
/// Geometry is analytic (rays against the room's axis-aligned boxes and walls), in inches.

#include <array>
#include <cstdint>
#include <vector>

#include "core/rules/attributes.h"
#include "core/sim/layout.h"
#include "core/sim/profile.h"

namespace samuel::core {

class Rng;

inline constexpr int kRangeSensors = 16;     ///< sonar and IR transducers per ring
inline constexpr int kTactileSegments = 20;  ///< 18-degree contact segments
inline constexpr double kSonarMin = 6.0;
inline constexpr double kSonarMax = 240.0;
inline constexpr double kIrMax = 24.0;

/// A robot pose: position in inches, heading in radians (counter-clockwise from east).
struct Pose {
    double x = 0;
    double y = 0;
    double theta = 0;
    bool operator==(const Pose&) const = default;
};

/// The 52 raw readings of one decision.
struct RawSensors {
    std::array<double, kRangeSensors> sonar{};  ///< in, 6..240
    std::array<double, kRangeSensors> ir{};     ///< in, 0..24
    std::uint32_t tactile = 0;                  ///< bit k = segment k (k*18 deg from heading)
    bool operator==(const RawSensors&) const = default;
};

/// Casts the sensor rings of one room. Built once per episode; not shared between threads.
class SensorArray {
public:
    SensorArray(const Task& task, const Layout& layout, const Profile& profile, Rng* noise);

    /// Reads both rings at pose (tactile is left untouched).
    void read(const Pose& pose, RawSensors& out);

    /// Distance (in) from (x, y) along direction (dx, dy) to the first surface; also the
    /// cosine of the incidence angle and the reflectance of what was hit.
    double cast(double x, double y, double dx, double dy, double* cosIncidence = nullptr,
                double* reflectance = nullptr) const;

private:
    // A ring's beam: the rays' offsets from the transducer's axis as rotations, and the
    // cosine of the specular cutoff; fixed by the profile, so computed once.
    struct Beam {
        std::vector<double> cos, sin;
        double cosCutoff = -1;
        bool beam = false;
    };
    // Boxes as bit sets (bit b = box b), when there are at most 64: for each transducer of a
    // ring, the boxes whose directions overlap its cone and whose nearest point lies within
    // the ring's reach. Any other box reads at least the ring's maximum or is missed by every
    // ray of the cone, so leaving it out changes no reading.
    using BoxSet = std::uint64_t;
    static Beam makeBeam(const RangeSensorModel& m);
    double readRing(const RangeSensorModel& m, const Beam& beam, BoxSet boxes, bool seen,
                    const Pose& pose, double c, double s, double maxRange, double minRange,
                    bool ir);
    void placeBoxes(const Pose& pose);
    using Axes = std::array<double, kRangeSensors>;
    void placeSets(const Pose& pose, const Axes& axisC, const Axes& axisS);
    double wallExit(double x, double y, double dx, double dy, bool& hitX) const;
    double range(const Pose& pose, double dx, double dy) const;
    double castSome(BoxSet boxes, const Pose& pose, double dx, double dy, double* cosIncidence,
                    double* sqrtReflectance) const;
    double finish(const RangeSensorModel& m, double reading, double minRange, double maxRange);

    const Task& task_;
    const Profile& profile_;
    Rng* noise_;
    std::vector<double> x0_, y0_, x1_, y1_, refl_;
    std::vector<double> sqrtRefl_;               // of refl_: what the IR reading divides by
    double sqrtWall_ = 1;                        // of the walls' reflectance
    std::vector<double> rx0_, ry0_, rx1_, ry1_;  // the boxes less the pose of this read
    bool rayOnly_;
    Beam sonar_, ir_;
    double sonarReach_ = 0, irReach_ = 0;  // in from the centre: beyond, a ring reads its maximum
    double coneCos_ = 1, coneSin_ = 0;     // of half the widest cone plus a margin for rounding
    bool setsFit_ = false;                 // at most 64 boxes: the bit sets below serve
    std::array<BoxSet, kRangeSensors> sonarSet_{}, irSet_{};
    double wallGap_ = 0;  // in, centre to the nearest wall (this read): no wall exit is nearer
    bool sonarWall_ = true, irWall_ = true;  // a wall lies within the ring's reach (this read)
};

/// The virtual sensors of spec §3 from raw readings and the odometry pose.
SensorState virtualSensors(const RawSensors& raw, const Pose& odometry, const Task& task, int step,
                           double speed);

/// Index of the tactile segment hit by a contact at `bearing` (rad, relative to heading).
int tactileSegment(double bearing);

}  // namespace samuel::core
