#include "apfm/obstacle_detector.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "apfm/angles.h"
#include "hot_loop.h"

namespace apfm {
namespace {

// tan(width / 2), from the memo when it has it (the width depends on the count alone).
double tanHalf(double width_rad, std::size_t count, std::vector<double>* memo) {
  if (!memo) return std::tan(width_rad / 2.0);
  if (memo->size() <= count) memo->resize(count + 1, NAN);
  double& t = (*memo)[count];
  if (std::isnan(t)) t = std::tan(width_rad / 2.0);
  return t;
}

Obstacle makeObstacle(const Scan& scan, const std::vector<double>& cleaned_m, std::size_t first,
                      std::size_t count, double robot_width_m, std::vector<double>* tan_memo) {
  const std::size_t n = cleaned_m.size();
  Obstacle o;
  o.first_beam = first;
  o.count = count;
  o.width_rad = static_cast<double>(count) * std::abs(scan.increment_rad);
  o.center_rad = wrapAngle(scan.angle_min_rad +
                           (static_cast<double>(first) + (static_cast<double>(count) - 1.0) / 2.0) *
                               scan.increment_rad);
  // A wrapped run continues at beam 0; two plain loops sum in the same order as one modular one
  // without a division a beam.
  double sum = 0.0;
  const std::size_t tail = std::min(count, n - first);
  for (std::size_t j = first; j < first + tail; ++j) sum += cleaned_m[j];
  for (std::size_t j = 0; j < count - tail; ++j) sum += cleaned_m[j];
  o.distance_m = sum / static_cast<double>(count);
  // Enlarging by the robot's radius: the obstacle's half-width seen from the robot grows by the
  // angle under which the robot's radius appears at the obstacle's distance.
  if (o.width_rad < kPi) {
    // The spec's atan2(y, d) with d > 0 (cleaned readings are positive) is atan(y / d), which
    // glibc computes in about two thirds of the time; the two differ by an ulp at most.
    o.sigma_rad =
        std::atan((o.distance_m * tanHalf(o.width_rad, count, tan_memo) + robot_width_m / 2.0) /
                  o.distance_m);
  } else {
    o.sigma_rad = o.width_rad / 2.0;
  }
  return o;
}

// mask[i] = 1 where beam i is blocked (r < threshold), else 0.
APFM_HOT_LOOP void markBlocked(const std::vector<double>& cleaned_m, double threshold,
                               unsigned char* mask) {
  const std::size_t n = cleaned_m.size();
  const double* r = cleaned_m.data();
#pragma omp simd
  for (std::size_t i = 0; i < n; ++i) mask[i] = r[i] < threshold ? 1 : 0;
}

}  // namespace

std::vector<Obstacle> detectObstacles(const Scan& scan, const std::vector<double>& cleaned_m,
                                      const Parameters& params) {
  std::vector<Obstacle> out;
  detectObstacles(scan, cleaned_m, params, out);
  return out;
}

void detectObstacles(const Scan& scan, const std::vector<double>& cleaned_m,
                     const Parameters& params, std::vector<Obstacle>& out,
                     std::vector<double>* tan_half_width) {
  out.clear();
  const std::size_t n = cleaned_m.size();
  if (n == 0) return;
  // One byte a beam, 1 where blocked: the runs' ends are then found by memchr, which the C
  // library vectorizes.
  thread_local std::vector<unsigned char> mask;
  mask.resize(n);
  markBlocked(cleaned_m, params.threshold, mask.data());
  auto blocked = [&](std::size_t i) { return mask[i] != 0; };
  auto find = [&](std::size_t from, unsigned char value) -> std::size_t {
    const void* at = from < n ? std::memchr(mask.data() + from, value, n - from) : nullptr;
    return at ? static_cast<std::size_t>(static_cast<const unsigned char*>(at) - mask.data()) : n;
  };

  const std::size_t all = find(0, 0);
  if (all == n) {
    out.push_back(makeObstacle(scan, cleaned_m, 0, n, params.robot_width, tan_half_width));
    return;
  }

  // A run touching both ends of a full circle is one obstacle that starts in the tail.
  const bool wraps = scan.coversFullCircle() && blocked(0) && blocked(n - 1);
  std::size_t head = 0;  // beams of the run at index 0 that belong to the wrapped obstacle
  if (wraps) head = all;

  std::size_t i = head;
  while (i < n) {
    const std::size_t start = find(i, 1);
    if (start == n) break;
    i = find(start, 0);
    std::size_t count = i - start;
    if (wraps && i == n) count += head;
    out.push_back(makeObstacle(scan, cleaned_m, start, count, params.robot_width, tan_half_width));
  }
}

double obstacleAmplitude(double range_max_m, double distance_m, const Kernel& kernel) {
  return (range_max_m - distance_m) / kernel.edgeValue();
}

std::size_t selectSafeBeam(const std::vector<double>& total, const std::vector<double>& angles_rad,
                           double goal_rad) {
  const std::size_t n = total.size();
  if (n == 0) return 0;
  double min_total = total[0];
  for (std::size_t i = 1; i < n; ++i) min_total = std::min(min_total, total[i]);
  return selectSafeBeam(total, angles_rad, goal_rad, min_total);
}

APFM_HOT_LOOP std::size_t selectSafeBeam(const std::vector<double>& total,
                                         const std::vector<double>& angles_rad, double goal_rad,
                                         double min_total, std::span<const double> chunk_min,
                                         std::size_t chunk) {
  const std::size_t n = total.size();
  if (n == 0) return 0;
  const double limit = min_total + 1e-9 * std::max(1.0, std::abs(min_total));
  const double* t = total.data();
  std::size_t best = n;
  double best_dist = 0.0;
  auto consider = [&](std::size_t i) {
    if (!(t[i] <= limit)) return;
    const double dist = std::abs(wrapAngle(angles_rad[i] - goal_rad));
    if (best == n || dist < best_dist - 1e-9) {
      best = i;
      best_dist = dist;
    }
  };
  if (!chunk_min.empty() && chunk > 0) {
    for (std::size_t k = 0; k < chunk_min.size(); ++k) {
      if (!(chunk_min[k] <= limit)) continue;
      for (std::size_t i = k * chunk; i < std::min(n, (k + 1) * chunk); ++i) consider(i);
    }
    return best == n ? 0 : best;
  }
  // Ties are few: a vector test per chunk of beams finds the chunks that hold any.
  constexpr std::size_t kChunk = 16;
  std::size_t i = 0;
  for (; i + kChunk <= n; i += kChunk) {
    int hits = 0;
#pragma omp simd reduction(+ : hits)
    for (std::size_t l = 0; l < kChunk; ++l) hits += t[i + l] <= limit;
    if (hits == 0) continue;
    for (std::size_t l = 0; l < kChunk; ++l) consider(i + l);
  }
  for (; i < n; ++i) consider(i);
  return best == n ? 0 : best;
}

}  // namespace apfm
