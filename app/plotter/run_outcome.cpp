#include "run_outcome.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "apfm/json_path.h"
#include "apfm/sim/footprint.h"
#include "apfm/sim/robot.h"
#include "apfm/sim/room.h"
#include "apfm/sim/room_file.h"

namespace apfm::plotter {
namespace {

struct Stop {
  apfm::Pose2D pose;
  std::optional<double> time_s;
};

/// The poses the robot stood at: each frame's, then the final pose where it differs (the drive
/// that ended in a collision).
std::vector<Stop> stopsOf(const apfm::Run& run) {
  std::vector<Stop> stops;
  for (const apfm::Frame& frame : run.frames) {
    if (frame.pose_world) stops.push_back({*frame.pose_world, frame.time_s});
  }
  if (!stops.empty() && run.meta && run.meta->final_pose) {
    const apfm::Pose2D& end = *run.meta->final_pose;
    if (std::hypot(end.x_m - stops.back().pose.x_m, end.y_m - stops.back().pose.y_m) > 1e-12) {
      stops.push_back({end, std::nullopt});
    }
  }
  return stops;
}

}  // namespace

std::optional<apfm::sim::Room> recordedRoom(const apfm::Run& run) {
  if (!run.meta || !run.meta->room.is_object()) return std::nullopt;
  try {
    return apfm::sim::roomFromJson(run.meta->room, apfm::JsonPath("recording", "meta.room"));
  } catch (const std::exception&) {
    return std::nullopt;  // the room panel says why; series and tables go without clearance
  }
}

RunOutcome runOutcome(const apfm::Run& run, const apfm::Parameters& params) {
  RunOutcome out;
  out.steps = static_cast<int>(run.frames.size());
  if (run.meta) out.status = run.meta->status;
  const std::vector<Stop> stops = stopsOf(run);
  if (stops.empty()) return out;
  double length = 0.0;
  for (std::size_t i = 1; i < stops.size(); ++i) {
    length += std::hypot(stops[i].pose.x_m - stops[i - 1].pose.x_m,
                         stops[i].pose.y_m - stops[i - 1].pose.y_m);
  }
  out.path_length_m = length;
  const std::optional<apfm::sim::Room> room = recordedRoom(run);
  if (!room) return out;
  if (room->goal()) {
    const apfm::Pose2D& end = stops.back().pose;
    out.to_goal_m = std::hypot(room->goal()->x() - end.x_m, room->goal()->y() - end.y_m);
  }
  try {
    apfm::sim::Robot robot(apfm::sim::Footprint(params.robot, params.robot_width));
    robot.setPose(stops.front().pose);
    double least = std::max(0.0, robot.clearanceM(*room));
    for (std::size_t i = 1; i < stops.size(); ++i) {
      const Eigen::Vector2d from(stops[i - 1].pose.x_m, stops[i - 1].pose.y_m);
      const Eigen::Vector2d to(stops[i].pose.x_m, stops[i].pose.y_m);
      // The loop turns in place, then drives straight: the footprint faces along the drive.
      const Eigen::Vector2d step = to - from;
      apfm::Pose2D facing = stops[i - 1].pose;
      if (step.norm() > 0.0) facing.yaw_rad = std::atan2(step.y(), step.x());
      robot.setPose(facing);
      const auto& start_s = stops[i - 1].time_s;
      const double gap = room->hasMovingObstacles() && start_s
                             ? robot.sweptClearanceM(*room, from, to, *start_s, params.step_time)
                             : robot.sweptClearanceM(*room, from, to);
      least = std::min(least, std::max(0.0, gap));
    }
    out.min_clearance_m = least;
  } catch (const std::exception&) {
    // A robot model the sim refuses (a polygon among moving cylinders): no clearance to show.
  }
  return out;
}

}  // namespace apfm::plotter
