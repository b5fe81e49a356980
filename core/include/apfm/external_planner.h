#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "apfm/error.h"

namespace apfm {

struct PlannerRequest;

/// A planner that lives outside this program and speaks the exec protocol (README, "Your own
/// planner"): each step the navigation loop hands it one request and takes one answer, both as
/// the JSON objects the protocol's lines hold. `exec:COMMAND` is one implementation (a child
/// process, one JSON line each way); a Python callable is another. The loop owns one instance
/// per run and calls it from one thread, so an implementation may keep state between steps.
///
/// The request (built by the loop, `plannerRequestJson` in method_planner.h):
///   {"step": k, "time_s": t, "pose": {"x": m, "y": m, "yaw_deg": deg},
///    "goal": {"x": m, "y": m} or null, "robot": {"name", "footprint", "max_speed",
///    "max_turn_rate_deg_s", ...}, "scan": {"angle_min_deg", "angle_increment_deg", "range_min",
///    "range_max", "ranges": [m or null for no return]}}
/// The answer (read by the loop, which checks it and names what is wrong):
///   {"safe_angle_deg": H}  turn by H (robot frame, degrees), drive speed * step_time, turn back;
///   or {"v": m/s, "w": rad/s}  an exact arc for step_time, clamped to the robot's limits;
///   optionally "fields": {"angle_deg": [...], "total": [...], "repulsive": [...],
///   "attractive": [...]} and "debug": {name: number}.
class ExternalPlanner {
 public:
  virtual ~ExternalPlanner() = default;
  /// One step: the protocol's request in, the planner's answer out (not yet checked: the loop
  /// checks its shape). Throws PlannerError when the planner failed (it exited, wrote what is
  /// not a JSON object, took too long, raised): the run then ends as `planner_error` with the
  /// frames before this step kept, and answer() is not called again.
  virtual nlohmann::json answer(const nlohmann::json& request) = 0;
  /// The same step from the loop's own request, which the loop calls. The default builds the
  /// request's JSON object (plannerRequestJson) and calls answer(); a planner that only needs the
  /// request's text (exec:) overrides it to write the line without building the document, which
  /// is a large part of the protocol's cost on a 360-beam scan.
  virtual nlohmann::json answerRequest(const PlannerRequest& request);
};

/// The planner failed; what() says what was wrong, in one line, without the step (the loop adds
/// "step k: ").
class PlannerError : public Error {
 public:
  explicit PlannerError(const std::string& message) : Error(message) {}
};

}  // namespace apfm
