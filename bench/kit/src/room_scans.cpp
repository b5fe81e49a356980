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
constexpr std::size_t kBeams = 360;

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
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> side(4.0, 10.0), unit(0.0, 1.0), noise(-0.02, 0.02);
  std::vector<Scan> scans;
  scans.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    Scan scan;
    scan.angle_min_rad = degToRad(-179.0);
    scan.increment_rad = degToRad(1.0);
    scan.range_max_m = params.range_max;
    const double width = side(rng), height = side(rng);
    // Keep the robot clear of the walls so that only the obstacles come below the threshold.
    const double margin = params.threshold + 0.1;
    const double x = (unit(rng) - 0.5) * std::max(0.0, width - 2 * margin);
    const double y = (unit(rng) - 0.5) * std::max(0.0, height - 2 * margin);
    const double yaw = (unit(rng) - 0.5) * 2 * kPi;
    scan.ranges_m.resize(kBeams);
    for (std::size_t i = 0; i < kBeams; ++i) {
      const double r = wallDistance(x, y, yaw + scan.angleRad(i), width, height) + noise(rng);
      scan.ranges_m[i] = r <= params.range_max ? r : NAN;
    }
    const int obstacles = static_cast<int>(k % static_cast<std::size_t>(max_obstacles + 1));
    std::array<int, kSectors> sectors;
    std::iota(sectors.begin(), sectors.end(), 0);
    std::shuffle(sectors.begin(), sectors.end(), rng);
    for (int o = 0; o < std::min(obstacles, kSectors); ++o) {
      const std::size_t beams = 3 + rng() % 23;  // 3..25 of the sector's 30, a gap on each side
      const std::size_t first =
          static_cast<std::size_t>(sectors[o]) * 30 + 1 + rng() % (29 - beams);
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
