#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "apfm/parameters.h"
#include "apfm/sim/room.h"

namespace apfm::sim {

/// A Gazebo world read as a room, with what the reader skipped.
struct ImportedWorld {
  Room room;
  /// One line each, naming the world file and the model (a mesh or plane that was skipped).
  std::vector<std::string> warnings;
};

/// Bounds a world file is read within, checked before libsdformat sees it. libsdformat's cost
/// grows faster than linearly in the models of a world (1000 one-box models: 2.5 GB and five
/// minutes on a loaded 2-core VM), so this caps it rather than makes it cheap; the largest BARN
/// world has 732.
inline constexpr std::size_t kMaxWorldFileBytes = std::size_t{64} << 20;
inline constexpr std::size_t kMaxWorldModels = 1000;  ///< <model> and <include> elements

/// Reads a Gazebo SDF world with libsdformat as formats.md, "Gazebo worlds", says: every box,
/// cylinder and sphere collision whose height range holds `params.lidar_height` becomes an
/// obstacle (world pose projected on the floor; a sphere as its circle at that height), every
/// mesh collision (.dae, .stl, .obj) its cut by that plane (a Polyline); poses and scales of the
/// world's `<state>` win; the robot model (`robot_name`, or the first `turtlebot3_burger` /
/// `turtlebot3_waffle...`) gives the start pose and is no obstacle. Included models are found
/// as Gazebo finds them: `model_paths` first, then the environment's paths, the world's folder
/// and its `models/` neighbour, Fuel URIs in the local Fuel cache (README, "Your own Gazebo
/// world"). The room has no outer walls: the world's walls are its boxes and meshes. Throws
/// apfm::Error "<file>: [line L: ]<what>" on a file that cannot be read, a broken world, a
/// model or mesh that is not found or cannot be read, or an unknown robot; a ground plane or
/// sun that is not found is a warning.
ImportedWorld importWorld(const std::string& path, const Parameters& params,
                          const std::string& robot_name = "",
                          const std::vector<std::string>& model_paths = {});

}  // namespace apfm::sim
