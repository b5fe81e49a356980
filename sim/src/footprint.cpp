#include "apfm/sim/footprint.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "apfm/sim/polyline.h"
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

/// The pieces of a shape. A polyline is not convex, so it is met piece by piece: each straight
/// piece a segment of its own (two convex polygons first touch where a corner of one reaches a
/// side of the other, so the polyline's first contact is the first of its pieces'); the solid
/// region its closed paths bound is reached only across them, except when the footprint starts
/// inside it, which gapM asks the polyline itself.
std::vector<Piece> piecesOf(const Shape& shape) {
  std::vector<Piece> out;
  if (shape.kind() == ShapeKind::kCylinder) {
    const BoundingCircle c = shape.boundingCircle();  // a cylinder's is the cylinder itself
    Piece p;
    p.circle = true;
    p.center = c.center_m;
    p.radius = c.radius_m;
    out.push_back(p);
  } else if (shape.kind() == ShapeKind::kPolyline) {
    for (const Polyline::Path& path : static_cast<const Polyline&>(shape).paths()) {
      const std::size_t n = path.points_m.size();
      const std::size_t count = path.closed ? n : (n > 0 ? n - 1 : 0);
      for (std::size_t i = 0; i < count; ++i) {
        Piece p;
        p.corners = {path.points_m[i], path.points_m[(i + 1) % n]};
        out.push_back(std::move(p));
      }
    }
  } else {
    Piece p;
    p.corners = shape.outline();
    out.push_back(std::move(p));
  }
  return out;
}

/// True when the footprint, lying wholly in one region of a polyline (no side crossing a piece),
/// lies in its solid part.
bool insideSolid(const Shape& shape, const Eigen::Vector2d& point) {
  return shape.kind() == ShapeKind::kPolyline && static_cast<const Polyline&>(shape).inside(point);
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

/// The gap between the convex polygon `poly` (world frame) and one piece.
double pieceGap(const Points& poly, const Piece& piece) {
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
  if (insideSolid(shape, poly[0])) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (const Piece& piece : piecesOf(shape)) {
    best = std::min(best, pieceGap(poly, piece));
    if (best <= 0.0) break;
  }
  return best;
}

double Footprint::clearanceM(const Room& room, const Pose2D& pose) const {
  const Eigen::Vector2d at(pose.x_m, pose.y_m);
  if (isDisc()) return room.clearance(at) - disc_radius_m_;
  double best = std::numeric_limits<double>::infinity();
  for (const auto& shape : room.shapes()) {
    // A lower bound from the bounding circles skips the shapes that cannot be the nearest.
    const BoundingCircle bc = shape->boundingCircle();
    if ((bc.center_m - at).norm() - bc.radius_m - bounding_radius_m_ >= best) continue;
    best = std::min(best, gapM(*shape, pose));
  }
  return best;
}

double Footprint::sweptGapM(const Shape& shape, const Pose2D& pose,
                            const Eigen::Vector2d& to) const {
  const Eigen::Vector2d from(pose.x_m, pose.y_m);
  if (isDisc()) return shape.distanceToSegment(from, to) - disc_radius_m_;
  // The region a convex polygon sweeps is the hull of its two places, whose boundary lies on
  // their sides and on the corners' paths: a piece outside the hull is nearest one of them, and
  // a piece that meets it crosses one of them or has a corner inside it.
  Pose2D end = pose;
  end.x_m = to.x();
  end.y_m = to.y();
  double best = std::min(gapM(shape, pose), gapM(shape, end));
  const Eigen::Vector2d move = to - from;
  for (const auto& c : cornersAt(pose)) {
    best = std::min(best, shape.distanceToSegment(c, c + move));
  }
  if (best <= 0.0 || move.isZero()) return best;
  const Points poly = cornersAt(pose);
  for (const Piece& piece : piecesOf(shape)) {
    // A point is swept over when the footprint's start meets the point's path back along -move.
    for (const auto& c : piece.corners) {
      if (polygonSegmentDistance(poly, c - move, c) <= 0.0) return 0.0;
    }
  }
  return best;
}

std::optional<double> Footprint::driveContact(const Shape& shape, const Pose2D& pose,
                                              const Eigen::Vector2d& dir) const {
  const Eigen::Vector2d at(pose.x_m, pose.y_m);
  if (isDisc()) return shape.discContact(at, dir, disc_radius_m_);
  if (touches(shape, pose)) return 0.0;
  const Points poly = cornersAt(pose);
  std::optional<double> best;
  auto keep = [&best](std::optional<double> t) {
    if (t && *t >= 0.0 && (!best || *t < *best)) best = t;
  };
  const std::size_t n = poly.size();
  for (const Piece& piece : piecesOf(shape)) {
    if (piece.circle) {
      // Seen from the robot, the cylinder's centre moves along -dir into the footprint grown by
      // its radius, whose boundary lies on the sides' capsules.
      for (std::size_t i = 0; i < n; ++i) {
        keep(geometry::rayCapsuleEntry(piece.center, -dir, poly[i], poly[(i + 1) % n],
                                       piece.radius));
      }
      continue;
    }
    // Two polygons first meet where a corner of one reaches a side of the other.
    for (const auto& c : poly) {
      for (std::size_t i = 0; i < piece.sides(); ++i) {
        keep(geometry::raySegment(c, dir, piece.a(i), piece.b(i)));
      }
    }
    for (const auto& c : piece.corners) {
      for (std::size_t i = 0; i < n; ++i) {
        keep(geometry::raySegment(c, -dir, poly[i], poly[(i + 1) % n]));
      }
    }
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
  const double sign = angle_rad > 0.0 ? 1.0 : -1.0;
  const double max = std::abs(angle_rad);
  std::optional<double> best;
  auto keep = [&best](std::optional<double> t) {
    if (t && (!best || *t < *best)) best = t;
  };
  const std::size_t n = poly.size();
  for (const Piece& piece : piecesOf(shape)) {
    if (piece.circle) {
      // Seen from the robot, the cylinder's centre turns the other way, on a circle about the
      // pivot, into the footprint grown by its radius: sides moved out, and circles at corners.
      for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector2d a = poly[i], b = poly[(i + 1) % n];
        const Eigen::Vector2d off = outwardNormal(a, b) * piece.radius;
        keep(geometry::arcSegmentAngle(piece.center, pivot, -sign, max, a + off, b + off));
        keep(geometry::arcCircleAngle(piece.center, pivot, -sign, max, a, piece.radius));
      }
      continue;
    }
    // A polyline's piece farther from the pivot than every corner is out of the turn's reach.
    if (piece.corners.size() == 2 &&
        geometry::pointSegmentDistance(pivot, piece.corners[0], piece.corners[1]) >
            bounding_radius_m_) {
      continue;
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
  }
  return best;
}

}  // namespace apfm::sim
