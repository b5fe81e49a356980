#include "geometry.h"

#include <algorithm>
#include <cmath>

namespace apfm::sim::geometry {

std::optional<Eigen::Vector2d> rayCircleRoots(const Eigen::Vector2d& origin,
                                              const Eigen::Vector2d& dir,
                                              const Eigen::Vector2d& center, double radius) {
  const Eigen::Vector2d f = origin - center;
  const double b = f.dot(dir);
  const double c = f.squaredNorm() - radius * radius;
  const double disc = b * b - c;
  if (!(disc > 0.0)) return std::nullopt;
  // The textbook -b +- sqrt form cancels when the origin is near the circle; the product of the
  // roots is c, so the small root follows from the large one without cancellation.
  const double sq = std::sqrt(disc);
  const double q = b > 0.0 ? -b - sq : -b + sq;
  double t1 = q;
  double t2 = q != 0.0 ? c / q : -q;
  if (t1 > t2) std::swap(t1, t2);
  return Eigen::Vector2d(t1, t2);
}

std::optional<double> rayCircle(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                const Eigen::Vector2d& center, double radius) {
  const auto roots = rayCircleRoots(origin, dir, center, radius);
  if (!roots) return std::nullopt;
  if ((*roots)[0] > 0.0) return (*roots)[0];
  if ((*roots)[1] > 0.0) return (*roots)[1];
  return std::nullopt;
}

std::optional<double> raySegment(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                 const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d e = b - a;
  const Eigen::Vector2d w = a - origin;
  const double denom = cross(dir, e);
  if (denom == 0.0) {
    // Parallel: only a collinear segment is met, first at its nearer end ahead of the origin.
    if (cross(w, dir) != 0.0) return std::nullopt;
    const double ta = w.dot(dir);
    const double tb = (b - origin).dot(dir);
    const double lo = std::min(ta, tb);
    const double hi = std::max(ta, tb);
    if (lo > 0.0) return lo;
    if (hi > 0.0) return hi;
    return std::nullopt;
  }
  const double t = cross(w, e) / denom;
  const double u = cross(w, dir) / denom;
  if (t > 0.0 && u >= 0.0 && u <= 1.0) return t;
  return std::nullopt;
}

std::optional<double> rayCapsuleEntry(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                      const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                      double r) {
  // The boundary of the capsule lies on its two end circles and its two long sides. Every piece
  // is inside the closed capsule, so for an origin outside it the first piece the ray meets is
  // met at the entry point.
  std::optional<double> best;
  auto consider = [&best](std::optional<double> t) {
    if (t && *t >= 0.0 && (!best || *t < *best)) best = t;
  };
  for (const Eigen::Vector2d& c : {a, b}) {
    const auto roots = rayCircleRoots(origin, dir, c, r);
    if (roots && (*roots)[1] >= 0.0) consider(std::max((*roots)[0], 0.0));
  }
  const Eigen::Vector2d e = b - a;
  const double len = e.norm();
  if (len > 0.0) {
    const Eigen::Vector2d n = Eigen::Vector2d(-e.y(), e.x()) * (r / len);
    consider(raySegment(origin, dir, a + n, b + n));
    consider(raySegment(origin, dir, a - n, b - n));
  }
  return best;
}

double pointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                            const Eigen::Vector2d& b) {
  const Eigen::Vector2d e = b - a;
  const double len2 = e.squaredNorm();
  if (len2 == 0.0) return (p - a).norm();
  const double u = std::clamp((p - a).dot(e) / len2, 0.0, 1.0);
  return (p - (a + u * e)).norm();
}

namespace {

int orientation(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const double v = cross(b - a, c - a);
  return (v > 0.0) - (v < 0.0);
}

bool onSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  return p.x() >= std::min(a.x(), b.x()) && p.x() <= std::max(a.x(), b.x()) &&
         p.y() >= std::min(a.y(), b.y()) && p.y() <= std::max(a.y(), b.y());
}

}  // namespace

