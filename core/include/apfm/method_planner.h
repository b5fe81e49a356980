#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "apfm/external_planner.h"
#include "apfm/parameters.h"
#include "apfm/pose2d.h"
#include "apfm/scan.h"
#include "apfm/solution.h"

namespace apfm {

/// What the navigation loop tells a method at one step.
struct PlannerRequest {
  std::size_t step = 0;
  double time_s = 0.0;                        ///< the scan's time, s since the run began
  Pose2D pose_world;                          ///< where the scan was taken (the robot's origin)
  std::optional<Eigen::Vector2d> goal_world;  ///< the goal point (world frame, m), if any
  double goal_rad = 0.0;                      ///< the goal's direction in the robot frame (radians)
  const Scan* scan = nullptr;          ///< the frame's scan as recorded (never null when planning)
  const Parameters* params = nullptr;  ///< the run's parameters (robot model included)
  double v_mps = 0.0;    ///< the forward speed applied during the last step (0 at the start)
  double w_rad_s = 0.0;  ///< the turn rate applied during the last step
};

/// A method's answer for one step.
struct PlannerCommand {
  /// false: turn by safe_angle_rad (robot frame), drive speed * step_time, turn back to the goal
  /// heading (the paper's loop); true: drive the arc (v_mps, w_rad_s) for step_time.
  bool velocity = false;
  double safe_angle_rad = 0.0;
  double v_mps = 0.0;
  double w_rad_s = 0.0;
  /// The fields over the beams, when the method has some (APFM, APF, an exec planner's
  /// "fields"); `has_fields` false leaves `solution` empty.
  bool has_fields = false;
  Solution solution;
  /// Named values the method wants plotted (an exec planner's "debug", a baseline's internals).
  std::vector<std::pair<std::string, double>> debug;
};

/// One method as the navigation loop runs it: a request in, a command out, step after step. One
/// instance per run (a method may keep state between steps, and an exec planner is a process).
class MethodPlanner {
 public:
  virtual ~MethodPlanner() = default;
  /// Fills `out` (reset by the caller). Throws PlannerError when the method failed (the run ends
  /// as planner_error), apfm::Error on bad parameters.
  virtual void plan(const PlannerRequest& request, PlannerCommand& out) = 0;
  /// True when the loop turns the robot to face the goal before each scan (the paper's loop:
  /// the APFM, APF, VFH+, Follow the Gap); false when the heading is the method's own (DWA, an
  /// exec planner).
  virtual bool facesGoal() const { return true; }
};

/// The protocol's request line for `request` (README, "Your own planner"): step, time_s, pose
/// (yaw in degrees), goal or null, robot, scan (ranges in m, null for no return).
nlohmann::json plannerRequestJson(const PlannerRequest& request);
/// Appends that request as one compact JSON line, without the newline, written straight from
/// the request (no document built): the same document as `plannerRequestJson(request)`, each
/// number reading back as exactly the double it was (17 significant digits, so not dump()'s
/// characters), non-finite numbers as null.
void appendPlannerRequestLine(const PlannerRequest& request, std::string& out);
/// The same with the request's "robot" member given as `plannerRobotText(*request.params)`, which
/// depends on the parameters only: a planner keeps it for its run.
void appendPlannerRequestLine(const PlannerRequest& request, std::string_view robot_text,
                              std::string& out);
/// The request's "robot" member as compact JSON text (invalid UTF-8 in the name replaced).
std::string plannerRobotText(const Parameters& params);
/// Reads a planner's answer into `out`, checking its shape: safe_angle_deg, or v and w, finite
/// numbers; fields (four arrays of one number per beam, or fewer arrays with angle_deg) and debug
/// (name: number) optional. Throws PlannerError naming what is wrong.
void readPlannerAnswer(const nlohmann::json& answer, const Scan& scan, PlannerCommand& out);

/// The MethodPlanner that asks an ExternalPlanner: builds the request JSON, reads the answer.
std::unique_ptr<MethodPlanner> makeExternalMethod(std::unique_ptr<ExternalPlanner> planner);

}  // namespace apfm
