#include "apfm/sim/segment.h"

#include <algorithm>

#include "geometry.h"

namespace apfm::sim {

Segment::Segment(const Eigen::Vector2d& a_m, const Eigen::Vector2d& b_m) : a_(a_m), b_(b_m) {}

std::optional<double> Segment::rayDistance(const Eigen::Vector2d& origin,
                                           const Eigen::Vector2d& dir) const {
  return geometry::raySegment(origin, dir, a_, b_);
}

double Segment::distanceTo(const Eigen::Vector2d& point) const {
  return geometry::pointSegmentDistance(point, a_, b_);
}

double Segment::distanceToSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  return geometry::segmentSegmentDistance(a, b, a_, b_);
}

std::optional<double> Segment::discContact(const Eigen::Vector2d& origin,
                                           const Eigen::Vector2d& dir, double radius_m) const {
  if (distanceTo(origin) < radius_m) return 0.0;
  if (radius_m <= 0.0) return geometry::raySegment(origin, dir, a_, b_);
  return geometry::rayCapsuleEntry(origin, dir, a_, b_, radius_m);
}

BoundingCircle Segment::boundingCircle() const { return {(a_ + b_) / 2.0, (b_ - a_).norm() / 2.0}; }

nlohmann::json Segment::toJson() const {
  return {{"type", "segment"}, {"x1", a_.x()}, {"y1", a_.y()}, {"x2", b_.x()}, {"y2", b_.y()}};
}

std::vector<Eigen::Vector2d> Segment::outline(int /*circle_points*/) const { return {a_, b_}; }

}  // namespace apfm::sim
