#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "apfm/sim/shape.h"

namespace apfm::sim {

/// The broad phase of one LiDAR sweep: for each beam, the shapes it may hit. Each shape's
/// angular interval as seen from the sensor (its bounding circle's, a segment's own ends) is
/// turned into the range of beams inside it, widened by a beam on either side and a margin far
/// above rounding; a shape wholly beyond `range_max_m` is left out (its hits would read as no
/// return anyway). So the nearest hit among a beam's candidates is, to the last bit, the nearest
/// hit among all shapes whenever it is within range. Buffers are kept between sweeps.
class BeamBroadPhase {
 public:
  /// Beams i = 0..beams-1 point at `first_angle_rad + i * increment_rad` (world frame) from
  /// `origin_m`; `shapes` must outlive the candidates' use (indices refer to it).
  void build(const std::vector<std::shared_ptr<const Shape>>& shapes,
             const Eigen::Vector2d& origin_m, double first_angle_rad, double increment_rad,
             int beams, double range_max_m);

  /// Beam `i`'s candidates, nearest first: indices into the shapes given to build().
  std::span<const std::uint32_t> candidates(std::size_t i) const {
    return {shapes_.data() + offsets_[i], shapes_.data() + offsets_[i + 1]};
  }
  /// For a candidate list's entry k (the same index into candidates(i) for every beam): no hit
  /// on that shape, nor on any after it in the list, can be nearer than this (m). Once a beam
  /// has a hit nearer than this, the rest of its list can be skipped.
  std::span<const double> cutoffsM(std::size_t i) const {
    return {cutoffs_m_.data() + offsets_[i], cutoffs_m_.data() + offsets_[i + 1]};
  }

 private:
  struct Interval {
    std::uint32_t shape;
    double cutoff_m;
    int first_beam;
    int last_beam;
  };
  void addBeams(std::uint32_t shape, double cutoff_m, double center_rad, double half_width_rad);

  double first_angle_rad_ = 0.0;
  double increment_rad_ = 1.0;
  int beams_ = 0;
  std::vector<Interval> intervals_;
  std::vector<std::uint32_t> offsets_;
  std::vector<std::uint32_t> shapes_;
  std::vector<double> cutoffs_m_;
  std::vector<std::uint32_t> cursor_;
};

}  // namespace apfm::sim
