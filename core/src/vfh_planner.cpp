#include "vfh_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "apfm/angles.h"
#include "apfm/method_registry.h"
#include "methods.h"

namespace apfm {
namespace {

constexpr double kDegToRad = kPi / 180.0;

double value(const Parameters& p, const char* name) {
  return methodParameterValue(p, *methodParameterByName(name));
}

// Sectors apart, the short way round.
int sectorDistance(int a, int b, int n) {
  const int d = std::abs(a - b) % n;
  return std::min(d, n - d);
}

}  // namespace

VfhPlanner::VfhPlanner(const Parameters& params)
    : cell_(value(params, "vfh_cell_size")),
      sector_(value(params, "vfh_sector_deg") * kDegToRad),
      safety_(value(params, "vfh_safety")),
      low_(value(params, "vfh_threshold_low")),
      high_(value(params, "vfh_threshold_high")),
      mu1_(value(params, "vfh_mu1")),
      mu2_(value(params, "vfh_mu2")),
      mu3_(value(params, "vfh_mu3")),
      window_(static_cast<int>(value(params, "vfh_window_cells"))),
      wide_(static_cast<int>(value(params, "vfh_wide_sectors"))),
      radius_(robotRadiusM(params)) {
  const int n = std::max(1, static_cast<int>(std::lround(2.0 * kPi / sector_)));
  sector_ = 2.0 * kPi / n;
  primary_.assign(static_cast<std::size_t>(n), 0.0);
  blocked_.assign(static_cast<std::size_t>(n), 0);
}

void VfhPlanner::plan(const PlannerRequest& request, PlannerCommand& out) {
  const Scan& scan = *request.scan;
  const Parameters& params = *request.params;
  const int n = static_cast<int>(primary_.size());
  const int half = window_ / 2;
  const double d_max = half * cell_;
  const double a = 2.0, b = 1.0 / (d_max * d_max);
  const double r_rs = radius_ + safety_;

  // The active window: occupied cells, the robot's origin in the centre cell.
  occupied_.assign(static_cast<std::size_t>(window_) * window_, 0);
  const double range_max = scan.range_max_m.value_or(params.range_max);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const double r = scan.ranges_m[i];
    if (!std::isfinite(r) || r <= params.robot.lidar_range_min_m || r >= range_max) continue;
    const double t = scan.angleRad(i);
    const double x = params.robot.lidar_x_m + r * std::cos(t);
    const double y = params.robot.lidar_y_m + r * std::sin(t);
    const long cx = std::lround(x / cell_) + half, cy = std::lround(y / cell_) + half;
    if (cx < 0 || cy < 0 || cx >= window_ || cy >= window_) continue;
    occupied_[static_cast<std::size_t>(cy * window_ + cx)] = 1;
  }
  std::fill(primary_.begin(), primary_.end(), 0.0);
  for (int cy = 0; cy < window_; ++cy) {
    for (int cx = 0; cx < window_; ++cx) {
      if (!occupied_[static_cast<std::size_t>(cy * window_ + cx)]) continue;
      const double x = (cx - half) * cell_, y = (cy - half) * cell_;
      const double d = std::hypot(x, y);
      if (d > d_max) continue;
      const double m = a - b * d * d;  // c = 1
      const double beta = std::atan2(y, x);
      const double gamma = d > r_rs ? std::asin(r_rs / d) : kPi / 2.0;
      const int k_lo = static_cast<int>(std::ceil((beta - gamma) / sector_));
      const int k_hi = static_cast<int>(std::floor((beta + gamma) / sector_));
      for (int k = k_lo; k <= k_hi && k < k_lo + n; ++k) primary_[((k % n) + n) % n] += m;
    }
  }
  // Binary histogram with hysteresis; sectors outside the scan's view are blocked.
  const bool full = scan.coversFullCircle();
  const double lo = std::min(scan.angleRad(0), scan.angleRad(scan.size() - 1));
  const double hi = std::max(scan.angleRad(0), scan.angleRad(scan.size() - 1));
  for (int k = 0; k < n; ++k) {
    char& bk = blocked_[static_cast<std::size_t>(k)];
    if (primary_[static_cast<std::size_t>(k)] > high_) bk = 1;
    if (primary_[static_cast<std::size_t>(k)] < low_) bk = 0;
    const double angle = wrapAngle(k * sector_);
    if (!full && (angle < lo - 1e-9 || angle > hi + 1e-9)) bk = 1;
  }

  const int k_goal = static_cast<int>(std::lround(wrapAngle(request.goal_rad) / sector_));
  const int k_prev =
      has_previous_ ? static_cast<int>(std::lround(
                          wrapAngle(previous_world_rad_ - request.pose_world.yaw_rad) / sector_))
                    : k_goal;
  const auto norm = [n](int k) { return ((k % n) + n) % n; };
  double best_cost = std::numeric_limits<double>::infinity();
  int best = -1, valleys = 0;
  const auto consider = [&](int c) {
    c = norm(c);
    const double cost = mu1_ * sectorDistance(c, norm(k_goal), n) + mu2_ * sectorDistance(c, 0, n) +
                        mu3_ * sectorDistance(c, norm(k_prev), n);
    if (cost < best_cost) {
      best_cost = cost;
      best = c;
    }
  };
  // Valleys: runs of free sectors, walked from a blocked sector so that none is split.
  int start_at = -1;
  for (int k = 0; k < n; ++k) {
    if (blocked_[static_cast<std::size_t>(k)]) start_at = k;
  }
  if (start_at < 0) {
    consider(k_goal);  // nothing blocked: the goal itself
    valleys = 1;
  } else {
    for (int i = 1; i <= n; ++i) {
      const int k = start_at + i;
      if (blocked_[static_cast<std::size_t>(norm(k))]) continue;
      int end = k;  // the valley is k .. end (unwrapped indices)
      while (end + 1 < start_at + n && !blocked_[static_cast<std::size_t>(norm(end + 1))]) ++end;
      ++valleys;
      const int width = end - k + 1;
      if (width <= wide_) {
        consider((k + end) / 2);
      } else {
        consider(k + wide_ / 2);
        consider(end - wide_ / 2);
        for (int g = k; g <= end; ++g) {
          if (norm(g) == norm(k_goal)) consider(g);
        }
      }
      i = end - start_at;
    }
  }
  if (best < 0) {
    // Every sector blocked: the least dense one.
    best = static_cast<int>(std::min_element(primary_.begin(), primary_.end()) - primary_.begin());
  }
  out.velocity = false;
  out.safe_angle_rad = wrapAngle(best * sector_);
  out.has_fields = false;
  previous_world_rad_ = wrapAngle(request.pose_world.yaw_rad + out.safe_angle_rad);
  has_previous_ = true;
  out.debug = {{"vfh_valleys", static_cast<double>(valleys)},
               {"vfh_cost", std::isfinite(best_cost) ? best_cost : -1.0},
               {"vfh_density_ahead", primary_[0]}};
}

std::unique_ptr<MethodPlanner> makeVfhMethod(const Parameters& params) {
  return std::make_unique<VfhPlanner>(params);
}

}  // namespace apfm
