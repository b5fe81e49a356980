#pragma once

#include <array>
#include <string>
#include <vector>

// What the world module hands back: plain values only, so that no object of the module's
// (a vtable, an allocator's block) outlives a call into it, and the module needs nothing of
// the project's libraries.

namespace apfm::sim {

/// One chain of a mesh's cut by the LiDAR's plane: x0, y0, x1, y1, ... (world frame, metres).
/// A closed chain's last point joins its first (which is not repeated).
struct SdfPath {
  std::vector<double> xy_m;
  bool closed = false;
};

/// One obstacle of the world, projected on the LiDAR's plane; world frame, metres and radians.
struct SdfObstacle {
  enum class Kind { kCylinder, kBox, kPolyline };
  Kind kind = Kind::kCylinder;
  double x_m = 0.0, y_m = 0.0;
  double yaw_rad = 0.0;
  double size_x_m = 0.0, size_y_m = 0.0;  ///< a box: along its own x and y axes
  double radius_m = 0.0;                  ///< a cylinder
  std::vector<SdfPath> paths;             ///< a polyline: a mesh's cut, one path per chain
};

/// What to read and where to look for the models it includes.
struct SdfWorldRequest {
  std::string path;
  double lidar_height_m = 0.17;
  std::string robot_name;  ///< empty: the first turtlebot3_burger / turtlebot3_waffle...
  /// `--model-path` folders, searched first for `model://` URIs (before the environment's).
  std::vector<std::string> model_paths;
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

/// The module's entry point for a whole world, exported unmangled as kSdfWorldEntry. Never
/// throws.
using ReadSdfWorldFn = void (*)(const SdfWorldRequest* request, SdfWorld* out);
inline constexpr const char* kSdfWorldEntry = "apfmReadSdfWorld2";

/// One mesh collision to cut by the LiDAR's plane, as the plain world reader meets it.
struct SdfMeshJob {
  std::string where;     ///< "<file>: model 'M', collision 'C'", the start of its messages
  std::string uri;       ///< the `<mesh><uri>` as written
  std::string base_dir;  ///< the folder of the file the `<mesh>` is written in
  /// Row-major 3x4 affine map from the mesh file's frame to the world (metres): the collision's
  /// world pose times the `<mesh><scale>` and the model's `<state>` scale.
  std::array<double, 12> to_world{};
};

/// What one job gives: an error line (the world's error), or at most one obstacle (a polyline)
/// and at most one warning.
struct SdfMeshResult {
  std::string error;
  bool has_obstacle = false;
  SdfObstacle obstacle;
  std::string warning;
};

/// The module's entry point for mesh cuts alone (Assimp, without SDFormat reading anything),
/// exported unmangled as kSdfMeshEntry: `results` gets one result per job, in order, up to and
/// including the first error. Each file is read once per call. Never throws.
using CutSdfMeshesFn = void (*)(const SdfWorldRequest* request, const std::vector<SdfMeshJob>* jobs,
                                std::vector<SdfMeshResult>* results);
inline constexpr const char* kSdfMeshEntry = "apfmCutSdfMeshes1";

}  // namespace apfm::sim
