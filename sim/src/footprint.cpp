#include "apfm/sim/footprint.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry.h"

namespace apfm::sim {
namespace {

using geometry::cross;
using Points = std::vector<Eigen::Vector2d>;

/// The outward unit normal of the side a -> b of a counter-clockwise polygon.
Eigen::Vector2d outwardNormal(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d e = (b - a).normalized();
  return {e.y(), -e.x()};
}

/// Each side moved out by `pad` parallel to itself; the new corners where neighbours meet.
Points grown(const Points& polygon, double pad) {
  if (pad <= 0.0) return polygon;
  const std::size_t n = polygon.size();
  Points out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& prev = polygon[(i + n - 1) % n];
    const Eigen::Vector2d& at = polygon[i];
    const Eigen::Vector2d& next = polygon[(i + 1) % n];
    const Eigen::Vector2d n1 = outwardNormal(prev, at), n2 = outwardNormal(at, next);
    // The corner moves along the bisector so that it lies `pad` from both sides.
    const Eigen::Vector2d bisector = n1 + n2;
    out[i] = at + bisector * (pad / (1.0 + n1.dot(n2)));
  }
  return out;
}

/// A shape as the footprint meets it: a circle (cylinders) or a polygon of its corners (a box's
/// four, a segment's two ends, one side).
struct Piece {
  bool circle = false;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 0.0;
  Points corners;
  std::size_t sides() const { return corners.size() == 2 ? 1 : corners.size(); }
  Eigen::Vector2d a(std::size_t i) const { return corners[i]; }
  Eigen::Vector2d b(std::size_t i) const { return corners[(i + 1) % corners.size()]; }
};

Piece pieceOf(const Shape& shape) {
  Piece p;
  if (shape.kind() == ShapeKind::kCylinder) {
    const BoundingCircle c = shape.boundingCircle();  // a cylinder's is the cylinder itself
    p.circle = true;
    p.center = c.center_m;
    p.radius = c.radius_m;
  } else {
    p.corners = shape.outline();
  }
  return p;
}

double polygonSegmentDistance(const Points& poly, const Eigen::Vector2d& a,
                              const Eigen::Vector2d& b) {
  if (geometry::insideConvex(poly, a) || geometry::insideConvex(poly, b)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < poly.size(); ++i) {
    best = std::min(best,
                    geometry::segmentSegmentDistance(poly[i], poly[(i + 1) % poly.size()], a, b));
  }
  return best;
}

}  // namespace

Footprint::Footprint(const RobotModel& model, double robot_width_m) {
  if (model.isDisc()) {
    disc_radius_m_ = robot_width_m / 2.0 + model.padding_m;
    bounding_radius_m_ = disc_radius_m_;
    return;
  }
  corners_ = grown(model.footprint_m, model.padding_m);
  for (const auto& c : corners_) bounding_radius_m_ = std::max(bounding_radius_m_, c.norm());
}

std::vector<Eigen::Vector2d> Footprint::cornersAt(const Pose2D& pose) const {
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  Points out;
  out.reserve(corners_.size());
  for (const auto& p : corners_) {
    out.emplace_back(pose.x_m + c * p.x() - s * p.y(), pose.y_m + s * p.x() + c * p.y());
  }
  return out;
}

std::vector<Eigen::Vector2d> Footprint::outlineAt(const Pose2D& pose, int points) const {
  if (!isDisc()) return cornersAt(pose);
  Points out;
  const int n = std::max(points, 3);
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * 3.14159265358979323846 * i / n;
    out.emplace_back(pose.x_m + disc_radius_m_ * std::cos(a),
                     pose.y_m + disc_radius_m_ * std::sin(a));
  }
  return out;
}

bool Footprint::touches(const Shape& shape, const Pose2D& pose) const {
  const Eigen::Vector2d at(pose.x_m, pose.y_m);
  if (isDisc()) return shape.distanceTo(at) < disc_radius_m_;
  const BoundingCircle bc = shape.boundingCircle();
  if ((bc.center_m - at).norm() > bc.radius_m + bounding_radius_m_) return false;
  return gapM(shape, pose) <= 0.0;
}

double Footprint::gapM(const Shape& shape, const Pose2D& pose) const {
  const Eigen::Vector2d at(pose.x_m, pose.y_m);
  if (isDisc()) return shape.distanceTo(at) - disc_radius_m_;
  const Points poly = cornersAt(pose);
  const Piece piece = pieceOf(shape);
  if (piece.circle) {
    if (geometry::insideConvex(poly, piece.center)) return 0.0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < poly.size(); ++i) {
      best = std::min(
          best, geometry::pointSegmentDistance(piece.center, poly[i], poly[(i + 1) % poly.size()]));
    }
    return std::max(0.0, best - piece.radius);
  }
  // The footprint inside a box (no side of either crossing) is a contact too.
  if (piece.corners.size() >= 3 && geometry::insideConvex(piece.corners, poly[0])) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < piece.sides(); ++i) {
    best = std::min(best, polygonSegmentDistance(poly, piece.a(i), piece.b(i)));
  }
  return best;
}

