#pragma once

#include <cstddef>
#include <vector>

#include "apfm/obstacle.h"

namespace apfm {

/// What a planner makes of one scan: the obstacles, the three fields at every beam angle, and
/// the safe direction. All vectors of fields have one value per beam of the scan.
struct Solution {
  std::vector<Obstacle> obstacles;
  std::vector<double> angles_rad;  ///< beam angles as the scan gives them (not wrapped)
  std::vector<double> repulsive;
  std::vector<double> attractive;
  std::vector<double> total;
  std::size_t safe_index = 0;   ///< beam with the smallest total (spec section 5)
  double safe_angle_rad = 0.0;  ///< that beam's angle, wrapped into (-pi, pi], robot frame
};

}  // namespace apfm
