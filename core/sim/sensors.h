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
    static Beam makeBeam(const RangeSensorModel& m);
    double readRing(const RangeSensorModel& m, const Beam& beam, const Pose& pose, double c,
                    double s, double maxRange, double minRange, bool ir);
    void placeBoxes(const Pose& pose);
    double wallExit(double x, double y, double dx, double dy, bool& hitX) const;
    double range(const Pose& pose, double dx, double dy) const;
    double castPlaced(const Pose& pose, double dx, double dy, double* cosIncidence,
                      double* reflectance) const;
    double finish(const RangeSensorModel& m, double reading, double minRange, double maxRange);

    const Task& task_;
    const Profile& profile_;
    Rng* noise_;
    std::vector<double> x0_, y0_, x1_, y1_, refl_;
    std::vector<double> rx0_, ry0_, rx1_, ry1_;  // the boxes less the pose of this read
    bool rayOnly_;
    Beam sonar_, ir_;
};

/// The virtual sensors of spec §3 from raw readings and the odometry pose.
SensorState virtualSensors(const RawSensors& raw, const Pose& odometry, const Task& task, int step,
                           double speed);

/// Index of the tactile segment hit by a contact at `bearing` (rad, relative to heading).
int tactileSegment(double bearing);

}  // namespace samuel::core