double Footprint::sweptGapM(const Shape& shape, const Pose2D& pose,
                            const Eigen::Vector2d& to) const {
  const Eigen::Vector2d from(pose.x_m, pose.y_m);
  if (isDisc()) return shape.distanceToSegment(from, to) - disc_radius_m_;
  // The region a convex polygon sweeps is the hull of its two places, whose boundary lies on
  // their sides and on the corners' paths: the nearest point of the shape is nearest one of them.
  Pose2D end = pose;
  end.x_m = to.x();
  end.y_m = to.y();
  double best = std::min(gapM(shape, pose), gapM(shape, end));
  const Eigen::Vector2d move = to - from;
  for (const auto& c : cornersAt(pose)) {
    best = std::min(best, shape.distanceToSegment(c, c + move));
  }
  return best;
}

std::optional<double> Footprint::driveContact(const Shape& shape, const Pose2D& pose,
                                              const Eigen::Vector2d& dir) const {
  const Eigen::Vector2d at(pose.x_m, pose.y_m);
  if (isDisc()) return shape.discContact(at, dir, disc_radius_m_);
  if (touches(shape, pose)) return 0.0;
  const Points poly = cornersAt(pose);
  const Piece piece = pieceOf(shape);
  std::optional<double> best;
  auto keep = [&best](std::optional<double> t) {
    if (t && *t >= 0.0 && (!best || *t < *best)) best = t;
  };
  const std::size_t n = poly.size();
  if (piece.circle) {
    // Seen from the robot, the cylinder's centre moves along -dir into the footprint grown by
    // its radius, whose boundary lies on the sides' capsules.
    for (std::size_t i = 0; i < n; ++i) {
      keep(geometry::rayCapsuleEntry(piece.center, -dir, poly[i], poly[(i + 1) % n], piece.radius));
    }
    return best;
  }
  // Two polygons first meet where a corner of one reaches a side of the other.
  for (const auto& c : poly) {
    for (std::size_t i = 0; i < piece.sides(); ++i) {
      keep(geometry::raySegment(c, dir, piece.a(i), piece.b(i)));
    }
  }
  for (const auto& c : piece.corners) {
    for (std::size_t i = 0; i < n; ++i)
      keep(geometry::raySegment(c, -dir, poly[i], poly[(i + 1) % n]));
  }
  return best;
}

std::optional<double> Footprint::turnContact(const Shape& shape, const Pose2D& pose,
                                             double angle_rad) const {
  if (isDisc() || angle_rad == 0.0) return touches(shape, pose) ? std::optional(0.0) : std::nullopt;
  const Eigen::Vector2d pivot(pose.x_m, pose.y_m);
  const BoundingCircle bc = shape.boundingCircle();
  if ((bc.center_m - pivot).norm() > bc.radius_m + bounding_radius_m_) return std::nullopt;
  if (touches(shape, pose)) return 0.0;
  const Points poly = cornersAt(pose);
  const Piece piece = pieceOf(shape);
  const double sign = angle_rad > 0.0 ? 1.0 : -1.0;
  const double max = std::abs(angle_rad);
  std::optional<double> best;
  auto keep = [&best](std::optional<double> t) {
    if (t && (!best || *t < *best)) best = t;
  };
  const std::size_t n = poly.size();
  if (piece.circle) {
    // Seen from the robot, the cylinder's centre turns the other way, on a circle about the
    // pivot, into the footprint grown by its radius: sides moved out, and circles at corners.
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d a = poly[i], b = poly[(i + 1) % n];
      const Eigen::Vector2d off = outwardNormal(a, b) * piece.radius;
      keep(geometry::arcSegmentAngle(piece.center, pivot, -sign, max, a + off, b + off));
      keep(geometry::arcCircleAngle(piece.center, pivot, -sign, max, a, piece.radius));
    }
    return best;
  }
  for (const auto& c : poly) {
    for (std::size_t i = 0; i < piece.sides(); ++i) {
      keep(geometry::arcSegmentAngle(c, pivot, sign, max, piece.a(i), piece.b(i)));
    }
  }
  for (const auto& c : piece.corners) {
    for (std::size_t i = 0; i < n; ++i) {
      keep(geometry::arcSegmentAngle(c, pivot, -sign, max, poly[i], poly[(i + 1) % n]));
    }
  }
  return best;
}

}  // namespace apfm::sim
