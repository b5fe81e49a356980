#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "apfm/pose2d.h"
#include "apfm/sim/room.h"

namespace apfm::cli {

/// The options of every subcommand that reads a room or a Gazebo world: where the world's
/// models are (`--model-path`, repeatable), and the start and goal that replace the room's.
struct WorldOptions {
  std::vector<std::string> model_paths;
  std::string start;  ///< "X,Y,YAW_DEG" or empty
  std::string goal;   ///< "X,Y" or empty
};

/// Adds `--model-path DIR`; with `placement`, also `--start X,Y,YAW_DEG` and `--goal X,Y`.
void addWorldOptions(CLI::App& cmd, WorldOptions& opt, bool placement);

/// "X,Y,YAW_DEG" (metres, metres, degrees) as a world pose; throws apfm::Error naming `option`.
Pose2D parsePose(const std::string& text, const std::string& option);

/// The room with `--start` and `--goal` put in (when given), validated as a room file is (a
/// start inside an obstacle is an error naming the option: a world without a robot model
/// starts at the origin unless --start says otherwise). Throws apfm::Error.
sim::Room placed(sim::Room room, const WorldOptions& opt);

}  // namespace apfm::cli
