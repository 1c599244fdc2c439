#pragma once
/// The one place where the paper's units (inches, degrees) meet the simulator's (metres,
/// radians). Rules, CLI, editor and charts speak inches and degrees; Box2D speaks metres.

namespace samuel::core::units {

inline constexpr double kMetresPerInch = 0.0254;
inline constexpr double kPi = 3.14159265358979323846;

/// Inches to metres.
constexpr double inToM(double in) {
    return in * kMetresPerInch;
}
/// Metres to inches.
constexpr double mToIn(double m) {
    return m / kMetresPerInch;
}
/// Degrees to radians.
constexpr double degToRad(double deg) {
    return deg * (kPi / 180.0);
}
/// Radians to degrees.
constexpr double radToDeg(double rad) {
    return rad * (180.0 / kPi);
}

/// Wraps an angle in degrees into (-180, 180].
inline double wrapDeg(double deg) {
    while (deg > 180.0) deg -= 360.0;
    while (deg <= -180.0) deg += 360.0;
    return deg;
}
/// Wraps an angle in radians into (-pi, pi].
inline double wrapRad(double rad) {
    while (rad > kPi) rad -= 2.0 * kPi;
    while (rad <= -kPi) rad += 2.0 * kPi;
    return rad;
}

}  // namespace samuel::core::units
