#pragma once

#include <numbers>

namespace apfm {

inline constexpr double kPi = std::numbers::pi;

constexpr double degToRad(double deg) { return deg * kPi / 180.0; }
constexpr double radToDeg(double rad) { return rad * 180.0 / kPi; }

/// Maps an angle in radians into (-pi, pi]. Every angle difference of the method is wrapped.
double wrapAngle(double angle_rad);

/// Maps an angle in degrees into (-180, 180].
double wrapAngleDeg(double angle_deg);

}  // namespace apfm

namespace apfm {

/// An angle in degrees computed from radians carries float noise (-177.99999999999997);
/// this returns the nearest millionth of a degree when that is within 1e-9 deg, else `deg`.
double tidyDeg(double deg);

}  // namespace apfm
