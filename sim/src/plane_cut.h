#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <ignition/math/Matrix3.hh>
#include <ignition/math/Pose3.hh>
#include <ignition/math/Vector3.hh>
#include <optional>

#include "sdf_world.h"

// A Gazebo collision shape cut by the LiDAR's plane (z = lidar_height_m, world frame): the one
// definition both world readers use (the SDFormat module and the plain reader), so that they
// give the same obstacles bit for bit. `world` is the collision's world pose, sizes are scaled
// and positive (the callers skip or refuse the others). Header-only: the module and apfm_sim
// each compile it, and neither links the other.

namespace apfm::sim::plane_cut {

/// X_OQ from X_OP and X_PQ, written out so that no operator convention of the math library
/// (which changed between versions) is relied on.
inline ignition::math::Pose3d compose(const ignition::math::Pose3d& parent,
                                      const ignition::math::Pose3d& child) {
  return ignition::math::Pose3d(parent.Pos() + parent.Rot().RotateVector(child.Pos()),
                                parent.Rot() * child.Rot());
}

/// The row-major 3x4 affine map of a mesh placed at `world` with `scale` (its `<mesh><scale>`
/// times its model's): from the mesh file's frame to the world.
inline std::array<double, 12> meshAffine(const ignition::math::Pose3d& world,
                                         const ignition::math::Vector3d& scale) {
  const ignition::math::Matrix3d rot(world.Rot());
  std::array<double, 12> m{};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m[static_cast<std::size_t>(4 * r + c)] = rot(r, c) * scale[c];
    m[static_cast<std::size_t>(4 * r + 3)] = world.Pos()[r];
  }
  return m;
}

/// True when the vertical extent [z - half, z + half] holds the plane.
inline bool holdsPlane(double z_m, double half_m, double lidar_height_m) {
  return z_m - half_m <= lidar_height_m && lidar_height_m <= z_m + half_m;
}

inline SdfObstacle circle(const ignition::math::Pose3d& world, double radius_m) {
  SdfObstacle o;
  o.x_m = world.Pos().X();
  o.y_m = world.Pos().Y();
  o.radius_m = radius_m;
  return o;
}

/// A box of `size` (its own axes, m): its footprint when its height range holds the plane.
inline std::optional<SdfObstacle> box(const ignition::math::Pose3d& world,
                                      const ignition::math::Vector3d& size, double lidar_height_m) {
  const ignition::math::Matrix3d rot(world.Rot());
  const double half_z = 0.5 * (std::abs(rot(2, 0)) * size.X() + std::abs(rot(2, 1)) * size.Y() +
                               std::abs(rot(2, 2)) * size.Z());
  if (!holdsPlane(world.Pos().Z(), half_z, lidar_height_m)) return std::nullopt;
  SdfObstacle o;
  o.kind = SdfObstacle::Kind::kBox;
  o.x_m = world.Pos().X();
  o.y_m = world.Pos().Y();
  o.yaw_rad = world.Rot().Yaw();
  o.size_x_m = size.X();
  o.size_y_m = size.Y();
  return o;
}

/// A cylinder (axis along its z): its circle when its height range holds the plane.
inline std::optional<SdfObstacle> cylinder(const ignition::math::Pose3d& world, double radius_m,
                                           double length_m, double lidar_height_m) {
  const ignition::math::Matrix3d rot(world.Rot());
  const double axis_z = std::abs(rot(2, 2));
  const double half_z =
      0.5 * axis_z * length_m + std::sqrt(std::max(0.0, 1.0 - axis_z * axis_z)) * radius_m;
  if (!holdsPlane(world.Pos().Z(), half_z, lidar_height_m)) return std::nullopt;
  return circle(world, radius_m);
}

/// A sphere: its circle at the plane's height, when it reaches the plane.
inline std::optional<SdfObstacle> sphere(const ignition::math::Pose3d& world, double radius_m,
                                         double lidar_height_m) {
  const double dz = lidar_height_m - world.Pos().Z();
  const double at_plane = std::sqrt(std::max(0.0, radius_m * radius_m - dz * dz));
  if (!(at_plane > 0.0)) return std::nullopt;
  return circle(world, at_plane);
}

}  // namespace apfm::sim::plane_cut
