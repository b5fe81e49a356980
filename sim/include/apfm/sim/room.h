#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

#include "apfm/pose2d.h"
#include "apfm/sim/shape.h"

namespace apfm::sim {

/// The inner faces of a room's four walls: a rectangle centred on the world origin (metres).
struct RoomWalls {
  double width_m = 0.0;   ///< along world x
  double height_m = 0.0;  ///< along world y
  bool operator==(const RoomWalls&) const = default;
};

/// A 2D world: obstacles, optional outer walls, the robot's start pose and an optional goal
/// point (formats.md, "Room file"). Copies are cheap: shapes are shared and immutable.
class Room {
 public:
  using ShapePtr = std::shared_ptr<const Shape>;

  void addObstacle(ShapePtr shape);
  const std::vector<ShapePtr>& obstacles() const { return obstacles_; }

  /// Sets or removes the outer walls (four zero-thickness segments).
  void setWalls(std::optional<RoomWalls> walls);
  const std::optional<RoomWalls>& walls() const { return walls_; }
  /// The wall segments alone (empty without walls), in the order bottom, right, top, left.
  const std::vector<ShapePtr>& wallShapes() const { return wall_shapes_; }

  /// Every shape the LiDAR and the robot meet, walls first, then obstacles in file order: also
  /// the list to draw.
  const std::vector<ShapePtr>& shapes() const { return all_; }

  void setStart(const Pose2D& start_world) { start_ = start_world; }
  const Pose2D& start() const { return start_; }
  void setGoal(std::optional<Eigen::Vector2d> goal_world_m) { goal_ = std::move(goal_world_m); }
  const std::optional<Eigen::Vector2d>& goal() const { return goal_; }

  /// True when `point` is strictly inside the walls (always true without walls).
  bool insideWalls(const Eigen::Vector2d& point) const;
  /// Distance from `point` to the nearest shape (infinity in an empty room).
  double clearance(const Eigen::Vector2d& point) const;

 private:
  void rebuild();

  std::vector<ShapePtr> obstacles_;
  std::optional<RoomWalls> walls_;
  std::vector<ShapePtr> wall_shapes_;
  std::vector<ShapePtr> all_;
  Pose2D start_;
  std::optional<Eigen::Vector2d> goal_;
};

}  // namespace apfm::sim
