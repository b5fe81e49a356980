#include "ftg_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "apfm/angles.h"
#include "apfm/method_registry.h"
#include "methods.h"

namespace apfm {
namespace {

double value(const Parameters& p, const char* name) {
  return methodParameterValue(p, *methodParameterByName(name));
}

}  // namespace

FtgPlanner::FtgPlanner(const Parameters& params)
    : threshold_(params.threshold),
      alpha_(value(params, "ftg_alpha")),
      half_fov_(0.5 * value(params, "ftg_fov_deg") * kPi / 180.0),
      radius_(robotRadiusM(params)) {}

double FtgPlanner::gapCentreRad(double right_rad, double right_m, double left_rad, double left_m) {
  // The paper measures phi1 to the right and phi2 to the left of the heading; with
  // phi1 = -right and phi2 = left, phi1 + phi2 is the gap's width whichever side it lies on.
  const double phi1 = -right_rad, width = left_rad - right_rad;
  const double d1 = right_m, d2 = left_m;
  const double norm = std::sqrt(d1 * d1 + d2 * d2 + 2.0 * d1 * d2 * std::cos(width));
  if (!(norm > 0.0)) return 0.5 * (right_rad + left_rad);
  const double c = std::clamp((d1 + d2 * std::cos(width)) / norm, -1.0, 1.0);
  return std::acos(c) - phi1;
}

void FtgPlanner::plan(const PlannerRequest& request, PlannerCommand& out) {
  const Scan& scan = *request.scan;
  const Parameters& params = *request.params;
  // The view: the paper's field, within what the scan covers.
  double view_lo = -half_fov_, view_hi = half_fov_;
  if (!scan.coversFullCircle() && scan.size() > 0) {
    const double a0 = wrapAngle(scan.angleRad(0)), a1 = wrapAngle(scan.angleRad(scan.size() - 1));
    view_lo = std::max(view_lo, std::min(a0, a1));
    view_hi = std::min(view_hi, std::max(a0, a1));
  }
  blocked_.clear();
  double d_min = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const double r = scan.ranges_m[i];
    if (!std::isfinite(r) || r <= params.robot.lidar_range_min_m || r >= threshold_) continue;
    const double t = wrapAngle(scan.angleRad(i));
    if (t < view_lo || t > view_hi) continue;
    d_min = std::min(d_min, r);
    const double spread = r > radius_ ? std::asin(radius_ / r) : kPi / 2.0;
    blocked_.push_back({t - spread, t + spread, r, r});
  }
  std::sort(blocked_.begin(), blocked_.end(),
            [](const Interval& x, const Interval& y) { return x.lo < y.lo; });
  // Merge overlapping obstacles; a merged border keeps the distance of the obstacle it came from.
  std::vector<Interval> merged;
  for (const Interval& b : blocked_) {
    if (!merged.empty() && b.lo <= merged.back().hi) {
      if (b.hi > merged.back().hi) {
        merged.back().hi = b.hi;
        merged.back().d_hi = b.d_hi;
      }
    } else {
      merged.push_back(b);
    }
  }
  // The gaps between the view's edges and the obstacles.
  double best_width = -1.0, gap = 0.0, gap_width = 0.0;
  double right = view_lo, right_d = threshold_;
  auto gapTo = [&](double left, double left_d) {
    const double width = left - right;
    if (width > best_width && width > 0.0) {
      best_width = width;
      gap = gapCentreRad(right, right_d, left, left_d);
      gap_width = width;
    }
  };
  for (const Interval& m : merged) {
    gapTo(std::min(m.lo, view_hi), m.d_lo);
    if (m.hi > right) {
      right = m.hi;
      right_d = m.d_hi;
    }
  }
  gapTo(view_hi, threshold_);

  const double goal = wrapAngle(request.goal_rad);
  double heading = goal;
  if (std::isfinite(d_min) && best_width > 0.0) {
    const double w = alpha_ / d_min;
    heading = (w * gap + goal) / (w + 1.0);
  } else if (std::isfinite(d_min)) {
    // No gap in view: the longest return (the view is closed; turn towards the most room).
    std::size_t far = 0;
    for (std::size_t i = 0; i < scan.size(); ++i) {
      const double r = scan.ranges_m[i];
      if (std::isfinite(r) && (!std::isfinite(scan.ranges_m[far]) || r > scan.ranges_m[far]))
        far = i;
    }
    heading = wrapAngle(scan.angleRad(far));
  }
  out.velocity = false;
  out.safe_angle_rad = wrapAngle(heading);
  out.has_fields = false;
  out.debug = {{"ftg_gap_deg", gap * 180.0 / kPi},
               {"ftg_gap_width_deg", gap_width * 180.0 / kPi},
               {"ftg_d_min_m", std::isfinite(d_min) ? d_min : -1.0}};
}

std::unique_ptr<MethodPlanner> makeFtgMethod(const Parameters& params) {
  return std::make_unique<FtgPlanner>(params);
}

}  // namespace apfm
