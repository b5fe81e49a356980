#include "apfm/sim/lidar.h"

#include <cmath>
#include <limits>

#include "apfm/angles.h"

namespace apfm::sim {

Lidar::Lidar(const Parameters& params)
    : angle_min_rad_(degToRad(params.lidar_angle_min_deg)),
      increment_rad_(degToRad(params.lidar_increment_deg)),
      beams_(params.lidar_beams),
      range_max_m_(params.range_max),
      range_min_m_(params.robot.lidar_range_min_m),
      noise_sigma_m_(params.lidar_noise_sigma),
      dropout_(params.lidar_dropout),
      rng_(params.seed) {}

std::optional<double> Lidar::castRay(const Room& room, const Eigen::Vector2d& origin,
                                     const Eigen::Vector2d& dir) {
  std::optional<double> best;
  for (const auto& shape : room.shapes()) {
    // Broad phase: a ray that passes the bounding circle, or points away from it, cannot hit.
    const BoundingCircle bc = shape->boundingCircle();
    const Eigen::Vector2d f = bc.center_m - origin;
    const double along = f.dot(dir);
    const double across2 = f.squaredNorm() - along * along;
    const double r2 = bc.radius_m * bc.radius_m;
    if (across2 > r2 * (1.0 + 1e-12) + 1e-18) continue;
    if (along < -bc.radius_m * (1.0 + 1e-12)) continue;
    if (best && along - bc.radius_m > *best) continue;
    const auto t = shape->rayDistance(origin, dir);
    if (t && (!best || *t < *best)) best = t;
  }
  return best;
}

// The standard library's distributions are implementation-defined; these two are not, so a seed
// gives the same noise with every compiler.
double Lidar::uniform() {
  return static_cast<double>(rng_() >> 11) * 0x1.0p-53;  // [0, 1), 53 random bits
}

double Lidar::standardNormal() {
  if (spare_normal_) {
    const double v = *spare_normal_;
    spare_normal_.reset();
    return v;
  }
  const double u1 = 1.0 - uniform();  // (0, 1]: the logarithm stays finite
  const double u2 = uniform();
  const double radius = std::sqrt(-2.0 * std::log(u1));
  spare_normal_ = radius * std::sin(2.0 * kPi * u2);
  return radius * std::cos(2.0 * kPi * u2);
}

template <typename Nearest>
Scan Lidar::sweep(const Pose2D& pose_world, Nearest nearest) {
  Scan scan;
  scan.angle_min_rad = angle_min_rad_;
  scan.increment_rad = increment_rad_;
  scan.range_max_m = range_max_m_;
  scan.ranges_m.resize(static_cast<std::size_t>(beams_));
  const Eigen::Vector2d origin(pose_world.x_m, pose_world.y_m);
  const bool noisy = noise_sigma_m_ > 0.0 || dropout_ > 0.0;
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const double a = pose_world.yaw_rad + scan.angleRad(i);
    const auto t = nearest(i, origin, Eigen::Vector2d(std::cos(a), std::sin(a)));
    double r = t && *t <= range_max_m_ && *t >= range_min_m_
                   ? *t
                   : std::numeric_limits<double>::quiet_NaN();
    if (noisy) {
      // Both draws happen for every beam so that one beam's outcome never shifts the others.
      const bool dropped = uniform() < dropout_;
      const double n = standardNormal() * noise_sigma_m_;
      if (dropped) {
        r = std::numeric_limits<double>::quiet_NaN();
      } else if (!std::isnan(r)) {
        r += n;
      }
    }
    scan.ranges_m[i] = r;
  }
  return scan;
}

Scan Lidar::scan(const Room& room, const Pose2D& pose_world) {
  const auto& shapes = room.shapes();
  broad_phase_.build(shapes, Eigen::Vector2d(pose_world.x_m, pose_world.y_m),
                     pose_world.yaw_rad + angle_min_rad_, increment_rad_, beams_, range_max_m_);
  return sweep(pose_world,
               [&](std::size_t i, const Eigen::Vector2d& origin, const Eigen::Vector2d& dir) {
                 const auto candidates = broad_phase_.candidates(i);
                 const auto cutoffs = broad_phase_.cutoffsM(i);
                 std::optional<double> best;
                 for (std::size_t k = 0; k < candidates.size(); ++k) {
                   if (best && cutoffs[k] > *best) break;  // every later candidate is farther still
                   const auto t = shapes[candidates[k]]->rayDistance(origin, dir);
                   if (t && (!best || *t < *best)) best = t;
                 }
                 return best;
               });
}

Scan Lidar::scanEveryShape(const Room& room, const Pose2D& pose_world) {
  return sweep(pose_world,
               [&](std::size_t, const Eigen::Vector2d& origin, const Eigen::Vector2d& dir) {
                 std::optional<double> best;
                 for (const auto& shape : room.shapes()) {
                   const auto t = shape->rayDistance(origin, dir);
                   if (t && (!best || *t < *best)) best = t;
                 }
                 return best;
               });
}

}  // namespace apfm::sim
