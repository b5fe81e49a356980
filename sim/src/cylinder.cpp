#include "apfm/sim/cylinder.h"

#include <algorithm>
#include <cmath>

#include "apfm/angles.h"
#include "geometry.h"

namespace apfm::sim {

Cylinder::Cylinder(const Eigen::Vector2d& center_m, double radius_m)
    : center_(center_m), radius_(radius_m) {}

std::optional<double> Cylinder::rayDistance(const Eigen::Vector2d& origin,
                                            const Eigen::Vector2d& dir) const {
  return geometry::rayCircle(origin, dir, center_, radius_);
}

double Cylinder::distanceTo(const Eigen::Vector2d& point) const {
  return std::max(0.0, (point - center_).norm() - radius_);
}

double Cylinder::distanceToSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  return std::max(0.0, geometry::pointSegmentDistance(center_, a, b) - radius_);
}

std::optional<double> Cylinder::discContact(const Eigen::Vector2d& origin,
                                            const Eigen::Vector2d& dir, double radius_m) const {
  if (distanceTo(origin) < radius_m) return 0.0;
  const auto roots = geometry::rayCircleRoots(origin, dir, center_, radius_ + radius_m);
  if (!roots || (*roots)[1] < 0.0) return std::nullopt;
  return std::max((*roots)[0], 0.0);
}

nlohmann::json Cylinder::toJson() const {
  return {{"type", "cylinder"}, {"x", center_.x()}, {"y", center_.y()}, {"radius", radius_}};
}

std::vector<Eigen::Vector2d> Cylinder::outline(int circle_points) const {
  const int n = std::max(circle_points, 3);
  std::vector<Eigen::Vector2d> points;
  points.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * kPi * i / n;
    points.emplace_back(center_ + radius_ * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return points;
}

}  // namespace apfm::sim
