#include "apfm/sim/polyline.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry.h"

namespace apfm::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The ray's parameter interval inside the box [lo, hi] grown by `pad` (nothing when it misses).
bool rayHitsBox(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double pad, double t_max) {
  double t0 = 0.0, t1 = t_max;
  for (int k = 0; k < 2; ++k) {
    const double l = lo[k] - pad, h = hi[k] + pad;
    if (dir[k] == 0.0) {
      if (origin[k] < l || origin[k] > h) return false;
      continue;
    }
    double a = (l - origin[k]) / dir[k], b = (h - origin[k]) / dir[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return false;
  }
  return true;
}

double boxDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  const Eigen::Vector2d d = (lo - p).cwiseMax(p - hi).cwiseMax(0.0);
  return d.norm();
}

}  // namespace

Polyline::Polyline(std::vector<Path> paths) : paths_(std::move(paths)) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(kInf), hi = -lo;
  for (const Path& path : paths_) {
    Bounds b{Eigen::Vector2d::Constant(kInf), Eigen::Vector2d::Constant(-kInf), pieces_.size(), 0};
    const std::size_t n = path.points_m.size();
    const std::size_t count = path.closed ? n : (n > 0 ? n - 1 : 0);
    for (std::size_t i = 0; i < count; ++i) {
      pieces_.push_back({path.points_m[i], path.points_m[(i + 1) % n]});
      closed_piece_.push_back(path.closed);
    }
    for (const Eigen::Vector2d& p : path.points_m) {
      b.lo = b.lo.cwiseMin(p);
      b.hi = b.hi.cwiseMax(p);
    }
    b.last = pieces_.size();
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
    bounds_.push_back(b);
  }
  if (!pieces_.empty()) bounding_ = {(lo + hi) / 2.0, (hi - lo).norm() / 2.0};
}

bool Polyline::inside(const Eigen::Vector2d& p) const {
  // Even-odd rule: count the closed pieces a ray towards +x crosses (half-open in y, so a
  // vertex is counted once).
  bool in = false;
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    if (!closed_piece_[i]) continue;
    const Eigen::Vector2d& a = pieces_[i].a;
    const Eigen::Vector2d& b = pieces_[i].b;
    if ((a.y() > p.y()) == (b.y() > p.y())) continue;
    const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
    if (p.x() < x) in = !in;
  }
  return in;
}

std::optional<double> Polyline::rayDistance(const Eigen::Vector2d& origin,
                                            const Eigen::Vector2d& dir) const {
  std::optional<double> best;
  for (const Bounds& b : bounds_) {
    if (!rayHitsBox(origin, dir, b.lo, b.hi, 0.0, best.value_or(kInf))) continue;
    for (std::size_t i = b.first; i < b.last; ++i) {
      const auto t = geometry::raySegment(origin, dir, pieces_[i].a, pieces_[i].b);
      if (t && (!best || *t < *best)) best = t;
    }
  }
  return best;
}

double Polyline::boundaryDistance(const Eigen::Vector2d& point) const {
  double best = kInf;
  for (const Bounds& b : bounds_) {
    if (boxDistance(point, b.lo, b.hi) >= best) continue;
    for (std::size_t i = b.first; i < b.last; ++i) {
      best = std::min(best, geometry::pointSegmentDistance(point, pieces_[i].a, pieces_[i].b));
    }
  }
  return best;
}

double Polyline::distanceTo(const Eigen::Vector2d& point) const {
  return inside(point) ? 0.0 : boundaryDistance(point);
}

double Polyline::distanceToSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  if (inside(a) || inside(b)) return 0.0;
  double best = kInf;
  const Eigen::Vector2d lo = a.cwiseMin(b), hi = a.cwiseMax(b);
  for (const Bounds& box : bounds_) {
    // The gap between two boxes bounds the gap between anything inside them from below.
    const Eigen::Vector2d gap = (box.lo - hi).cwiseMax(lo - box.hi).cwiseMax(0.0);
    if (gap.norm() >= best) continue;
    for (std::size_t i = box.first; i < box.last; ++i) {
      best = std::min(best, geometry::segmentSegmentDistance(a, b, pieces_[i].a, pieces_[i].b));
    }
  }
  return best;
}

std::optional<double> Polyline::discContact(const Eigen::Vector2d& origin,
                                            const Eigen::Vector2d& dir, double radius_m) const {
  if (distanceTo(origin) < radius_m) return 0.0;
  // Outside the region grown by the radius, the disc first touches a piece's capsule: the
  // region itself is only reached across its boundary.
  std::optional<double> best;
  for (const Bounds& b : bounds_) {
    if (!rayHitsBox(origin, dir, b.lo, b.hi, std::max(radius_m, 0.0), best.value_or(kInf))) {
      continue;
    }
    for (std::size_t i = b.first; i < b.last; ++i) {
      const auto t = radius_m > 0.0
                         ? geometry::rayCapsuleEntry(origin, dir, pieces_[i].a, pieces_[i].b,
                                                     radius_m)
                         : geometry::raySegment(origin, dir, pieces_[i].a, pieces_[i].b);
      if (t && (!best || *t < *best)) best = t;
    }
  }
  return best;
}

nlohmann::json Polyline::toJson() const {
  nlohmann::json paths = nlohmann::json::array();
  for (const Path& path : paths_) {
    nlohmann::json points = nlohmann::json::array();
    for (const Eigen::Vector2d& p : path.points_m) points.push_back({p.x(), p.y()});
    paths.push_back({{"points", std::move(points)}, {"closed", path.closed}});
  }
  return {{"type", "polyline"}, {"paths", std::move(paths)}};
}

std::vector<Eigen::Vector2d> Polyline::outline(int /*circle_points*/) const {
  std::vector<Eigen::Vector2d> out;
  for (const Path& path : paths_) out.insert(out.end(), path.points_m.begin(), path.points_m.end());
  return out;
}

}  // namespace apfm::sim
