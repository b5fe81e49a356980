#include <iostream>
#include <memory>

#include "apfm/angles.h"
#include "apfm/error.h"
#include "apfm/parameters_file.h"
#include "apfm/scan_file.h"
#include "apfm/sim/lidar.h"
#include "apfm/sim/room_loader.h"
#include "command.h"
#include "world_options.h"

namespace apfm::cli {


void addScanCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "scan", "Print the simulated LiDAR's scan file at a pose in a room file or Gazebo world");
  struct Options {
    std::string room, pose, params, robot;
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
  addWorldOptions(*cmd, opt->world, false);
  cmd->add_flag("--pretty", opt->pretty, "Indent the JSON output");
  cmd->add_flag("--allow-outside", opt->allow_outside,
                "Scan even from a pose outside the room's walls (every beam then sees nothing)");
  cmd->callback([opt] {
    const Parameters params = opt->params.empty() ? Parameters{} : readParametersFile(opt->params);
    const Pose2D pose = parsePose(opt->pose, "--pose");
    std::vector<std::string> warnings;
    const sim::Room room =
        sim::loadRoom(opt->room, params, opt->robot, &warnings, opt->world.model_paths);
    // Outside the walls every beam misses: an all-null scan that looks like an open field.
    if (!opt->allow_outside && !room.insideWalls(Eigen::Vector2d(pose.x_m, pose.y_m))) {
      std::ostringstream size;
      size << room.walls()->width_m << " m x " << room.walls()->height_m << " m";
      throw Error("scan: --pose " + opt->pose + " is outside the room (" + size.str() +
                  ", centred on the origin): give --allow-outside to scan from there");
    }
    for (const auto& w : warnings) std::cerr << "apfm: warning: " << w << '\n';
    sim::Lidar lidar(params);
    std::cout << scanToJson(lidar.scan(room, pose)).dump(opt->pretty ? 2 : -1) << '\n';
  });
}

}  // namespace apfm::cli
