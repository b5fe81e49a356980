#include "apfm/eval/room_generator.h"

#include <cmath>
#include <cstdio>
#include <deque>
#include <memory>

#include "apfm/angles.h"
#include "apfm/error.h"
#include "apfm/sim/box.h"
#include "apfm/sim/cylinder.h"
#include "apfm/sim/footprint.h"

namespace apfm::eval {
namespace {

struct Level {
  const char* name;
  double width_m, height_m;
  int min_obstacles, max_obstacles;
  double min_gap_m;
  double min_size_m, max_size_m;       // cylinder radius or half the box side
  int min_moving = 0, max_moving = 0;  // moving cylinders on top of the standing obstacles
};

// "mixed" takes the first three in turn; dynamic is medium with moving cylinders.
const Level kLevels[] = {
    {"easy", 6.0, 4.0, 3, 6, 0.8, 0.15, 0.35},
    {"medium", 7.0, 5.0, 8, 12, 0.5, 0.15, 0.4},
    {"hard", 8.0, 5.0, 16, 22, 0.3, 0.15, 0.45},
    {"dynamic", 7.0, 5.0, 8, 12, 0.5, 0.15, 0.4, 2, 4},
};

// The moving cylinders: radius, and speed about the robot's 0.1 m/s.
constexpr double kMovingMinRadiusM = 0.15, kMovingMaxRadiusM = 0.3;
constexpr double kMovingMinSpeedMps = 0.05, kMovingMaxSpeedMps = 0.2;

// SplitMix64: a tiny generator whose output is the same everywhere, unlike std distributions.
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53;
  }
  int between(int lo, int hi) {
    return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1));
  }

 private:
  std::uint64_t state_;
};

const Level& levelFor(const std::string& difficulty, int index) {
  if (difficulty == "mixed") return kLevels[index % 3];
  for (const Level& l : kLevels) {
    if (difficulty == l.name) return l;
  }
  throw Error("unknown difficulty '" + difficulty + "'; known: easy, medium, hard, dynamic, mixed");
}

}  // namespace

RoomGenerator::RoomGenerator(std::string difficulty, std::uint64_t seed, double robot_width_m)
    : difficulty_(std::move(difficulty)), seed_(seed), robot_width_m_(robot_width_m) {
  levelFor(difficulty_, 0);
}

RoomGenerator::RoomGenerator(std::string difficulty, std::uint64_t seed, const Parameters& params)
    : RoomGenerator(std::move(difficulty), seed,
                    2.0 * sim::Footprint(params.robot, params.robot_width).boundingRadiusM()) {}

const std::vector<std::string>& RoomGenerator::difficulties() {
  static const std::vector<std::string> names = {"easy", "medium", "hard", "dynamic", "mixed"};
  return names;
}

GeneratedRoom RoomGenerator::generate(int index) const {
  const Level& level = levelFor(difficulty_, index);
  const double radius = robot_width_m_ / 2.0;
  // Each room draws from its own stream, so room i is the same whether 1 or 300 are made.
  Random rng(seed_ * 0x100000001B3ull + static_cast<std::uint64_t>(index) * 0x9E3779B97F4A7C15ull +
             1);
  const double hw = level.width_m / 2.0, hh = level.height_m / 2.0;
  char name[64];
  std::snprintf(name, sizeof name, "room_%04d_%s", index, level.name);
  std::vector<sim::Room::ShapePtr> shapes;
  sim::Room room;
  for (int attempt = 0; attempt < 100; ++attempt) {
    room = sim::Room();
    room.setWalls(sim::RoomWalls{level.width_m, level.height_m});
    const Eigen::Vector2d start(-hw + 0.5, rng.uniform(-hh + 0.6, hh - 0.6));
    const Eigen::Vector2d goal(hw - 0.5, rng.uniform(-hh + 0.6, hh - 0.6));
    const Eigen::Vector2d d = goal - start;
    room.setStart(Pose2D{start.x(), start.y(), std::atan2(d.y(), d.x())});
    room.setGoal(goal);

    struct Placed {
      Eigen::Vector2d c;
      double r;
    };
    std::vector<Placed> placed;
    shapes.clear();
    const int want = rng.between(level.min_obstacles, level.max_obstacles);
    for (int tries = 0; static_cast<int>(placed.size()) < want && tries < want * 60; ++tries) {
      const double size = rng.uniform(level.min_size_m, level.max_size_m);
      const bool box = rng.next() % 2;
      const double yaw = rng.uniform(-kPi / 2, kPi / 2);
      const double bound = box ? size * std::sqrt(2.0) : size;
      const Eigen::Vector2d c(rng.uniform(-hw + 0.3, hw - 0.3), rng.uniform(-hh + 0.3, hh - 0.3));
      // Keep the start and the goal free, and every gap at least the level's.
      if ((c - start).norm() < bound + 0.6 || (c - goal).norm() < bound + 0.6) continue;
      bool ok = true;
      for (const Placed& p : placed) ok = ok && (c - p.c).norm() >= bound + p.r + level.min_gap_m;
      if (!ok) continue;
      placed.push_back({c, bound});
      if (box) {
        shapes.push_back(std::make_shared<sim::Box>(c, 2 * size, 2 * size, yaw));
      } else {
        shapes.push_back(std::make_shared<sim::Cylinder>(c, size));
      }
    }
    for (const auto& shape : shapes) room.addObstacle(shape);
    if (!discPathExists(room, start, goal, radius)) continue;
    // Moving cylinders come on top of a solvable room: anywhere inside the walls, clear of the
    // start and the goal at time 0, any heading. They pass through the standing obstacles, so
    // the room stays solvable for a robot quick enough to dodge them.
    const int moving = level.max_moving > 0 ? rng.between(level.min_moving, level.max_moving) : 0;
    for (int placed_moving = 0, tries = 0; placed_moving < moving && tries < 1000; ++tries) {
      const double r = rng.uniform(kMovingMinRadiusM, kMovingMaxRadiusM);
      const Eigen::Vector2d c(rng.uniform(-hw + r, hw - r), rng.uniform(-hh + r, hh - r));
      const double speed = rng.uniform(kMovingMinSpeedMps, kMovingMaxSpeedMps);
      const double heading = rng.uniform(-kPi, kPi);
      if ((c - start).norm() < r + 1.0 || (c - goal).norm() < r + 0.6) continue;
      room.addObstacle(std::make_shared<sim::Cylinder>(
          c, r, speed * Eigen::Vector2d(std::cos(heading), std::sin(heading))));
      ++placed_moving;
    }
    return {name, level.name, std::move(room)};
  }
  // Never reached in practice; still, a room must be solvable: drop obstacles from the last
  // draw until it is (with none left it is, the start and the goal being kept free).
  for (;;) {
    if (!shapes.empty()) shapes.pop_back();
    sim::Room smaller;
    smaller.setWalls(room.walls());
    smaller.setStart(room.start());
    smaller.setGoal(room.goal());
    for (const auto& shape : shapes) smaller.addObstacle(shape);
    const Eigen::Vector2d start(room.start().x_m, room.start().y_m);
    if (shapes.empty() || discPathExists(smaller, start, *room.goal(), radius)) {
      return {name, level.name, smaller};
    }
  }
}

