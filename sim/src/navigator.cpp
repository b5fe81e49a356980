#include "apfm/sim/navigator.h"

#include <algorithm>
#include <cmath>

#include "apfm/angles.h"
#include "apfm/forces_file.h"

namespace apfm::sim {

namespace {

constexpr std::size_t kStuckWindow = 20;  // iterations
constexpr double kStuckProgressM = 0.05;  // less progress than this over the window is stuck

}  // namespace

Navigator::Navigator(Room room, const Parameters& params)
    : room_(std::move(room)),
      params_(params),
      planner_(makePlanner(params)),
      lidar_(params),
      robot_(params.robot_width, room_.start()) {
  path_.push_back(robot_.position());
  min_clearance_m_ = std::max(0.0, robot_.clearanceM(room_));
}

double Navigator::goalHeadingRad() const {
  if (!room_.goal()) return room_.start().yaw_rad;
  const Eigen::Vector2d to_goal = *room_.goal() - robot_.position();
  return std::atan2(to_goal.y(), to_goal.x());
}

bool Navigator::goalReached(const Scan& scan) const {
  if (room_.goal()) return (*room_.goal() - robot_.position()).norm() <= params_.goal_tolerance;
  // The goal direction in the robot frame is 0: the beam nearest it, lowest index on a tie.
  std::size_t nearest = 0;
  double best = kPi * 2.0;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const double off = std::abs(wrapAngle(scan.angleRad(i)));
    if (off < best) {
      best = off;
      nearest = i;
    }
  }
  const double range_max = scan.range_max_m.value_or(params_.range_max);
  const double reading = cleanRanges({scan.ranges_m[nearest]}, range_max).front();
  return reading < params_.threshold;
}

double Navigator::progressCoordinate() const {
  const Eigen::Vector2d p = robot_.position();
  if (room_.goal()) return -(*room_.goal() - p).norm();
  const double yaw = room_.start().yaw_rad;
  return (p - path_.front()).dot(Eigen::Vector2d(std::cos(yaw), std::sin(yaw)));
}

bool Navigator::step() {
  if (finished()) return false;
  const std::size_t k = frame_count_;
  const double heading = goalHeadingRad();
  robot_.setYaw(heading);

  const double time_s = static_cast<double>(k) * params_.step_time;
  // The LiDAR sees the moving obstacles where they are at the scan's time.
  const Scan scan = room_.hasMovingObstacles() ? lidar_.scan(room_.at(time_s), robot_.pose())
                                               : lidar_.scan(room_, robot_.pose());
  const Solution solution = planner_->solve(scan);
  Frame frame = frameFromSolution(scan, solution);
  frame.time_s = time_s;
  frame.pose_world = robot_.pose();
  if (!keep_all_frames_) frames_.clear();
  frames_.push_back(std::move(frame));
  ++frame_count_;
  progress_.push_back(progressCoordinate());

  if (goalReached(scan)) {
    status_ = NavigationStatus::kReached;
  } else if (k >= kStuckWindow && progress_[k] - progress_[k - kStuckWindow] < kStuckProgressM) {
    status_ = NavigationStatus::kStuck;
  } else if (frame_count_ >= static_cast<std::size_t>(params_.max_steps)) {
    status_ = NavigationStatus::kMaxSteps;
  }
  if (finished()) return false;

  const Eigen::Vector2d from = robot_.position();
  robot_.setYaw(wrapAngle(heading + solution.safe_angle_rad));
  const Robot::Move move =
      robot_.drive(room_, params_.speed * params_.step_time, time_s, params_.step_time);
  path_.push_back(robot_.position());
  path_length_m_ += move.driven_m;
  const double swept =
      room_.hasMovingObstacles()
          ? robot_.sweptClearanceM(room_, from, path_.back(), time_s, move.elapsed_s)
          : robot_.sweptClearanceM(room_, from, path_.back());
  min_clearance_m_ = std::min(min_clearance_m_, std::max(0.0, swept));
  if (move.touched) {
    status_ = NavigationStatus::kCollision;
    return false;
  }
  robot_.setYaw(heading);
  return true;
}

NavigationStatus Navigator::run() {
  while (step()) {
  }
  return status_;
}

}  // namespace apfm::sim
