#include "apfm/bench/room_scans.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <random>

#include "apfm/angles.h"

namespace apfm::bench {
namespace {

constexpr int kSectors = 12;  // 30 deg each: room for a dozen disjoint obstacles

// Distance from (x, y) inside a width x height box centred on the origin to its wall along
// direction phi.
double wallDistance(double x, double y, double phi, double width, double height) {
  const double c = std::cos(phi), s = std::sin(phi);
  double t = INFINITY;
  if (c > 1e-12) t = std::min(t, (width / 2 - x) / c);
  if (c < -1e-12) t = std::min(t, (-width / 2 - x) / c);
  if (s > 1e-12) t = std::min(t, (height / 2 - y) / s);
  if (s < -1e-12) t = std::min(t, (-height / 2 - y) / s);
  return t;
}

}  // namespace

std::vector<Scan> makeRoomScans(std::size_t count, std::uint64_t seed, const Parameters& params,
                                int max_obstacles) {
  SyntheticScanOptions options;
  options.max_obstacles = max_obstacles;
  return makeSyntheticScans(count, seed, params, options);
}

std::vector<Scan> makeSyntheticScans(std::size_t count, std::uint64_t seed,
                                     const Parameters& params,
                                     const SyntheticScanOptions& options) {
  const std::size_t beam_count = options.beams;
  const bool full_circle = options.fov_deg >= 360.0;
  const double increment_deg = full_circle ? 360.0 / static_cast<double>(beam_count)
                                           : options.fov_deg / static_cast<double>(beam_count - 1);
  const double angle_min_deg = full_circle ? -180.0 + increment_deg : -options.fov_deg / 2.0;
  // Beams per sector: the paper's 30, and the obstacles' 3..25 beams of it scaled alike.
  const std::size_t per_sector = beam_count / kSectors;
  const int max_obstacles = options.max_obstacles;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> side(4.0, 10.0), unit(0.0, 1.0), noise(-0.02, 0.02);
  std::vector<Scan> scans;
  scans.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    Scan scan;
    scan.angle_min_rad = degToRad(angle_min_deg);
    scan.increment_rad = degToRad(increment_deg);
    scan.range_max_m = params.range_max;
    if (options.uniform_ranges) {
      scan.ranges_m.resize(beam_count);
      // (0, range_max]: a reading of exactly 0 would be "no return".
      for (double& r : scan.ranges_m) r = params.range_max * (1.0 - unit(rng));
      scans.push_back(std::move(scan));
      continue;
    }
    const double width = side(rng), height = side(rng);
    // Keep the robot clear of the walls so that only the obstacles come below the threshold.
    const double margin = params.threshold + 0.1;
    const double x = (unit(rng) - 0.5) * std::max(0.0, width - 2 * margin);
    const double y = (unit(rng) - 0.5) * std::max(0.0, height - 2 * margin);
    const double yaw = (unit(rng) - 0.5) * 2 * kPi;
    scan.ranges_m.resize(beam_count);
    for (std::size_t i = 0; i < beam_count; ++i) {
      const double r = wallDistance(x, y, yaw + scan.angleRad(i), width, height) + noise(rng);
      scan.ranges_m[i] = r <= params.range_max ? r : NAN;
    }
    const int obstacles = static_cast<int>(k % static_cast<std::size_t>(max_obstacles + 1));
    std::array<int, kSectors> sectors;
    std::iota(sectors.begin(), sectors.end(), 0);
    std::shuffle(sectors.begin(), sectors.end(), rng);
    for (int o = 0; o < std::min(obstacles, kSectors); ++o) {
      // 3..25 of the sector's 30 (scaled), a gap on each side.
      const std::size_t beams = std::max<std::size_t>(1, (3 + rng() % 23) * per_sector / 30);
      const std::size_t first =
          static_cast<std::size_t>(sectors[o]) * per_sector + 1 + rng() % (per_sector - 1 - beams);
      const double distance = 0.3 + 0.6 * unit(rng);
      for (std::size_t j = 0; j < beams; ++j) {
        scan.ranges_m[first + j] = std::min(distance + noise(rng), params.threshold * 0.99);
      }
    }
    scans.push_back(std::move(scan));
  }
  return scans;
}

}  // namespace apfm::bench
