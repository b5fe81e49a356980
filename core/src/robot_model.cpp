#include "apfm/robot_model.h"

#include <cmath>

#include "apfm/error.h"

namespace apfm {
namespace {

void require(bool ok, const char* name, const std::string& must) {
  if (!ok) throw Error(std::string("robot '") + name + "' " + must);
}

std::vector<RobotModel> makeModels() {
  RobotModel burger;  // the struct's defaults are the paper's robot

  // TurtleBot3 Waffle (ROBOTIS e-manual): 281 x 306 mm, its turning centre between the wheels
  // 77 mm behind the front, the LDS-01 64 mm behind the centre; 0.26 m/s, 1.82 rad/s; 0.12-3.5 m.
  RobotModel waffle;
  waffle.name = "turtlebot3_waffle";
  waffle.footprint_m = {{-0.205, -0.153}, {0.077, -0.153}, {0.077, 0.153}, {-0.205, 0.153}};
  waffle.lidar_x_m = -0.064;
  waffle.width_m = 0.306;
  waffle.max_speed_mps = 0.26;
  waffle.max_turn_rate_rad_s = 1.82;
  waffle.lidar_range_min_m = 0.12;
  waffle.lidar_range_max_m = 3.5;

  // Clearpath Jackal as BARN sets it up (samples/benchmarks/barn/README.md): BARN's costmap
  // footprint, 2.0 m/s, the 1.57 rad/s of BARN's reference planner, the LMS1xx's 720 beams from
  // -135 to +135 degrees with both ends included (719 steps), 0.1-30 m.
  RobotModel jackal;
  jackal.name = "jackal";
  jackal.footprint_m = {{-0.21, -0.165}, {0.21, -0.165}, {0.21, 0.165}, {-0.21, 0.165}};
  jackal.width_m = 0.33;
  jackal.max_speed_mps = 2.0;
  jackal.max_turn_rate_rad_s = 1.57;
  jackal.lidar_range_min_m = 0.1;
  jackal.lidar_range_max_m = 30.0;
  jackal.lidar_angle_min_deg = -135.0;
  jackal.lidar_increment_deg = 270.0 / 719.0;
  jackal.lidar_beams = 720;
  return {burger, waffle, jackal};
}

const std::vector<RobotModel>& models() {
  static const std::vector<RobotModel> table = makeModels();
  return table;
}

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

}  // namespace

void RobotModel::validate() const {
  auto finite = [](double v) { return std::isfinite(v); };
  require(!name.empty(), "name", "must not be empty");
  require(finite(padding_m) && padding_m >= 0.0, "padding", "must be a length >= 0 (m)");
  require(finite(lidar_x_m) && finite(lidar_y_m), "lidar_x/lidar_y", "must be finite (m)");
  require(finite(width_m) && width_m >= 0.0, "width", "must be a length >= 0 (m)");
  require(finite(max_speed_mps) && max_speed_mps > 0.0, "max_speed", "must be a speed > 0 (m/s)");
  require(finite(max_turn_rate_rad_s) && max_turn_rate_rad_s > 0.0, "max_turn_rate_deg_s",
          "must be a turn rate > 0");
  require(finite(lidar_range_min_m) && lidar_range_min_m >= 0.0, "range_min",
          "must be a length >= 0 (m)");
  require(finite(lidar_range_max_m) && lidar_range_max_m > lidar_range_min_m, "range_max",
          "must be a length above range_min (m)");
  require(finite(lidar_angle_min_deg), "lidar_angle_min_deg", "must be a finite angle");
  require(finite(lidar_increment_deg) && lidar_increment_deg != 0.0, "lidar_increment_deg",
          "must be a non-zero finite angle");
  require(lidar_beams >= 1 && lidar_beams <= 1000000, "lidar_beams",
          "must be a whole number from 1 to 1000000");
  if (footprint_m.empty()) return;
  const std::size_t n = footprint_m.size();
  require(n >= 3, "footprint", "must be \"disc\" or a polygon of 3 corners or more");
  for (const auto& p : footprint_m) {
    require(finite(p.x()) && finite(p.y()), "footprint", "corners must be finite (m)");
  }
  // Convex and counter-clockwise: every turn from one side to the next is a strict left turn.
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = footprint_m[i], b = footprint_m[(i + 1) % n],
                          c = footprint_m[(i + 2) % n];
    require(cross(b - a, c - b) > 0.0, "footprint",
            "must be a convex polygon with its corners counter-clockwise (corner " +
                std::to_string((i + 1) % n) + " is not)");
  }
}

const RobotModel& robotModelByName(const std::string& name) {
  for (const RobotModel& m : models()) {
    if (m.name == name) return m;
  }
  std::string known;
  for (const RobotModel& m : models()) known += (known.empty() ? "" : ", ") + m.name;
  throw Error("robot '" + name + "' is not a known model; known models: " + known);
}

std::vector<std::string> robotModelNames() {
  std::vector<std::string> names;
  for (const RobotModel& m : models()) names.push_back(m.name);
  return names;
}

}  // namespace apfm
