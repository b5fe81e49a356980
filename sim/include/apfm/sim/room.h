#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

#include "apfm/pose2d.h"
#include "apfm/sim/cylinder.h"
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
///
/// A room is the world at one instant. Cylinders with a velocity move (dynamic obstacles): at()
/// gives the world some seconds later, and every query of the room itself (shapes(),
/// clearance()) sees the obstacles where they are at its instant. A moving cylinder goes
/// straight at constant speed and bounces elastically off the outer walls (the component of its
/// velocity normal to the wall flips); it passes through the other obstacles and through other
/// moving cylinders, which keeps its motion a closed form of time (exact, with no accumulated
/// error). Without walls it goes straight forever.
class Room {
 public:
  using ShapePtr = std::shared_ptr<const Shape>;
  using CylinderPtr = std::shared_ptr<const Cylinder>;

  void addObstacle(ShapePtr shape);
  /// Puts `shape` in place of obstacles()[index] (the order is kept); throws std::out_of_range
  /// for an index past the end.
  void replaceObstacle(std::size_t index, ShapePtr shape);
  /// Removes obstacles()[index]; the later ones move down by one. Throws std::out_of_range.
  void removeObstacle(std::size_t index);
  const std::vector<ShapePtr>& obstacles() const { return obstacles_; }

  /// Sets or removes the outer walls (four zero-thickness segments).
  void setWalls(std::optional<RoomWalls> walls);
  const std::optional<RoomWalls>& walls() const { return walls_; }
  /// The wall segments alone (empty without walls), in the order bottom, right, top, left.
  const std::vector<ShapePtr>& wallShapes() const { return wall_shapes_; }

  /// Every shape the LiDAR and the robot meet, walls first, then obstacles in file order: also
  /// the list to draw.
  const std::vector<ShapePtr>& shapes() const { return all_; }
  /// The obstacles that move (cylinders with a non-zero velocity), in file order.
  const std::vector<CylinderPtr>& movingCylinders() const { return moving_; }
  /// The walls and the obstacles that stand still: shapes() without movingCylinders().
  const std::vector<ShapePtr>& staticShapes() const { return static_; }
  bool hasMovingObstacles() const { return !moving_.empty(); }

  /// The same world `time_s` seconds later (time_s >= 0): each moving cylinder where it is then,
  /// with its velocity then; the rest as it is. A room without moving obstacles gives itself.
  /// The plotter draws a recording's frame as roomFromJson(meta.room).at(frame time).
  Room at(double time_s) const;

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
  std::vector<CylinderPtr> moving_;
  std::vector<std::size_t> moving_index_;  ///< where each of moving_ is in obstacles_
  std::vector<ShapePtr> static_;
  Pose2D start_;
  std::optional<Eigen::Vector2d> goal_;
};

}  // namespace apfm::sim
