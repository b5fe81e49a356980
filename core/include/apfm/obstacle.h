#pragma once

#include <cstddef>

namespace apfm {

/// A maximal run of blocked beams, as the spec's sections 2-4 describe it.
struct Obstacle {
  std::size_t first_beam = 0;  ///< index of the run's first beam (a wrapped run starts near N)
  std::size_t count = 0;       ///< number of beams in the run
  double center_rad = 0.0;     ///< theta_k, wrapped into (-pi, pi], robot frame
  double width_rad = 0.0;      ///< phi_k = count * |increment|
  double distance_m = 0.0;     ///< d_k, mean of the cleaned readings of the run
  double sigma_rad = 0.0;      ///< sigma_k, half of the enlarged angle
  double amplitude = 0.0;      ///< A_k = (range_max - d_k) / g(1) for the kernel used
};

}  // namespace apfm
