#pragma once

#include <Eigen/Core>
#include <vector>

#include "apfm/method_planner.h"
#include "obstacle_grid.h"

namespace apfm {

/// The Dynamic Window Approach (Fox, Burgard, Thrun: "The Dynamic Window Approach to Collision
/// Avoidance", IEEE RAM 1997) as PythonRobotics' dynamic_window_approach.py lays it out: the
/// window of speeds reachable within one control period from the speeds now (accelerations
/// dwa_max_accel, dwa_max_yaw_accel), inside the limits (forward dwa_min_speed .. `speed`, at
/// most the robot's top speed; turn rate within the robot's); each sampled (v, w) rolled out
/// as an arc for dwa_predict_time in steps of dwa_dt; cost = goal_gain * |heading error at the
/// arc's end| + speed_gain * (v_max - v) + obstacle_gain / (nearest obstacle along the arc),
/// an arc whose footprint meets an obstacle point refused. No admissible arc: stop, and when
/// already stopped turn (PythonRobotics' stuck rule). Obstacles are the scan's returns in the
/// robot frame, in an ObstacleGrid; the clearance is looked up within 0.5 m of the arc (farther
/// counts as 0.5 m), and a rollout stops once its speed and obstacle costs alone lose.
class DwaPlanner final : public MethodPlanner {
 public:
  explicit DwaPlanner(const Parameters& params);
  void plan(const PlannerRequest& request, PlannerCommand& out) override;
  bool facesGoal() const override { return false; }

  /// The speeds the next step may choose from, given the speeds now (m/s, rad/s).
  struct Window {
    double v_min, v_max, w_min, w_max;
  };
  Window window(double v_mps, double w_rad_s) const;

 private:
  /// True when the footprint at (x, y, yaw) (robot frame of the scan) holds an obstacle point.
  bool collides(const Eigen::Vector2d& at, double yaw) const;

  double step_time_, v_top_, w_top_;
  double min_speed_, accel_, yaw_accel_, predict_, dt_;
  int v_samples_, w_samples_;
  double goal_gain_, speed_gain_, obstacle_gain_;
  double radius_;                           ///< bounding radius of the footprint, padding included
  std::vector<Eigen::Vector2d> footprint_;  ///< empty for a disc
  double padding_;
  std::vector<Eigen::Vector2d> points_;
  ObstacleGrid grid_;
};

}  // namespace apfm
