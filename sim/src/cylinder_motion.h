#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "apfm/sim/cylinder.h"
#include "apfm/sim/room.h"

// The motion of a moving cylinder (Room's doc comment says how it moves) and the exact contact of
// the robot's disc with it. Internal to the library. Times are seconds after the instant of the
// room the cylinder belongs to.
namespace apfm::sim::motion {

struct CylinderState {
  Eigen::Vector2d center_m;
  Eigen::Vector2d velocity_mps;
};

/// Where `cylinder` is, and how it moves, `time_s` later: its straight path folded back into the
/// walls (a bounce mirrors the path), so that no error accumulates over time.
CylinderState stateAt(const Cylinder& cylinder, const std::optional<RoomWalls>& walls,
                      double time_s);

/// The robot's disc on a straight drive: centre `from_m` at time `t0_s`, constant velocity
/// `velocity_mps` until `t1_s`.
struct DiscDrive {
  Eigen::Vector2d from_m;
  Eigen::Vector2d velocity_mps;
  double radius_m;
  double t0_s;
  double t1_s;
};

/// The first time in [t0_s, t1_s] at which the disc touches the moving cylinder (the gap between
/// them reaches zero; t0_s when they already overlap), or nothing. Exact: between two bounces the
/// motion of one relative to the other is a straight line, solved as a ray against a circle.
std::optional<double> firstContactS(const Cylinder& cylinder, const std::optional<RoomWalls>& walls,
                                    const DiscDrive& drive);

/// The smallest distance between the disc's centre and the cylinder's boundary during the drive
/// (negative inside it).
double minCenterGapM(const Cylinder& cylinder, const std::optional<RoomWalls>& walls,
                     const DiscDrive& drive);

}  // namespace apfm::sim::motion
