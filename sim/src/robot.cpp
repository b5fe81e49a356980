#include "apfm/sim/robot.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "apfm/angles.h"
#include "cylinder_motion.h"
#include "geometry.h"

namespace apfm::sim {

namespace {

/// The disc running from `from` to `to` at constant speed during `duration_s` from
/// `start_time_s` (standing at `from` for an instant when the duration is 0).
motion::DiscDrive discDrive(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double radius_m,
                            double start_time_s, double duration_s) {
  const bool timed = duration_s > 0.0;
  const Eigen::Vector2d velocity =
      timed ? Eigen::Vector2d((to - from) / duration_s) : Eigen::Vector2d::Zero();
  return {from, velocity, radius_m, start_time_s, start_time_s + (timed ? duration_s : 0.0)};
}

}  // namespace

Robot::Robot(double diameter_m, const Pose2D& pose_world)
    : Robot(Footprint(RobotModel{}, diameter_m), pose_world) {}

Robot::Robot(Footprint footprint, const Pose2D& pose_world)
    : footprint_(std::move(footprint)), pose_(pose_world) {}

Robot::Move Robot::drive(const Room& room, double distance_m) {
  const Eigen::Vector2d from = position();
  const Eigen::Vector2d dir(std::cos(pose_.yaw_rad), std::sin(pose_.yaw_rad));
  Move move{distance_m, false};
  for (const auto& shape : room.shapes()) {
    if (!footprint_.isDisc()) {
      // Broad phase: a shape beyond the circle that holds the whole drive cannot be touched.
      const BoundingCircle bc = shape->boundingCircle();
      if (geometry::pointSegmentDistance(bc.center_m, from, from + distance_m * dir) >
          bc.radius_m + footprint_.boundingRadiusM()) {
        continue;
      }
    }
    const auto t = footprint_.driveContact(*shape, pose_, dir);
    if (t && *t <= move.driven_m) move = Move{*t, true};
  }
  const Eigen::Vector2d to = from + move.driven_m * dir;
  pose_.x_m = to.x();
  pose_.y_m = to.y();
  return move;
}

Robot::Move Robot::drive(const Room& room, double distance_m, double start_time_s,
                         double duration_s) {
  if (!room.hasMovingObstacles()) return drive(room, distance_m);
  const Eigen::Vector2d from = position();
  const Eigen::Vector2d dir(std::cos(pose_.yaw_rad), std::sin(pose_.yaw_rad));
  Move move{distance_m, false, duration_s};
  for (const auto& shape : room.staticShapes()) {
    const auto t = footprint_.driveContact(*shape, pose_, dir);
    if (t && *t <= move.driven_m) move = Move{*t, true, 0.0};
  }
  // The standing shapes stop the robot at a distance, hence at a time; a moving one may come
  // earlier.
  if (move.touched) {
    move.elapsed_s = distance_m > 0.0 ? duration_s * (move.driven_m / distance_m) : 0.0;
  }
  const motion::DiscDrive disc =
      discDrive(from, from + distance_m * dir, radiusM(), start_time_s, duration_s);
  for (const auto& cylinder : room.movingCylinders()) {
    const auto t = motion::firstContactS(*cylinder, room.walls(), disc);
    if (!t) continue;
    const double elapsed = *t - start_time_s;
    if (elapsed <= move.elapsed_s) {
      const double driven = duration_s > 0.0 ? distance_m * (elapsed / duration_s) : 0.0;
      move = Move{std::min(driven, move.driven_m), true, elapsed};
    }
  }
  const Eigen::Vector2d to = from + move.driven_m * dir;
  pose_.x_m = to.x();
  pose_.y_m = to.y();
  return move;
}

Robot::Turn Robot::turn(const Room& room, double angle_rad) {
  Turn turn{angle_rad, false};
  if (!footprint_.isDisc()) {
    for (const auto& shape : room.staticShapes()) {
      const auto phi = footprint_.turnContact(*shape, pose_, angle_rad);
      if (phi && *phi <= std::abs(turn.turned_rad))
        turn = Turn{std::copysign(*phi, angle_rad), true};
    }
  }
  pose_.yaw_rad = wrapAngle(pose_.yaw_rad + turn.turned_rad);
  return turn;
}

double Robot::clearanceM(const Room& room) const { return footprint_.clearanceM(room, pose_); }

double Robot::sweptClearanceM(const Room& room, const Eigen::Vector2d& a,
                              const Eigen::Vector2d& b) const {
  double best = std::numeric_limits<double>::infinity();
  if (footprint_.isDisc()) {
    for (const auto& shape : room.shapes()) best = std::min(best, shape->distanceToSegment(a, b));
    return best - footprint_.discRadiusM();
  }
  const Pose2D from{a.x(), a.y(), pose_.yaw_rad};
  for (const auto& shape : room.shapes()) {
    const BoundingCircle bc = shape->boundingCircle();
    if (geometry::pointSegmentDistance(bc.center_m, a, b) - bc.radius_m -
            footprint_.boundingRadiusM() >=
        best) {
      continue;
    }
    best = std::min(best, footprint_.sweptGapM(*shape, from, b));
  }
  return best;
}

double Robot::sweptClearanceM(const Room& room, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                              double start_time_s, double duration_s) const {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& shape : room.staticShapes())
    best = std::min(best, shape->distanceToSegment(a, b));
  const double radius = footprint_.discRadiusM();
  const motion::DiscDrive disc = discDrive(a, b, radius, start_time_s, duration_s);
  for (const auto& cylinder : room.movingCylinders())
    best = std::min(best, motion::minCenterGapM(*cylinder, room.walls(), disc));
  return best - radius;
}

}  // namespace apfm::sim
