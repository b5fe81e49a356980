#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

// Exact 2D primitives shared by the shapes. Rays are `origin + t * dir` with `dir` a unit vector;
// every distance is in metres. Internal to the library.
namespace apfm::sim::geometry {

/// z of the cross product of two planar vectors.
inline double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// Both ray parameters where the ray meets the circle (entry first), or nothing when it misses
/// or only grazes it.
std::optional<Eigen::Vector2d> rayCircleRoots(const Eigen::Vector2d& origin,
                                              const Eigen::Vector2d& dir,
                                              const Eigen::Vector2d& center, double radius);

/// The smallest t > 0 where the ray meets the circle's boundary.
std::optional<double> rayCircle(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                const Eigen::Vector2d& center, double radius);

/// The smallest t > 0 where the ray meets the closed segment [a, b].
std::optional<double> raySegment(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                 const Eigen::Vector2d& a, const Eigen::Vector2d& b);

/// The smallest t >= 0 where the ray enters the capsule of radius r around [a, b], for an origin
/// outside it.
std::optional<double> rayCapsuleEntry(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                      const Eigen::Vector2d& a, const Eigen::Vector2d& b, double r);

double pointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                            const Eigen::Vector2d& b);

/// True when the closed segments [a1, b1] and [a2, b2] share a point.
bool segmentsIntersect(const Eigen::Vector2d& a1, const Eigen::Vector2d& b1,
                       const Eigen::Vector2d& a2, const Eigen::Vector2d& b2);

double segmentSegmentDistance(const Eigen::Vector2d& a1, const Eigen::Vector2d& b1,
                              const Eigen::Vector2d& a2, const Eigen::Vector2d& b2);

}  // namespace apfm::sim::geometry

namespace apfm::sim::geometry {

/// The smallest phi in [0, max_rad] such that `p` turned by `sign * phi` (sign +1: counter-
/// clockwise) about `pivot` lies on the closed segment [a, b]; nothing when the arc misses it.
std::optional<double> arcSegmentAngle(const Eigen::Vector2d& p, const Eigen::Vector2d& pivot,
                                      double sign, double max_rad, const Eigen::Vector2d& a,
                                      const Eigen::Vector2d& b);

/// The same for the circle of radius `r` about `center` (the arc meets its boundary).
std::optional<double> arcCircleAngle(const Eigen::Vector2d& p, const Eigen::Vector2d& pivot,
                                     double sign, double max_rad, const Eigen::Vector2d& center,
                                     double r);

/// True when `p` is inside or on the convex counter-clockwise polygon.
bool insideConvex(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p);

}  // namespace apfm::sim::geometry