bool segmentsIntersect(const Eigen::Vector2d& a1, const Eigen::Vector2d& b1,
                       const Eigen::Vector2d& a2, const Eigen::Vector2d& b2) {
  const int o1 = orientation(a1, b1, a2);
  const int o2 = orientation(a1, b1, b2);
  const int o3 = orientation(a2, b2, a1);
  const int o4 = orientation(a2, b2, b1);
  if (o1 != o2 && o3 != o4) return true;
  return (o1 == 0 && onSegment(a1, b1, a2)) || (o2 == 0 && onSegment(a1, b1, b2)) ||
         (o3 == 0 && onSegment(a2, b2, a1)) || (o4 == 0 && onSegment(a2, b2, b1));
}

double segmentSegmentDistance(const Eigen::Vector2d& a1, const Eigen::Vector2d& b1,
                              const Eigen::Vector2d& a2, const Eigen::Vector2d& b2) {
  if (segmentsIntersect(a1, b1, a2, b2)) return 0.0;
  return std::min({pointSegmentDistance(a1, a2, b2), pointSegmentDistance(b1, a2, b2),
                   pointSegmentDistance(a2, a1, b1), pointSegmentDistance(b2, a1, b1)});
}

}  // namespace apfm::sim::geometry

namespace apfm::sim::geometry {
namespace {

/// The angle from `from` to `to` (both about the origin) turning in the direction `sign`, in
/// [0, 2 pi).
double sweepAngle(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double sign) {
  double a = std::atan2(cross(from, to), from.dot(to)) * sign;
  if (a < 0.0) a += 2.0 * 3.14159265358979323846;
  return a;
}

void keepSmallest(std::optional<double>& best, double phi, double max_rad) {
  if (phi <= max_rad && (!best || phi < *best)) best = phi;
}

}  // namespace

std::optional<double> arcSegmentAngle(const Eigen::Vector2d& p, const Eigen::Vector2d& pivot,
                                      double sign, double max_rad, const Eigen::Vector2d& a,
                                      const Eigen::Vector2d& b) {
  // Points a + u (b - a), u in [0, 1], at the arc's radius from the pivot: a quadratic in u.
  const Eigen::Vector2d from = p - pivot;
  const double rho2 = from.squaredNorm();
  const Eigen::Vector2d e = b - a;
  const Eigen::Vector2d f = a - pivot;
  const double qa = e.squaredNorm();
  std::optional<double> best;
  if (qa == 0.0) {
    if (std::abs(f.squaredNorm() - rho2) <= 1e-18)
      keepSmallest(best, sweepAngle(from, f, sign), max_rad);
    return best;
  }
  const double qb = f.dot(e);
  const double qc = f.squaredNorm() - rho2;
  const double disc = qb * qb - qa * qc;
  if (disc < 0.0) return best;
  const double sq = std::sqrt(disc);
  for (const double u : {(-qb - sq) / qa, (-qb + sq) / qa}) {
    if (u < 0.0 || u > 1.0) continue;
    keepSmallest(best, sweepAngle(from, f + u * e, sign), max_rad);
  }
  return best;
}

std::optional<double> arcCircleAngle(const Eigen::Vector2d& p, const Eigen::Vector2d& pivot,
                                     double sign, double max_rad, const Eigen::Vector2d& center,
                                     double r) {
  const Eigen::Vector2d from = p - pivot;
  const double rho = from.norm();
  const Eigen::Vector2d k = center - pivot;
  const double d = k.norm();
  if (d == 0.0 || d > rho + r || d < std::abs(rho - r)) return std::nullopt;
  // The two intersection points of the circles |x| = rho and |x - k| = r.
  const double along = (rho * rho - r * r + d * d) / (2.0 * d);
  const double h = std::sqrt(std::max(0.0, rho * rho - along * along));
  const Eigen::Vector2d u = k / d;
  const Eigen::Vector2d n(-u.y(), u.x());
  std::optional<double> best;
  for (const double s : {-1.0, 1.0}) {
    keepSmallest(best, sweepAngle(from, along * u + s * h * n, sign), max_rad);
  }
  return best;
}

bool insideConvex(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  const std::size_t n = polygon.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i) {
    if (cross(polygon[(i + 1) % n] - polygon[i], p - polygon[i]) < 0.0) return false;
  }
  return true;
}

}  // namespace apfm::sim::geometry
