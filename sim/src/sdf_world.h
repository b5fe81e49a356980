#pragma once

#include <string>
#include <vector>

// What the SDFormat module hands back: plain values only, so that no object of the module's
// (a vtable, an allocator's block) outlives a call into it, and the module needs nothing of
// the project's libraries.

namespace apfm::sim {

/// One obstacle of the world, projected on the LiDAR's plane; world frame, metres and radians.
struct SdfObstacle {
  bool is_box = false;  ///< a box of size_x_m by size_y_m turned by yaw_rad, else a cylinder
  double x_m = 0.0, y_m = 0.0;
  double yaw_rad = 0.0;
  double size_x_m = 0.0, size_y_m = 0.0;
  double radius_m = 0.0;
};

/// A world file read by the module, or why it could not be read (error non-empty: the whole
/// message, "<file>: [line L: ]<what>").
struct SdfWorld {
  std::string error;
  std::vector<SdfObstacle> obstacles;
  bool has_robot = false;
  double start_x_m = 0.0, start_y_m = 0.0, start_yaw_rad = 0.0;
  /// One line each, naming the file and the model, in the order the reader met them.
  std::vector<std::string> warnings;
};

/// The module's one entry point, exported unmangled as kSdfWorldEntry. Never throws.
using ReadSdfWorldFn = void (*)(const char* path, double lidar_height_m, const char* robot_name,
                                SdfWorld* out);
inline constexpr const char* kSdfWorldEntry = "apfmReadSdfWorld";

}  // namespace apfm::sim
