#pragma once

#include <vector>

#include "apfm/kernel.h"
#include "apfm/obstacle.h"

namespace apfm {

/// A_k = (range_max - d_k) / g(1) for every obstacle (spec section 4).
void setAmplitudes(std::vector<Obstacle>& obstacles, const Kernel& kernel, double range_max_m);

/// One obstacle's repulsive field at beam angle `theta_rad`, A_k g(|wrap(theta_k - theta)| /
/// sigma_k), evaluated literally: the reference planner's inner step and the fast planner's
/// fallback where its recurrences do not apply.
double obstacleFieldAt(const Obstacle& o, const Kernel& kernel, double theta_rad);

}  // namespace apfm
