#include "apfm/angles.h"

#include <cmath>

namespace apfm {

double wrapAngle(double angle_rad) {
  if (!std::isfinite(angle_rad)) return angle_rad;
  // Fast path: most angles handed in are already in range or one turn away.
  if (angle_rad > -kPi && angle_rad <= kPi) return angle_rad;
  double a = std::remainder(angle_rad, 2.0 * kPi);  // in [-pi, pi]
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

double wrapAngleDeg(double angle_deg) {
  if (!std::isfinite(angle_deg)) return angle_deg;
  if (angle_deg > -180.0 && angle_deg <= 180.0) return angle_deg;
  double a = std::remainder(angle_deg, 360.0);
  if (a <= -180.0) a += 360.0;
  return a;
}

}  // namespace apfm

namespace apfm {

double tidyDeg(double deg) {
  if (!std::isfinite(deg)) return deg;
  const double snapped = std::round(deg * 1e6) / 1e6;
  return std::abs(snapped - deg) < 1e-9 ? snapped : deg;
}

}  // namespace apfm