std::vector<GeneratedRoom> RoomGenerator::generate(int first, int count) const {
  std::vector<GeneratedRoom> rooms;
  rooms.reserve(static_cast<std::size_t>(std::max(0, count)));
  for (int i = first; i < first + count; ++i) rooms.push_back(generate(i));
  return rooms;
}

bool discPathExists(const sim::Room& room, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                    double radius_m, double cell_m) {
  // The grid spans the walls, or the box around the two points and every shape's bound.
  Eigen::Vector2d lo = from.cwiseMin(to), hi = from.cwiseMax(to);
  for (const auto& s : room.shapes()) {
    const auto b = s->boundingCircle();
    lo = lo.cwiseMin(b.center_m - Eigen::Vector2d::Constant(b.radius_m));
    hi = hi.cwiseMax(b.center_m + Eigen::Vector2d::Constant(b.radius_m));
  }
  lo -= Eigen::Vector2d::Constant(2 * radius_m + cell_m);
  hi += Eigen::Vector2d::Constant(2 * radius_m + cell_m);
  const int nx = static_cast<int>(std::ceil((hi.x() - lo.x()) / cell_m)) + 1;
  const int ny = static_cast<int>(std::ceil((hi.y() - lo.y()) / cell_m)) + 1;
  if (static_cast<long long>(nx) * ny > 4'000'000) return false;
  auto cellOf = [&](const Eigen::Vector2d& p) {
    return std::pair<int, int>(static_cast<int>(std::lround((p.x() - lo.x()) / cell_m)),
                               static_cast<int>(std::lround((p.y() - lo.y()) / cell_m)));
  };
  auto centre = [&](int ix, int iy) {
    return Eigen::Vector2d(lo.x() + ix * cell_m, lo.y() + iy * cell_m);
  };
  auto free = [&](int ix, int iy) {
    const Eigen::Vector2d p = centre(ix, iy);
    return room.insideWalls(p) && room.clearance(p) > radius_m + 0.01;
  };
  const auto [sx, sy] = cellOf(from);
  const auto [gx, gy] = cellOf(to);
  std::vector<signed char> state(static_cast<std::size_t>(nx) * ny,
                                 -1);  // -1 unknown, 0 blocked, 1 seen
  auto index = [&](int ix, int iy) { return static_cast<std::size_t>(iy) * nx + ix; };
  if (!free(sx, sy) || !free(gx, gy)) return false;
  std::deque<std::pair<int, int>> queue = {{sx, sy}};
  state[index(sx, sy)] = 1;
  while (!queue.empty()) {
    const auto [x, y] = queue.front();
    queue.pop_front();
    if (x == gx && y == gy) return true;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int ax = x + dx, ay = y + dy;
        if ((dx == 0 && dy == 0) || ax < 0 || ay < 0 || ax >= nx || ay >= ny) continue;
        signed char& s = state[index(ax, ay)];
        if (s != -1) continue;
        s = free(ax, ay) ? 1 : 0;
        if (s == 1) queue.emplace_back(ax, ay);
      }
    }
  }
  return false;
}

}  // namespace apfm::eval
