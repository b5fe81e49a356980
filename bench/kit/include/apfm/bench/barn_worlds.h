#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace apfm::bench {

/// One BARN world as its cylinders' centres (world frame, m) and its reference path length.
struct BarnLayout {
  std::vector<Eigen::Vector2d> cylinders_m;
  double optimal_path_length_m = 0.0;
};

/// A BARN-like layout `variant` of `source`: variant 0 is the source itself; odd variants are
/// mirrored across the corridor's middle (x -> -4.5 - x, which keeps the grid and the start);
/// every variant above 0 also moves about 6 % of the cylinders off the closed outer columns
/// and the first row to free cells of the grid ahead of the start. Deterministic for a seed.
/// The reference length is the source's (a mirror keeps it; the moves change it little), so a
/// score from these is a speed benchmark's, not BARN's.
BarnLayout barnVariant(const BarnLayout& source, int variant, std::uint64_t seed);

/// The text of a Gazebo Classic SDF 1.6 world as BARN's are written: a ground plane, a sun, one
/// `unit_cylinder_K` model per cylinder (radius 0.075 m, height 1 m, static) and a `<state>`
/// with each model's pose and scale and its link's pose.
std::string barnWorldSdf(const BarnLayout& layout);

}  // namespace apfm::bench
