#include "apfm/sim/beam_broad_phase.h"

#include <algorithm>
#include <cmath>

#include "apfm/angles.h"
#include "apfm/sim/segment.h"

namespace apfm::sim {

namespace {

// Far above the rounding of any angle or distance here (1e-16 relative), far below what could
// make a difference to the work saved.
constexpr double kRelativeMargin = 1e-9;
constexpr double kAbsoluteMarginM = 1e-9;

double widened(double length_m) { return length_m * (1.0 + kRelativeMargin) + kAbsoluteMarginM; }

}  // namespace

void BeamBroadPhase::build(const std::vector<std::shared_ptr<const Shape>>& shapes,
                           const Eigen::Vector2d& origin_m, double first_angle_rad,
                           double increment_rad, int beams, double range_max_m) {
  first_angle_rad_ = first_angle_rad;
  increment_rad_ = increment_rad;
  beams_ = std::max(beams, 0);
  intervals_.clear();
  const double reach_m = widened(range_max_m);
  for (std::uint32_t s = 0; s < shapes.size(); ++s) {
    const Shape& shape = *shapes[s];
    // Every hit on a shape is at least its distance away: one wholly out of range can only give
    // readings of no return.
    const double nearest_m = shape.distanceTo(origin_m);
    if (nearest_m > reach_m) continue;
    // Below this no hit on the shape can be, with room for the rounding of either distance.
    const double cutoff_m = (nearest_m - kAbsoluteMarginM) * (1.0 - kRelativeMargin);
    if (!(nearest_m > kAbsoluteMarginM)) {  // on or inside it: any beam may hit it
      intervals_.push_back({s, cutoff_m, 0, beams_ - 1});
      continue;
    }
    if (shape.kind() == ShapeKind::kSegment) {
      // A segment is seen between its two ends (its bounding circle would hold the sensor when
      // it is a wall of the room the robot is in).
      const auto& segment = static_cast<const Segment&>(shape);
      const Eigen::Vector2d a = segment.a() - origin_m, b = segment.b() - origin_m;
      const double angle_a = std::atan2(a.y(), a.x());
      const double span = wrapAngle(std::atan2(b.y(), b.x()) - angle_a);
      addBeams(s, cutoff_m, angle_a + span / 2.0, std::abs(span) / 2.0 + kRelativeMargin);
      continue;
    }
    const BoundingCircle bc = shape.boundingCircle();
    const Eigen::Vector2d f = bc.center_m - origin_m;
    const double d = f.norm();
    const double r = widened(bc.radius_m);
    if (d <= r) {
      intervals_.push_back({s, cutoff_m, 0, beams_ - 1});
      continue;
    }
    addBeams(s, cutoff_m, std::atan2(f.y(), f.x()), std::asin(r / d) + kRelativeMargin);
  }
  // Nearest first, so that a beam stops at the first candidate farther than its nearest hit.
  std::stable_sort(intervals_.begin(), intervals_.end(),
                   [](const Interval& a, const Interval& b) { return a.cutoff_m < b.cutoff_m; });

  // Counting sort of the intervals into one list per beam; shapes stay in increasing order.
  offsets_.assign(static_cast<std::size_t>(beams_) + 1, 0);
  for (const Interval& iv : intervals_) {
    for (int i = iv.first_beam; i <= iv.last_beam; ++i) ++offsets_[static_cast<std::size_t>(i) + 1];
  }
  for (std::size_t i = 1; i < offsets_.size(); ++i) offsets_[i] += offsets_[i - 1];
  shapes_.resize(offsets_.back());
  cutoffs_m_.resize(offsets_.back());
  std::vector<std::uint32_t>& cursor = cursor_;
  cursor.assign(offsets_.begin(), offsets_.end() - 1);
  for (const Interval& iv : intervals_) {
    for (int i = iv.first_beam; i <= iv.last_beam; ++i) {
      const std::uint32_t at = cursor[static_cast<std::size_t>(i)]++;
      shapes_[at] = iv.shape;
      cutoffs_m_[at] = iv.cutoff_m;
    }
  }
}

void BeamBroadPhase::addBeams(std::uint32_t shape, double cutoff_m, double center_rad,
                              double half_width_rad) {
  if (beams_ == 0) return;
  // In beam coordinates (beam i at i), one turn is `period` beams; one beam of margin either side.
  const double step = std::abs(increment_rad_);
  const double period = 2.0 * kPi / step;
  const double half = half_width_rad / step + 1.0;
  if (2.0 * half >= period) {
    intervals_.push_back({shape, cutoff_m, 0, beams_ - 1});
    return;
  }
  double center = std::fmod((center_rad - first_angle_rad_) / increment_rad_, period);
  if (center < 0.0) center += period;
  // The interval in each turn the sweep covers, from the one before the first beam on; the
  // turns' intervals do not overlap (half < period / 2), a beam is listed once.
  int last_added = -1;
  for (double c = center - period; c - half <= beams_ - 1; c += period) {
    const int lo = std::max({0, static_cast<int>(std::ceil(c - half)), last_added + 1});
    const int hi = std::min(beams_ - 1, static_cast<int>(std::floor(c + half)));
    if (lo <= hi) {
      intervals_.push_back({shape, cutoff_m, lo, hi});
      last_added = hi;
    }
  }
}

}  // namespace apfm::sim
