#include "apfm/bench/barn_worlds.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <set>

namespace apfm::bench {
namespace {

// BARN's grid: 0.15 m cells, column c at x = -0.075 - 0.15 c (c = 0..29), row r at
// y = 0.075 + 0.15 r, as the worlds' <state> poses place their cylinders.
constexpr double kCellM = 0.15;
constexpr int kColumns = 30;

int columnOf(double x) { return static_cast<int>(std::lround((-x - 0.075) / kCellM)); }
int rowOf(double y) { return static_cast<int>(std::lround((y - 0.075) / kCellM)); }
double xOf(int column) { return -0.075 - kCellM * column; }
double yOf(int row) { return 0.075 + kCellM * row; }

}  // namespace

BarnLayout barnVariant(const BarnLayout& source, int variant, std::uint64_t seed) {
  BarnLayout out = source;
  if (variant <= 0) return out;
  if (variant % 2 == 1) {
    for (auto& c : out.cylinders_m) c.x() = -4.5 - c.x();
  }
  // A generator of our own seeding (std::mt19937_64 is the same on every machine).
  std::mt19937_64 rng(seed * 1000003ull + static_cast<std::uint64_t>(variant));
  std::set<std::pair<int, int>> taken;
  int max_row = 0;
  for (const auto& c : out.cylinders_m) {
    taken.insert({columnOf(c.x()), rowOf(c.y())});
    max_row = std::max(max_row, rowOf(c.y()));
  }
  const int moves = std::max(1, static_cast<int>(out.cylinders_m.size()) * 6 / 100);
  for (int m = 0; m < moves; ++m) {
    // A cylinder of the field's inside (not the closed sides, not the first row)...
    std::vector<std::size_t> inner;
    for (std::size_t i = 0; i < out.cylinders_m.size(); ++i) {
      const int col = columnOf(out.cylinders_m[i].x()), row = rowOf(out.cylinders_m[i].y());
      if (col > 0 && col < kColumns - 1 && row > 0) inner.push_back(i);
    }
    if (inner.empty()) break;
    const std::size_t pick = inner[rng() % inner.size()];
    // ...to a free cell of the field, away from the start's cells (rows below 20).
    for (int attempt = 0; attempt < 100; ++attempt) {
      const int col = 1 + static_cast<int>(rng() % (kColumns - 2));
      const int row =
          20 + static_cast<int>(rng() % static_cast<unsigned>(std::max(1, max_row - 19)));
      if (taken.count({col, row})) continue;
      taken.erase({columnOf(out.cylinders_m[pick].x()), rowOf(out.cylinders_m[pick].y())});
      taken.insert({col, row});
      out.cylinders_m[pick] = Eigen::Vector2d(xOf(col), yOf(row));
      break;
    }
  }
  return out;
}

std::string barnWorldSdf(const BarnLayout& layout) {
  std::string out =
      "<sdf version='1.6'>\n  <world name='default'>\n"
      "    <light name='sun' type='directional'>\n      <pose frame=''>0 0 10 0 -0 0</pose>\n"
      "      <direction>-0.5 0.5 -1</direction>\n    </light>\n"
      "    <model name='ground_plane'>\n      <static>1</static>\n      <link name='link'>\n"
      "        <collision name='collision'>\n          <geometry>\n            <plane>\n"
      "              <normal>0 0 1</normal>\n              <size>100 100</size>\n"
      "            </plane>\n          </geometry>\n        </collision>\n      </link>\n"
      "    </model>\n";
  char buf[1024];
  for (std::size_t k = 0; k < layout.cylinders_m.size(); ++k) {
    const auto& c = layout.cylinders_m[k];
    std::snprintf(buf, sizeof buf,
                  "    <model name='unit_cylinder_%zu'>\n      <static>1</static>\n"
                  "      <pose frame=''>%f %f 0.000000 0.000000 0.000000 0.000000</pose>\n"
                  "      <link name='link'>\n        <collision name='collision'>\n"
                  "          <geometry>\n            <cylinder>\n"
                  "              <radius>0.075000</radius>\n              <length>1</length>\n"
                  "            </cylinder>\n          </geometry>\n        </collision>\n"
                  "        <visual name='visual'>\n          <geometry>\n            <cylinder>\n"
                  "              <radius>0.075000</radius>\n              <length>1</length>\n"
                  "            </cylinder>\n          </geometry>\n        </visual>\n"
                  "      </link>\n    </model>\n",
                  k, c.x(), c.y());
    out += buf;
  }
  out += "    <state world_name='default'>\n      <sim_time>0 0</sim_time>\n";
  for (std::size_t k = 0; k < layout.cylinders_m.size(); ++k) {
    const auto& c = layout.cylinders_m[k];
    std::snprintf(buf, sizeof buf,
                  "      <model name='unit_cylinder_%zu'>\n"
                  "        <pose frame=''>%f %f 0.000000 0.000000 0.000000 0.000000</pose>\n"
                  "        <scale>1 1 1</scale>\n        <link name='link'>\n"
                  "          <pose frame=''>%f %f 0.000000 0.000000 0.000000 0.000000</pose>\n"
                  "        </link>\n      </model>\n",
                  k, c.x(), c.y(), c.x(), c.y());
    out += buf;
  }
  out += "    </state>\n  </world>\n</sdf>\n";
  return out;
}

}  // namespace apfm::bench
