#include "dwa_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "apfm/angles.h"
#include "apfm/method_registry.h"
#include "methods.h"

namespace apfm {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
constexpr double kClearanceReachM = 0.5;  // the obstacle cost looks this far from an arc

double value(const Parameters& p, const char* name) {
  return methodParameterValue(p, *methodParameterByName(name));
}

}  // namespace

DwaPlanner::DwaPlanner(const Parameters& params)
    : step_time_(params.step_time),
      v_top_(std::min(params.speed, params.robot.max_speed_mps)),
      w_top_(params.robot.max_turn_rate_rad_s),
      min_speed_(value(params, "dwa_min_speed")),
      accel_(value(params, "dwa_max_accel")),
      yaw_accel_(value(params, "dwa_max_yaw_accel") * kDegToRad),
      predict_(value(params, "dwa_predict_time")),
      dt_(value(params, "dwa_dt")),
      v_samples_(static_cast<int>(value(params, "dwa_v_samples"))),
      w_samples_(static_cast<int>(value(params, "dwa_w_samples"))),
      goal_gain_(value(params, "dwa_goal_gain")),
      speed_gain_(value(params, "dwa_speed_gain")),
      obstacle_gain_(value(params, "dwa_obstacle_gain")),
      radius_(robotRadiusM(params)),
      footprint_(params.robot.footprint_m),
      padding_(params.robot.padding_m) {
  min_speed_ = std::min(min_speed_, v_top_);
}

DwaPlanner::Window DwaPlanner::window(double v_mps, double w_rad_s) const {
  Window w;
  w.v_min = std::max(min_speed_, v_mps - accel_ * step_time_);
  w.v_max = std::min(v_top_, v_mps + accel_ * step_time_);
  w.w_min = std::max(-w_top_, w_rad_s - yaw_accel_ * step_time_);
  w.w_max = std::min(w_top_, w_rad_s + yaw_accel_ * step_time_);
  // Speeds now outside the limits (a first step, a changed limit): the window is the nearest
  // reachable edge rather than empty.
  if (w.v_min > w.v_max) w.v_min = w.v_max = std::clamp(v_mps, min_speed_, v_top_);
  if (w.w_min > w.w_max) w.w_min = w.w_max = std::clamp(w_rad_s, -w_top_, w_top_);
  return w;
}

bool DwaPlanner::collides(const Eigen::Vector2d& at, double yaw) const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return !grid_.forEachNear(at, [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2d d = p - at;
    if (d.squaredNorm() > radius_ * radius_) return true;
    if (footprint_.empty()) return false;  // the disc holds it
    const Eigen::Vector2d local(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
    // Inside the padded convex polygon: within `padding` of the inner side of every edge.
    for (std::size_t i = 0; i < footprint_.size(); ++i) {
      const Eigen::Vector2d& a = footprint_[i];
      const Eigen::Vector2d e = footprint_[(i + 1) % footprint_.size()] - a;
      const double outward = (e.y() * (local.x() - a.x()) - e.x() * (local.y() - a.y())) / e.norm();
      if (outward > padding_) return true;  // outside this edge: not held
    }
    return false;
  });
}

void DwaPlanner::plan(const PlannerRequest& request, PlannerCommand& out) {
  const Scan& scan = *request.scan;
  const Parameters& params = *request.params;
  const double mx = params.robot.lidar_x_m, my = params.robot.lidar_y_m;
  const double range_max = scan.range_max_m.value_or(params.range_max);
  points_.clear();
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const double r = scan.ranges_m[i];
    if (!std::isfinite(r) || r <= params.robot.lidar_range_min_m || r >= range_max) continue;
    const double a = scan.angleRad(i);
    points_.emplace_back(mx + r * std::cos(a), my + r * std::sin(a));
  }
  const Window win = window(request.v_mps, request.w_rad_s);
  const double reach = win.v_max * predict_ + radius_ + kClearanceReachM + std::hypot(mx, my);
  grid_.build(points_, std::max(kClearanceReachM, radius_), reach);

  // The goal in the scan's robot frame; without a goal point, far along the goal direction.
  Eigen::Vector2d goal(100.0 * std::cos(request.goal_rad), 100.0 * std::sin(request.goal_rad));
  if (request.goal_world) {
    const Eigen::Vector2d d =
        *request.goal_world - Eigen::Vector2d(request.pose_world.x_m, request.pose_world.y_m);
    const double c = std::cos(request.pose_world.yaw_rad), s = std::sin(request.pose_world.yaw_rad);
    goal = Eigen::Vector2d(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
  }

  const int steps = std::max(1, static_cast<int>(std::lround(predict_ / dt_)));
  double best_cost = std::numeric_limits<double>::infinity();
  double best_v = 0.0, best_w = 0.0, best_clearance = 0.0;
  for (int iv = 0; iv < v_samples_; ++iv) {
    const double v =
        v_samples_ == 1 ? win.v_max : win.v_min + (win.v_max - win.v_min) * iv / (v_samples_ - 1);
    for (int iw = 0; iw < w_samples_; ++iw) {
      const double w = w_samples_ == 1
                           ? 0.5 * (win.w_min + win.w_max)
                           : win.w_min + (win.w_max - win.w_min) * iw / (w_samples_ - 1);
      // PythonRobotics' motion model: turn, then move along the new heading, every dt.
      Eigen::Vector2d p(0.0, 0.0);
      double yaw = 0.0, nearest = kClearanceReachM;
      bool hit = collides(p, yaw);
      // The heading error is >= 0: an arc whose speed and obstacle costs alone reach the best
      // cost so far cannot win, and its rollout stops there.
      const double speed_cost = speed_gain_ * (v_top_ - v);
      bool beaten = false;
      for (int k = 0; k < steps && !hit && !beaten; ++k) {
        yaw += w * dt_;
        p += v * dt_ * Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
        nearest = std::min(nearest, grid_.nearestM(p, kClearanceReachM));
        hit = nearest <= radius_ && collides(p, yaw);
        beaten = speed_cost + obstacle_gain_ / std::max(nearest, 1e-9) >= best_cost;
      }
      if (hit || beaten) continue;
      const Eigen::Vector2d to_goal = goal - p;
      const double heading_error = std::abs(wrapAngle(std::atan2(to_goal.y(), to_goal.x()) - yaw));
      const double cost =
          goal_gain_ * heading_error + speed_cost + obstacle_gain_ / std::max(nearest, 1e-9);
      if (cost < best_cost) {
        best_cost = cost;
        best_v = v;
        best_w = w;
        best_clearance = nearest;
      }
    }
  }
  // Stopped with no way forward: turn on the spot (PythonRobotics turns to its right).
  if (std::abs(best_v) < 1e-3 && std::abs(request.v_mps) < 1e-3) best_w = win.w_min;
  out.velocity = true;
  out.v_mps = best_v;
  out.w_rad_s = best_w;
  out.has_fields = false;
  out.debug = {{"dwa_cost", std::isfinite(best_cost) ? best_cost : -1.0},
               {"dwa_clearance_m", best_clearance},
               {"dwa_window_v_max", win.v_max},
               {"dwa_window_w_min", win.w_min},
               {"dwa_window_w_max", win.w_max}};
}

std::unique_ptr<MethodPlanner> makeDwaMethod(const Parameters& params) {
  return std::make_unique<DwaPlanner>(params);
}

}  // namespace apfm
