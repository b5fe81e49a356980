#include "apfm/sim/navigator.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "apfm/angles.h"
#include "apfm/error.h"
#include "apfm/forces_file.h"
#include "apfm/method_registry.h"

namespace apfm::sim {

namespace {

constexpr std::size_t kStuckWindow = 20;  // iterations
constexpr double kStuckProgressM = 0.05;  // less progress than this over the window is stuck

}  // namespace

Navigator::Navigator(Room room, const Parameters& params)
    : Navigator(std::move(room), params, std::unique_ptr<ExternalPlanner>()) {}

Navigator::Navigator(Room room, const Parameters& params, std::unique_ptr<ExternalPlanner> planner)
    : room_(std::move(room)),
      params_(params),
      method_(planner ? (params.validate(), makeExternalMethod(std::move(planner)))
                      : makeMethodPlanner(params)),
      lidar_(params),
      robot_(Footprint(params.robot, params.robot_width), room_.start()) {
  if (!robot_.footprint().isDisc() && room_.hasMovingObstacles()) {
    throw Error("robot '" + params_.robot.name +
                "': a polygon footprint among moving obstacles is not supported (only a disc "
                "meets moving cylinders); use a disc robot such as turtlebot3_burger");
  }
  path_.push_back(robot_.position());
  min_clearance_m_ = std::max(0.0, robot_.clearanceM(room_));
}

double Navigator::goalHeadingRad() const {
  if (!room_.goal()) return room_.start().yaw_rad;
  const Eigen::Vector2d to_goal = *room_.goal() - robot_.position();
  return std::atan2(to_goal.y(), to_goal.x());
}

Pose2D Navigator::lidarPose() const {
  Pose2D p = robot_.pose();
  const double mx = params_.robot.lidar_x_m, my = params_.robot.lidar_y_m;
  if (mx == 0.0 && my == 0.0) return p;
  const double c = std::cos(p.yaw_rad), s = std::sin(p.yaw_rad);
  p.x_m += c * mx - s * my;
  p.y_m += s * mx + c * my;
  return p;
}

double Navigator::turnTo(double yaw_rad, double start_s) {
  const double angle = wrapAngle(yaw_rad - robot_.pose().yaw_rad);
  const bool timed = params_.turn_time == "max_rate";
  const double rate = params_.robot.max_turn_rate_rad_s;
  const Robot::Turn turn = robot_.turn(room_, angle);
  double took = timed ? std::abs(turn.turned_rad) / rate : 0.0;
  if (turn.touched) {
    status_ = NavigationStatus::kCollision;
    time_s_ = start_s + took;
    return took;
  }
  robot_.setYaw(yaw_rad);  // exactly the heading asked for, as before turns were simulated
  if (timed && room_.hasMovingObstacles() && took > 0.0) {
    // A disc turning in place stands still for the moving cylinders.
    const Robot::Move stand = robot_.drive(room_, 0.0, start_s, took);
    if (stand.touched) {
      status_ = NavigationStatus::kCollision;
      time_s_ = start_s + stand.elapsed_s;
      return stand.elapsed_s;
    }
  }
  return took;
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
  // The paper's loop faces the goal before each scan; a method with a heading of its own (DWA,
  // an exec planner) scans where it stands.
  if (method_->facesGoal()) robot_.setYaw(heading);

  const bool timed = params_.turn_time == "max_rate";
  // Instant turns keep the paper's times exactly: k steps, not a sum of k step times.
  const double time_s = timed ? next_scan_s_ : static_cast<double>(k) * params_.step_time;
  time_s_ = time_s;
  // The LiDAR sees the moving obstacles where they are at the scan's time.
  const Scan scan = room_.hasMovingObstacles() ? lidar_.scan(room_.at(time_s), lidarPose())
                                               : lidar_.scan(room_, lidarPose());
  PlannerRequest request;
  request.step = k;
  request.time_s = time_s;
  request.pose_world = robot_.pose();
  request.goal_world = room_.goal();
  request.goal_rad = wrapAngle(heading - robot_.pose().yaw_rad);
  request.scan = &scan;
  request.params = &params_;
  request.v_mps = v_mps_;
  request.w_rad_s = w_rad_s_;
  command_.debug.clear();
  command_.has_fields = false;
  try {
    const auto t0 = std::chrono::steady_clock::now();
    method_->plan(request, command_);
    const double us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    plan_total_us_ += us;
    plan_max_us_ = std::max(plan_max_us_, us);
    ++plan_steps_;
  } catch (const PlannerError& e) {
    status_ = NavigationStatus::kPlannerError;
    planner_error_ = "step " + std::to_string(k) + ": " + e.what();
    method_.reset();  // ends an exec planner's process now
    return false;
  }
  PlannerCommand& command = command_;
  // Within the robot's limits; the applied values are the ones recorded.
  clampToRobot(command, params_);
  Frame frame = frameFromCommand(scan, command);
  frame.time_s = time_s;
  frame.pose_world = robot_.pose();
  if (!keep_all_frames_) frames_.clear();
  frames_.push_back(std::move(frame));
  ++frame_count_;
  progress_.push_back(progressCoordinate());

  if (goalReached(scan)) {
    status_ = room_.goal() ? NavigationStatus::kReached : NavigationStatus::kReachedWallAhead;
  } else if (params_.time_limit > 0.0 && time_s >= params_.time_limit) {
    status_ = NavigationStatus::kTimeout;
  } else if (params_.end_when_stuck && k >= kStuckWindow &&
             progress_[k] - progress_[k - kStuckWindow] < kStuckProgressM) {
    status_ = NavigationStatus::kStuck;
  } else if (frame_count_ >= static_cast<std::size_t>(params_.max_steps)) {
    status_ = NavigationStatus::kMaxSteps;
  }
  if (finished()) return false;

  if (command.velocity) {
    driveArc(command.v_mps, command.w_rad_s, time_s);
    if (finished()) return false;
    next_scan_s_ = time_s + params_.step_time;
    return true;
  }
  v_mps_ = params_.speed;
  w_rad_s_ = 0.0;
  const Eigen::Vector2d from = robot_.position();
  const double turn_s = turnTo(wrapAngle(robot_.pose().yaw_rad + command.safe_angle_rad), time_s);
  if (finished()) {
    path_.push_back(robot_.position());
    return false;
  }
  const double drive_start_s = time_s + turn_s;
  const Robot::Move move =
      robot_.drive(room_, params_.speed * params_.step_time, drive_start_s, params_.step_time);
  path_.push_back(robot_.position());
  path_length_m_ += move.driven_m;
  const double swept =
      room_.hasMovingObstacles()
          ? robot_.sweptClearanceM(room_, from, path_.back(), drive_start_s, move.elapsed_s)
          : robot_.sweptClearanceM(room_, from, path_.back());
  min_clearance_m_ = std::min(min_clearance_m_, std::max(0.0, swept));
  if (move.touched) {
    status_ = NavigationStatus::kCollision;
    // A drive among standing shapes only says how far it went: at constant speed, that is when.
    const double elapsed = room_.hasMovingObstacles() || params_.speed <= 0.0
                               ? move.elapsed_s
                               : move.driven_m / params_.speed;
    time_s_ = drive_start_s + elapsed;
    return false;
  }
  const double back_start_s = drive_start_s + params_.step_time;
  // Back to the goal heading as the next scan will face it (for the paper's run, the start's).
  const double back_s = turnTo(goalHeadingRad(), back_start_s);
  if (finished()) return false;
  next_scan_s_ = back_start_s + back_s;
  return true;
}

void Navigator::driveArc(double v_mps, double w_rad_s, double start_s) {
  v_mps_ = v_mps;
  w_rad_s_ = w_rad_s;
  const double total_turn = w_rad_s * params_.step_time;
  // Sub-steps of at most 0.1 rad of turn: the chords stay within 1/800 of their length of the arc.
  const int parts = std::max(1, static_cast<int>(std::ceil(std::abs(total_turn) / 0.1)));
  const double dt = params_.step_time / parts, dturn = total_turn / parts;
  // The chord of one sub-arc: 2 (v / w) sin(w dt / 2), v dt when straight.
  const double chord =
      std::abs(dturn) < 1e-12 ? v_mps * dt : 2.0 * (v_mps / w_rad_s) * std::sin(0.5 * dturn);
  for (int i = 0; i < parts; ++i) {
    const double t0 = start_s + i * dt;
    const double yaw0 = robot_.pose().yaw_rad;
    if (dturn != 0.0) {
      const Robot::Turn half = robot_.turn(room_, 0.5 * dturn);
      if (half.touched) {
        status_ = NavigationStatus::kCollision;
        time_s_ = t0;
        path_.push_back(robot_.position());
        return;
      }
      robot_.setYaw(wrapAngle(yaw0 + 0.5 * dturn));
    }
    const Eigen::Vector2d from = robot_.position();
    const Robot::Move move = robot_.drive(room_, chord, t0, dt);
    path_.push_back(robot_.position());
    path_length_m_ += std::abs(move.driven_m);
    const double swept = room_.hasMovingObstacles()
                             ? robot_.sweptClearanceM(room_, from, path_.back(), t0, move.elapsed_s)
                             : robot_.sweptClearanceM(room_, from, path_.back());
    min_clearance_m_ = std::min(min_clearance_m_, std::max(0.0, swept));
    if (move.touched) {
      status_ = NavigationStatus::kCollision;
      time_s_ = t0 + (std::abs(chord) > 0.0 ? dt * std::abs(move.driven_m / chord) : 0.0);
      return;
    }
    if (dturn != 0.0) {
      const Robot::Turn half = robot_.turn(room_, 0.5 * dturn);
      if (half.touched) {
        status_ = NavigationStatus::kCollision;
        time_s_ = t0 + dt;
        return;
      }
      robot_.setYaw(wrapAngle(yaw0 + dturn));
    }
  }
}

NavigationStatus Navigator::run() {
  while (step()) {
  }
  return status_;
}

}  // namespace apfm::sim
