#include <iostream>
#include <limits>
#include <memory>
#include <sstream>

#include "apfm/angles.h"
#include "apfm/error.h"
#include "apfm/forces_file.h"
#include "apfm/method_registry.h"
#include "apfm/parameters_file.h"
#include "apfm/scan_file.h"
#include "apfm/sim/lidar.h"
#include "apfm/sim/room_loader.h"
#include "command.h"
#include "world_options.h"

namespace apfm::cli {
namespace {

/// Why `point` (world frame, m) is outside `room`, or empty when it is inside. A room without
/// walls ends where its shapes do: a pose beyond the box around them, with no shape within the
/// LiDAR's `range_max_m`, would give a scan of no return at all that looks like an open field.
std::string outsideReason(const sim::Room& room, const Eigen::Vector2d& point, double range_max_m) {
  std::ostringstream why;
  if (room.walls()) {
    if (room.insideWalls(point)) return {};
    why << room.walls()->width_m << " m x " << room.walls()->height_m
        << " m, centred on the origin";
    return why.str();
  }
  if (room.shapes().empty()) return {};
  Eigen::Vector2d low = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d high = -low;
  for (const auto& shape : room.shapes()) {
    for (const Eigen::Vector2d& p : shape->outline()) {
      low = low.cwiseMin(p);
      high = high.cwiseMax(p);
    }
  }
  if ((point.array() > low.array()).all() && (point.array() < high.array()).all()) return {};
  if (room.clearance(point) <= range_max_m) return {};  // beside the room, looking at it
  why << "no walls; its shapes span x " << low.x() << " to " << high.x() << " m, y " << low.y()
      << " to " << high.y() << " m, none within range_max " << range_max_m << " m";
  return why.str();
}

}  // namespace

void addScanCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "scan", "Print the simulated LiDAR's scan file at a pose in a room file or Gazebo world");
  struct Options {
    std::string room, pose, params, robot, method;
    WorldOptions world;
    bool pretty = false;
    bool allow_outside = false;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("--room", opt->room, "Room file (JSON) or Gazebo world (.sdf, .world)")
      ->required();
  cmd->add_option("--pose", opt->pose, "X,Y,YAW_DEG in the world frame (m, m, degrees)")
      ->required()
      ->allow_extra_args(false);
  cmd->add_option("--params", opt->params, "Parameters file (JSON): lidar_* keys, range_max");
  cmd->add_option("--robot", opt->robot, "The world's robot model (Gazebo worlds)");
  cmd->add_option("--method", opt->method,
                  "Also solve the scan with this method (" + methodWordsText() +
                      "): print its frame (fields, safe direction or command, debug values)");
  addWorldOptions(*cmd, opt->world, false);
  cmd->add_flag("--pretty", opt->pretty, "Indent the JSON output");
  cmd->add_flag("--allow-outside", opt->allow_outside,
                "Scan even from a pose outside the room (its walls, or the box around its shapes)");
  cmd->callback([opt] {
    Parameters params = opt->params.empty() ? Parameters{} : readParametersFile(opt->params);
    if (!opt->method.empty()) {
      applyMethodWord(opt->method, params);
      params.validate();
    }
    const Pose2D pose = parsePose(opt->pose, "--pose");
    std::vector<std::string> warnings;
    const sim::Room room =
        sim::loadRoom(opt->room, params, opt->robot, &warnings, opt->world.model_paths);
    // Outside the room every beam misses: an all-null scan that looks like an open field.
    if (!opt->allow_outside) {
      const std::string why =
          outsideReason(room, Eigen::Vector2d(pose.x_m, pose.y_m), params.range_max);
      if (!why.empty()) {
        throw Error("scan: --pose " + opt->pose + " is outside the room (" + why +
                    "): give --allow-outside to scan from there");
      }
    }
    for (const auto& w : warnings) std::cerr << "apfm: warning: " << w << '\n';
    sim::Lidar lidar(params);
    const Scan scan = lidar.scan(room, pose);
    if (!opt->method.empty()) {
      Frame frame = planScanFrame(scan, params, pose);
      frame.pose_world = pose;
      nlohmann::json out = frameToJson(frame);
      out["scan"] = scanToJson(scan);
      std::cout << out.dump(opt->pretty ? 2 : -1) << '\n';
      return;
    }
    std::cout << scanToJson(scan).dump(opt->pretty ? 2 : -1) << '\n';
  });
}

}  // namespace apfm::cli
