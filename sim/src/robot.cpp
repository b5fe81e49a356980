#include "apfm/sim/robot.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace apfm::sim {

Robot::Robot(double diameter_m, const Pose2D& pose_world)
    : radius_(diameter_m / 2.0), pose_(pose_world) {}

Robot::Move Robot::drive(const Room& room, double distance_m) {
  const Eigen::Vector2d from = position();
  const Eigen::Vector2d dir(std::cos(pose_.yaw_rad), std::sin(pose_.yaw_rad));
  Move move{distance_m, false};
  for (const auto& shape : room.shapes()) {
    const auto t = shape->discContact(from, dir, radius_);
    if (t && *t <= move.driven_m) move = Move{*t, true};
  }
  const Eigen::Vector2d to = from + move.driven_m * dir;
  pose_.x_m = to.x();
  pose_.y_m = to.y();
  return move;
}

double Robot::clearanceM(const Room& room) const { return room.clearance(position()) - radius_; }

double Robot::sweptClearanceM(const Room& room, const Eigen::Vector2d& a,
                              const Eigen::Vector2d& b) const {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& shape : room.shapes()) best = std::min(best, shape->distanceToSegment(a, b));
  return best - radius_;
}

}  // namespace apfm::sim
