#include "cylinder_motion.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry.h"

namespace apfm::sim::motion {
namespace {

/// The free range of the centre along one axis: [lo, hi], or nothing without walls.
struct Range {
  double lo;
  double hi;
};

std::optional<Range> axisRange(const Cylinder& cylinder, const std::optional<RoomWalls>& walls,
                               int axis) {
  if (!walls) return std::nullopt;
  const double half = (axis == 0 ? walls->width_m : walls->height_m) / 2.0;
  return Range{-half + cylinder.radiusM(), half - cylinder.radiusM()};
}

/// Position and velocity along one axis: the unfolded path p0 + v t, folded into [lo, hi] with
/// period 2 (hi - lo), its falling half mirrored.
std::pair<double, double> foldAxis(double p0, double v, const std::optional<Range>& range,
                                   double time_s) {
  if (v == 0.0 || !range) return {p0 + v * time_s, v};
  const double len = range->hi - range->lo;
  if (!(len > 0.0)) return {(range->lo + range->hi) / 2.0, 0.0};  // no room to move
  const double period = 2.0 * len;
  double u = std::fmod(p0 - range->lo + v * time_s, period);
  if (u < 0.0) u += period;
  if (u < len) return {range->lo + u, v};
  return {range->lo + (period - u), -v};
}

/// The times strictly inside (t0, t1) at which the cylinder bounces, sorted, with t0 and t1 at
/// the ends: between two neighbours its velocity is constant.
std::vector<double> pieceTimes(const Cylinder& cylinder, const std::optional<RoomWalls>& walls,
                               double t0, double t1) {
  std::vector<double> times = {t0};
  for (int axis = 0; axis < 2; ++axis) {
    const double v = cylinder.velocityMps()[axis];
    const auto range = axisRange(cylinder, walls, axis);
    if (v == 0.0 || !range || !(range->hi > range->lo)) continue;
    const double len = range->hi - range->lo;
    // Bounces where the unfolded coordinate w(t) = p0 - lo + v t crosses a multiple of len.
    const double base = cylinder.center()[axis] - range->lo;
    const double w0 = base + v * t0, w1 = base + v * t1;
    const double k_lo = std::floor(std::min(w0, w1) / len) + 1.0;
    const double k_hi = std::ceil(std::max(w0, w1) / len) - 1.0;
    // A cylinder bouncing more than this within one drive is no obstacle anyone can simulate.
    constexpr double kMaxBounces = 1e5;
    // Counted in integers: past 2^53 `k += 1.0` would not advance k and the loop never end.
    const double count = std::min(k_hi - k_lo + 1.0, kMaxBounces);
    for (long c = 0; c < static_cast<long>(count); ++c) {
      const double t = ((k_lo + static_cast<double>(c)) * len - base) / v;
      if (t > t0 && t < t1) times.push_back(t);
    }
  }
  std::sort(times.begin() + 1, times.end());
  times.push_back(t1);
  return times;
}

/// One piece of the drive in the cylinder's frame: the disc's centre runs from `rel_m` at time
/// `ta` with the relative velocity `w_mps` until `tb`.
struct RelativePiece {
  double ta, tb;
  Eigen::Vector2d rel_m;
  Eigen::Vector2d w_mps;
};

template <typename Visit>
void forEachPiece(const Cylinder& cylinder, const std::optional<RoomWalls>& walls,
                  const DiscDrive& drive, Visit visit) {
  const std::vector<double> times = pieceTimes(cylinder, walls, drive.t0_s, drive.t1_s);
  for (std::size_t i = 0; i + 1 < times.size(); ++i) {
    const double ta = times[i], tb = times[i + 1];
    const CylinderState at_start = stateAt(cylinder, walls, ta);
    // The velocity inside the piece, away from the bounces at its ends.
    const Eigen::Vector2d v = stateAt(cylinder, walls, (ta + tb) / 2.0).velocity_mps;
    const Eigen::Vector2d robot = drive.from_m + drive.velocity_mps * (ta - drive.t0_s);
    if (visit(RelativePiece{ta, tb, robot - at_start.center_m, drive.velocity_mps - v})) return;
  }
}

}  // namespace

CylinderState stateAt(const Cylinder& cylinder, const std::optional<RoomWalls>& walls,
                      double time_s) {
  CylinderState state;
  for (int axis = 0; axis < 2; ++axis) {
    const auto [p, v] = foldAxis(cylinder.center()[axis], cylinder.velocityMps()[axis],
                                 axisRange(cylinder, walls, axis), time_s);
    state.center_m[axis] = p;
    state.velocity_mps[axis] = v;
  }
  return state;
}

std::optional<double> firstContactS(const Cylinder& cylinder, const std::optional<RoomWalls>& walls,
                                    const DiscDrive& drive) {
  const double reach = cylinder.radiusM() + drive.radius_m;
  std::optional<double> contact;
  forEachPiece(cylinder, walls, drive, [&](const RelativePiece& piece) {
    if (piece.rel_m.norm() < reach) {
      contact = piece.ta;
      return true;
    }
    const double speed = piece.w_mps.norm();
    if (!(speed > 0.0)) return false;
    const auto roots =
        geometry::rayCircleRoots(piece.rel_m, piece.w_mps / speed, Eigen::Vector2d::Zero(), reach);
    if (!roots || (*roots)[1] < 0.0) return false;
    const double t = piece.ta + std::max((*roots)[0], 0.0) / speed;
    if (t > piece.tb) return false;
    contact = t;
    return true;
  });
  return contact;
}

double minCenterGapM(const Cylinder& cylinder, const std::optional<RoomWalls>& walls,
                     const DiscDrive& drive) {
  double best = std::numeric_limits<double>::infinity();
  forEachPiece(cylinder, walls, drive, [&](const RelativePiece& piece) {
    const Eigen::Vector2d end = piece.rel_m + piece.w_mps * (piece.tb - piece.ta);
    best =
        std::min(best, geometry::pointSegmentDistance(Eigen::Vector2d::Zero(), piece.rel_m, end));
    return false;
  });
  return best - cylinder.radiusM();
}

}  // namespace apfm::sim::motion
