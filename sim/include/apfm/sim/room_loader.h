#pragma once

#include <string>
#include <vector>

#include "apfm/parameters.h"
#include "apfm/sim/room.h"

namespace apfm::sim {

/// True for a Gazebo world's name: `.sdf` or `.world`, in any case.
bool isWorldFile(const std::string& path);

/// Wherever a room is read: a room file, or (by extension, see isWorldFile) a Gazebo world read by
/// importWorld with `params.lidar_height`, `robot_name` and `model_paths` (ignored for room
/// files). The world's warnings are appended to `warnings` when given. Throws apfm::Error.
Room loadRoom(const std::string& path, const Parameters& params = Parameters{},
              const std::string& robot_name = "", std::vector<std::string>* warnings = nullptr,
              const std::vector<std::string>& model_paths = {});

}  // namespace apfm::sim
