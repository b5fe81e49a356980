#pragma once

#include <string>
#include <vector>

#include "apfm/pose2d.h"

namespace apfm::sim {

/// A Gazebo world shipped as a sample, with the pose its launch file spawns the robot at: the
/// worlds hold no robot model, so the start cannot come from the world itself.
struct WorldSample {
  std::string name;        ///< for menus: "TurtleBot3 world"
  std::string world_path;  ///< absolute, or relative to the list's folder as written
  Pose2D start_world;
};

/// Reads a list of world samples (`samples/worlds/samples.json`: `{"samples": [{"name", "world",
/// "start": {"x", "y", "yaw_deg"}}]}`); `world` is made relative to the list's folder. Unknown
/// keys are errors. Throws apfm::Error naming the file and the JSON path.
std::vector<WorldSample> readWorldSamples(const std::string& path);

}  // namespace apfm::sim
