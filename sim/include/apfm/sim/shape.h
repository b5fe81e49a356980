#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>
#include <vector>

namespace apfm::sim {

/// A circle that holds a whole shape (world frame, metres): the cheap first test of a broad phase.
struct BoundingCircle {
  Eigen::Vector2d center_m = Eigen::Vector2d::Zero();
  double radius_m = 0.0;
};

/// The kinds of shape a room holds; the plotter draws each kind its own way.
enum class ShapeKind { kCylinder, kBox, kSegment, kPolyline };

/// An obstacle's footprint in the world frame (metres). The LiDAR, the robot's collision check
/// and the drawing see shapes only through this interface, so new kinds (polygons, moving
/// obstacles) leave them as they are. Shapes are immutable once built.
class Shape {
 public:
  virtual ~Shape() = default;

  virtual ShapeKind kind() const = 0;
  /// Distance along the ray `origin + t * dir` (`dir` a unit vector) to the first point of the
  /// boundary with t > 0, or nothing when the ray misses.
  virtual std::optional<double> rayDistance(const Eigen::Vector2d& origin,
                                            const Eigen::Vector2d& dir) const = 0;
  /// Distance from `point` to the shape (0 on or inside it).
  virtual double distanceTo(const Eigen::Vector2d& point) const = 0;
  /// The smallest distance between the segment [a, b] and the shape (0 when they meet).
  virtual double distanceToSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const = 0;
  /// How far a disc of radius `radius_m` centred at `origin` can move along the unit vector
  /// `dir` before it touches the shape: the smallest t >= 0 with distanceTo(origin + t dir) <=
  /// radius_m; 0 when it already overlaps; nothing when it never touches.
  virtual std::optional<double> discContact(const Eigen::Vector2d& origin,
                                            const Eigen::Vector2d& dir, double radius_m) const = 0;
  virtual BoundingCircle boundingCircle() const = 0;
  /// The shape as an element of a room file's `obstacles` (formats.md, "Room file").
  virtual nlohmann::json toJson() const = 0;
  /// The outline as a polygon in the world frame, for drawing: the corners of a box, the two ends
  /// of a segment, `circle_points` points on a circle.
  virtual std::vector<Eigen::Vector2d> outline(int circle_points = 64) const = 0;

  bool contains(const Eigen::Vector2d& point) const { return distanceTo(point) == 0.0; }
};

/// "cylinder", "box", "segment" or "polyline", as room files name them.
std::string_view shapeKindName(ShapeKind kind);

}  // namespace apfm::sim
