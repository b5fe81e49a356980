#pragma once

#include <vector>

#include "apfm/angles.h"
#include "apfm/scan.h"

namespace apfm::test {

/// A scan of `n` beams from `min_deg` in steps of `inc_deg`, every reading `fill_m`.
inline Scan makeScan(std::size_t n = 360, double min_deg = -179.0, double inc_deg = 1.0,
                     double fill_m = 6.0) {
  Scan s;
  s.angle_min_rad = degToRad(min_deg);
  s.increment_rad = degToRad(inc_deg);
  s.ranges_m.assign(n, fill_m);
  return s;
}

/// Index of the beam of the paper's scan (-179..180, 1 deg) that points at `deg`.
inline std::size_t paperBeam(int deg) { return static_cast<std::size_t>(deg + 179); }

}  // namespace apfm::test
