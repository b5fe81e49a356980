#include "apfm/sim/box.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "apfm/angles.h"
#include "geometry.h"

namespace apfm::sim {

Box::Box(const Eigen::Vector2d& center_m, double width_m, double height_m, double yaw_rad)
    : center_(center_m),
      half_(width_m / 2.0, height_m / 2.0),
      yaw_(yaw_rad),
      yaw_deg_(radToDeg(yaw_rad)),
      cos_(std::cos(yaw_rad)),
      sin_(std::sin(yaw_rad)) {}

Box Box::fromYawDeg(const Eigen::Vector2d& center_m, double width_m, double height_m,
                    double yaw_deg) {
  Box box(center_m, width_m, height_m, degToRad(yaw_deg));
  box.yaw_deg_ = yaw_deg;
  return box;
}

Eigen::Vector2d Box::toLocal(const Eigen::Vector2d& point) const {
  return toLocalDir(point - center_);
}

Eigen::Vector2d Box::toLocalDir(const Eigen::Vector2d& dir) const {
  return {cos_ * dir.x() + sin_ * dir.y(), -sin_ * dir.x() + cos_ * dir.y()};
}

std::vector<Eigen::Vector2d> Box::corners() const {
  const Eigen::Vector2d ux(cos_, sin_);
  const Eigen::Vector2d uy(-sin_, cos_);
  const Eigen::Vector2d ex = ux * half_.x();
  const Eigen::Vector2d ey = uy * half_.y();
  return {center_ - ex - ey, center_ + ex - ey, center_ + ex + ey, center_ - ex + ey};
}

std::optional<double> Box::rayDistance(const Eigen::Vector2d& origin,
                                       const Eigen::Vector2d& dir) const {
  // Slabs in the box's own frame: the ray is inside the box between t_near and t_far.
  const Eigen::Vector2d o = toLocal(origin);
  const Eigen::Vector2d d = toLocalDir(dir);
  double t_near = -std::numeric_limits<double>::infinity();
  double t_far = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0.0) {
      if (std::abs(o[axis]) > half_[axis]) return std::nullopt;
      continue;
    }
    double t1 = (-half_[axis] - o[axis]) / d[axis];
    double t2 = (half_[axis] - o[axis]) / d[axis];
    if (t1 > t2) std::swap(t1, t2);
    t_near = std::max(t_near, t1);
    t_far = std::min(t_far, t2);
  }
  if (t_near > t_far) return std::nullopt;
  if (t_near > 0.0) return t_near;
  if (t_far > 0.0) return t_far;
  return std::nullopt;
}

double Box::distanceTo(const Eigen::Vector2d& point) const {
  const Eigen::Vector2d q = toLocal(point).cwiseAbs() - half_;
  return q.cwiseMax(0.0).norm();
}

double Box::distanceToSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  if (distanceTo(a) == 0.0 || distanceTo(b) == 0.0) return 0.0;
  const auto c = corners();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < c.size(); ++i) {
    best = std::min(best, geometry::segmentSegmentDistance(a, b, c[i], c[(i + 1) % c.size()]));
  }
  return best;
}

std::optional<double> Box::discContact(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                       double radius_m) const {
  if (distanceTo(origin) < radius_m) return 0.0;
  // Outside the grown box, the first contact is the entry into one of the edges' capsules.
  const auto c = corners();
  std::optional<double> best;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const auto t = radius_m > 0.0 ? geometry::rayCapsuleEntry(origin, dir, c[i],
                                                              c[(i + 1) % c.size()], radius_m)
                                  : geometry::raySegment(origin, dir, c[i], c[(i + 1) % c.size()]);
    if (t && (!best || *t < *best)) best = t;
  }
  return best;
}

nlohmann::json Box::toJson() const {
  return {{"type", "box"},     {"x", center_.x()},    {"y", center_.y()},
          {"width", widthM()}, {"height", heightM()}, {"yaw_deg", yaw_deg_}};
}

std::vector<Eigen::Vector2d> Box::outline(int /*circle_points*/) const { return corners(); }

}  // namespace apfm::sim
