#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "sdf_world.h"

namespace apfm::sim {

/// Reads mesh files (Collada .dae, .stl, .obj) with Assimp and cuts them by a horizontal plane
/// into chains of points. Part of the world module only, so that no program that never reads a
/// world loads Assimp.
///
/// Each file is read once (then kept), as Gazebo reads it: the file's unit (Collada's
/// `<unit meter>`) and its node transforms applied, Collada's `<up_axis>` ignored (Gazebo draws
/// the TurtleBot3 meshes, marked Y_UP with Z-up data, standing). Bounds, so that no file makes
/// the reader hang: kMaxFileBytes per file (checked before reading), kMaxTriangles per file.
class MeshSlicer {
 public:
  static constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t{64} << 20;  // 64 MiB
  /// A cut's points lie within this distance of the world's origin (m), or it is an error.
  static constexpr double kMaxReachM = 1e6;
  static constexpr std::size_t kMaxTriangles = 2'000'000;

  /// Row-major 3x4 affine map from the file's frame (after its units and nodes) to the world:
  /// the collision's pose times its `<scale>`.
  using Affine = std::array<double, 12>;

  /// What the cut of one mesh gives. `error` non-empty: the file cannot be used ("<what>", the
  /// caller names the model); else `paths` (possibly empty) and whether the mesh reaches the
  /// plane at all.
  struct Cut {
    std::string error;
    std::vector<SdfPath> paths;
    bool spans_plane = false;
  };

  /// Cuts `file` placed by `to_world` by the plane z = `plane_z_m` (world frame, metres). A
  /// closed mesh gives closed chains (a wall's thickness: its outer and inner loop); triangles
  /// met twice (two-sided meshes) count once; a vertex on the plane counts as above it, so a
  /// face lying in the plane adds nothing.
  Cut cut(const std::string& file, const Affine& to_world, double plane_z_m);

 private:
  struct Loaded {
    std::string error;
    std::vector<float> triangles;  ///< 9 per triangle, the file's frame in metres
  };
  const Loaded& load(const std::string& file);

  std::map<std::string, Loaded> files_;
};

}  // namespace apfm::sim
