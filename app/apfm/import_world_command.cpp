#include <iostream>
#include <memory>

#include "apfm/json_file.h"
#include "apfm/parameters_file.h"
#include "apfm/sim/room_file.h"
#include "apfm/sim/world_importer.h"
#include "command.h"
#include "world_options.h"

namespace apfm::cli {

void addImportWorldCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("import-world", "Write the room file a Gazebo world is read as");
  struct Options {
    std::string world, out, params, robot;
    WorldOptions placement;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("world", opt->world, "Gazebo world (.sdf, .world)")->required();
  cmd->add_option("--out", opt->out, "Room file to write (JSON)")->required();
  cmd->add_option("--params", opt->params, "Parameters file (JSON): lidar_height");
  cmd->add_option("--robot", opt->robot, "The robot model (default: turtlebot3_burger/waffle)");
  addWorldOptions(*cmd, opt->placement, true);
  cmd->callback([opt] {
    const Parameters params = opt->params.empty() ? Parameters{} : readParametersFile(opt->params);
    const sim::ImportedWorld world =
        sim::importWorld(opt->world, params, opt->robot, opt->placement.model_paths);
    for (const auto& w : world.warnings) std::cerr << "apfm: warning: " << w << '\n';
    const sim::Room room = placed(world.room, opt->placement);
    writeFileAtomic(opt->out, sim::roomToJson(room).dump(2) + "\n");
  });
}

}  // namespace apfm::cli
