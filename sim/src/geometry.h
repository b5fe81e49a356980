#pragma once

#include <Eigen/Core>
#include <optional>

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
