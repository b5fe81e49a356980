#include "apfm/bench/raycast_rooms.h"

#include <cmath>
#include <memory>

#include "apfm/angles.h"
#include "apfm/sim/box.h"
#include "apfm/sim/cylinder.h"

namespace apfm::bench {
namespace {

// SplitMix64 (the same numbers on every machine, unlike the std distributions).
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  double uniform(double lo, double hi) {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return lo + (hi - lo) * static_cast<double>(z >> 11) * 0x1.0p-53;
  }

 private:
  std::uint64_t state_;
};

constexpr double kAreaPerObstacleM2 = 1.4;

}  // namespace

sim::Room makeRaycastRoom(int shapes, std::uint64_t seed) {
  const int obstacles = std::max(0, shapes - 4);
  const double side = std::max(4.0, std::sqrt(kAreaPerObstacleM2 * obstacles));
  Random rng(seed);
  sim::Room room;
  room.setWalls(sim::RoomWalls{side, side});
  const double h = side / 2.0 - 0.4;
  for (int i = 0; i < obstacles; ++i) {
    const Eigen::Vector2d c(rng.uniform(-h, h), rng.uniform(-h, h));
    const double size = rng.uniform(0.1, 0.35);
    if (i % 2 == 0) {
      room.addObstacle(std::make_shared<sim::Cylinder>(c, size));
    } else {
      room.addObstacle(std::make_shared<sim::Box>(c, 2 * size, 1.5 * size, rng.uniform(-kPi, kPi)));
    }
  }
  return room;
}

std::vector<Pose2D> makeRaycastPoses(const sim::Room& room, std::size_t count, std::uint64_t seed) {
  Random rng(seed ^ 0x5DEECE66Dull);
  const double hx = room.walls() ? room.walls()->width_m / 2.0 : 5.0;
  const double hy = room.walls() ? room.walls()->height_m / 2.0 : 5.0;
  std::vector<Pose2D> poses;
  for (int tries = 0; poses.size() < count && tries < 1000000; ++tries) {
    const Eigen::Vector2d p(rng.uniform(-hx, hx), rng.uniform(-hy, hy));
    const double yaw = rng.uniform(-kPi, kPi);
    if (room.insideWalls(p) && room.clearance(p) > 0.15) poses.push_back({p.x(), p.y(), yaw});
  }
  return poses;
}

}  // namespace apfm::bench
