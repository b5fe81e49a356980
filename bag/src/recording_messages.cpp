#include "apfm/bag/recording_messages.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "apfm/angles.h"
#include "apfm/bag/cdr_writer.h"
#include "apfm/bag/ros_messages.h"
#include "apfm/forces_file.h"

namespace apfm::bag {
namespace {

constexpr std::uint64_t kNsPerS = 1000000000ULL;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void header(CdrWriter& w, std::uint64_t stamp_ns, std::string_view frame_id) {
  // builtin_interfaces/Time holds an int32 of seconds: 68 years of run, far beyond any stamp.
  w.int32(static_cast<std::int32_t>(stamp_ns / kNsPerS));
  w.uint32(static_cast<std::uint32_t>(stamp_ns % kNsPerS));
  w.string(frame_id);
}

// The nearest float32; beyond its range, the infinity of that sign (the conversion itself is
// only defined inside the range).
float toFloat32(double v) {
  constexpr double kMax = std::numeric_limits<float>::max();
  if (v > kMax) return std::numeric_limits<float>::infinity();
  if (v < -kMax) return -std::numeric_limits<float>::infinity();
  return static_cast<float>(v);
}

}  // namespace

FieldGrid fieldGrid(const Frame& frame) {
  if (frame.scan && frame.scan->size() > 0) {
    return {frame.scan->angle_min_rad, frame.scan->increment_rad, frame.scan->size()};
  }
  const FieldSeries* longest = &frame.total;
  for (const FieldSeries* s : {&frame.repulsive, &frame.attractive}) {
    if (s->size() > longest->size()) longest = s;
  }
  if (longest->empty()) return {};
  const double first = longest->front().angle_deg;
  double span = longest->back().angle_deg - first;
  // 0..359 and -179..180 files alike run counter-clockwise; a span that went the short way round
  // (181 ... 180) is a whole turn less one step.
  if (longest->size() > 1 && span <= 0.0) span += 360.0;
  const double step = longest->size() > 1 ? span / static_cast<double>(longest->size() - 1) : 1.0;
  return {degToRad(first), degToRad(step), longest->size()};
}

std::vector<double> resampleField(const FieldSeries& series, const FieldGrid& grid) {
  std::vector<double> out(grid.count, kNaN);
  if (grid.count == 0 || grid.increment_rad == 0.0) return out;
  const double min_deg = radToDeg(grid.angle_min_rad);
  const double step_deg = radToDeg(grid.increment_rad);
  for (std::size_t i = 0; i < series.size(); ++i) {
    const FieldSample& s = series[i];
    const double d = s.angle_deg - min_deg;
    // A solved frame's sample i is at beam i: no search round the circle.
    if (i < grid.count && std::abs(static_cast<double>(i) * step_deg - d) <= 1e-6) {
      out[i] = s.magnitude;
      continue;
    }
    for (const double turn : {0.0, 360.0, -360.0}) {
      const double k = std::round((d + turn) / step_deg);
      if (k < 0.0 || k >= static_cast<double>(grid.count)) continue;
      if (std::abs(k * step_deg - (d + turn)) > 1e-6) continue;
      out[static_cast<std::size_t>(k)] = s.magnitude;
      break;
    }
  }
  return out;
}

void encodeLaserScan(std::string& out, const Scan& scan, std::uint64_t stamp_ns,
                     double range_max_m) {
  CdrWriter w(out);
  header(w, stamp_ns, "base_scan");
  const std::size_t n = scan.size();
  w.float32(static_cast<float>(scan.angle_min_rad));
  w.float32(static_cast<float>(n > 0 ? scan.angleRad(n - 1) : scan.angle_min_rad));
  w.float32(static_cast<float>(scan.increment_rad));
  w.float32(0.0f);  // time_increment: the simulated LiDAR takes all beams at once
  w.float32(0.0f);  // scan_time
  w.float32(0.0f);  // range_min
  w.float32(static_cast<float>(range_max_m));
  thread_local std::vector<float> ranges;  // one buffer a thread, as encodeFields' fields
  ranges.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double r = scan.ranges_m[i];
    const bool ret = std::isfinite(r) && r > 0.0 && r <= range_max_m;
    ranges[i] = ret ? static_cast<float>(r) : std::numeric_limits<float>::infinity();
  }
  w.float32Sequence(ranges);
  w.float32Sequence({});
}

void encodeFields(std::string& out, const FieldsView& fields, std::uint64_t stamp_ns) {
  CdrWriter w(out);
  header(w, stamp_ns, "base_scan");
  w.float64(fields.grid.angle_min_rad);
  w.float64(fields.grid.increment_rad);
  // Layout 2: the fields as float32 (recording_schemas.cpp says why). One buffer a thread:
  // a solved bag encodes a hundred thousand fields.
  thread_local std::vector<float> narrow;
  for (const std::span<const double> values : {fields.repulsive, fields.attractive, fields.total}) {
    narrow.resize(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) narrow[i] = toFloat32(values[i]);
    w.float32Sequence(narrow);
  }
  w.float64(fields.safe_angle_rad.value_or(kNaN));
  w.sequenceLength(fields.obstacles.size());
  if (fields.obstacles.empty()) return;
  // An obstacle is five float64 then two uint32: 48 bytes, so once the first is on 8 bytes every
  // field of every one lies where CDR puts it, and the ~40 of a noisy scan go in one copy.
  struct ObstacleRecord {
    double center_rad, width_rad, distance_m, sigma_rad, amplitude;
    std::uint32_t first_beam, count;
  };
  static_assert(sizeof(ObstacleRecord) == 48 && std::is_trivially_copyable_v<ObstacleRecord>);
  thread_local std::vector<ObstacleRecord> records;
  records.clear();
  for (const Obstacle& o : fields.obstacles) {
    records.push_back({o.center_rad, o.width_rad, o.distance_m, o.sigma_rad, o.amplitude,
                       static_cast<std::uint32_t>(std::min<std::size_t>(o.first_beam, UINT32_MAX)),
                       static_cast<std::uint32_t>(std::min<std::size_t>(o.count, UINT32_MAX))});
  }
  w.alignedBytes(alignof(double), std::string_view(reinterpret_cast<const char*>(records.data()),
                                                   records.size() * sizeof(ObstacleRecord)));
}

void encodeFields(std::string& out, const Frame& frame, std::uint64_t stamp_ns) {
  const FieldGrid grid = fieldGrid(frame);
  const std::vector<double> repulsive = resampleField(frame.repulsive, grid);
  const std::vector<double> attractive = resampleField(frame.attractive, grid);
  const std::vector<double> total = resampleField(frame.total, grid);
  std::optional<double> safe;
  if (frame.safe_angle_deg) safe = degToRad(*frame.safe_angle_deg);
  std::span<const Obstacle> obstacles;
  if (frame.obstacles) obstacles = *frame.obstacles;
  encodeFields(out, FieldsView{grid, repulsive, attractive, total, safe, obstacles}, stamp_ns);
}

void encodeFields(std::string& out, const Scan& scan, const Solution& solution,
                  std::uint64_t stamp_ns) {
  // frameFromSolution's frame has the scan (its grid), a sample a beam and a safe angle.
  const FieldGrid grid{scan.angle_min_rad, scan.increment_rad, scan.size()};
  encodeFields(out,
               FieldsView{grid, solution.repulsive, solution.attractive, solution.total,
                          degToRad(safeAngleDeg(solution)), solution.obstacles},
               stamp_ns);
}

void encodePoseStamped(std::string& out, const Pose2D& pose_world, std::uint64_t stamp_ns) {
  CdrWriter w(out);
  header(w, stamp_ns, "world");
  w.float64(pose_world.x_m);
  w.float64(pose_world.y_m);
  w.float64(0.0);
  w.float64(0.0);
  w.float64(0.0);
  w.float64(std::sin(pose_world.yaw_rad / 2.0));
  w.float64(std::cos(pose_world.yaw_rad / 2.0));
}

namespace {

using nlohmann::json;

constexpr double kWallHeightM = 0.5;
constexpr double kWallThicknessM = 0.05;
constexpr double kObstacleHeightM = 0.4;

json vec3(double x, double y, double z) { return {{"x", x}, {"y", y}, {"z", z}}; }

json pose(double x, double y, double z, double yaw_rad) {
  return {
      {"position", vec3(x, y, z)},
      {"orientation",
       {{"x", 0.0}, {"y", 0.0}, {"z", std::sin(yaw_rad / 2.0)}, {"w", std::cos(yaw_rad / 2.0)}}}};
}

json color(double r, double g, double b, double a) {
  return {{"r", r}, {"g", g}, {"b", b}, {"a", a}};
}

json cube(double x, double y, double yaw_rad, double sx, double sy, double height, const json& c) {
  return {
      {"pose", pose(x, y, height / 2.0, yaw_rad)}, {"size", vec3(sx, sy, height)}, {"color", c}};
}

double number(const json& obj, const char* key, double fallback = 0.0) {
  const auto it = obj.find(key);
  return it != obj.end() && it->is_number() ? it->get<double>() : fallback;
}

json entity(const std::string& id, std::uint64_t stamp_ns) {
  const json time = {{"sec", stamp_ns / kNsPerS}, {"nsec", stamp_ns % kNsPerS}};
  json e = {{"timestamp", time},
            {"frame_id", "world"},
            {"id", id},
            {"lifetime", {{"sec", 0}, {"nsec", 0}}},  // 0: until replaced
            {"frame_locked", false},
            {"metadata", json::array()}};
  for (const char* kind :
       {"arrows", "cubes", "spheres", "cylinders", "lines", "triangles", "texts", "models"}) {
    e[kind] = json::array();
  }
  return e;
}

}  // namespace

std::string sceneUpdateJson(const nlohmann::json& room, std::uint64_t stamp_ns) {
  json walls = entity("room", stamp_ns);
  const json wall_color = color(0.55, 0.55, 0.6, 1.0);
  const json obstacle_color = color(0.85, 0.45, 0.2, 1.0);
  if (room.is_object()) {
    if (const auto r = room.find("room"); r != room.end() && r->is_object()) {
      const double w = number(*r, "width");
      const double h = number(*r, "height");
      const double t = kWallThicknessM;
      // The room's size is the walls' inner face: each wall lies just outside it.
      walls["cubes"].push_back(cube(0, h / 2 + t / 2, 0, w + 2 * t, t, kWallHeightM, wall_color));
      walls["cubes"].push_back(cube(0, -h / 2 - t / 2, 0, w + 2 * t, t, kWallHeightM, wall_color));
      walls["cubes"].push_back(cube(w / 2 + t / 2, 0, 0, t, h, kWallHeightM, wall_color));
      walls["cubes"].push_back(cube(-w / 2 - t / 2, 0, 0, t, h, kWallHeightM, wall_color));
    }
    if (const auto obs = room.find("obstacles"); obs != room.end() && obs->is_array()) {
      for (const json& o : *obs) {
        if (!o.is_object()) continue;
        // Not value("type", ""): it throws nlohmann's own error for a type that is no string.
        const auto named = o.find("type");
        const std::string type =
            named != o.end() && named->is_string() ? named->get<std::string>() : std::string();
        if (type == "cylinder") {
          const double d = 2.0 * number(o, "radius");
          walls["cylinders"].push_back(
              {{"pose", pose(number(o, "x"), number(o, "y"), kObstacleHeightM / 2.0, 0.0)},
               {"size", vec3(d, d, kObstacleHeightM)},
               {"bottom_scale", 1.0},
               {"top_scale", 1.0},
               {"color", obstacle_color}});
        } else if (type == "box") {
          walls["cubes"].push_back(cube(number(o, "x"), number(o, "y"),
                                        degToRad(number(o, "yaw_deg")), number(o, "width"),
                                        number(o, "height"), kObstacleHeightM, obstacle_color));
        } else if (type == "segment") {
          const double x1 = number(o, "x1"), y1 = number(o, "y1");
          const double x2 = number(o, "x2"), y2 = number(o, "y2");
          walls["cubes"].push_back(cube((x1 + x2) / 2, (y1 + y2) / 2, std::atan2(y2 - y1, x2 - x1),
                                        std::hypot(x2 - x1, y2 - y1), kWallThicknessM, kWallHeightM,
                                        wall_color));
        }
      }
    }
  }
  json update = {{"deletions", json::array()}, {"entities", json::array({walls})}};
  if (room.is_object()) {
    if (const auto g = room.find("goal"); g != room.end() && g->is_object()) {
      json goal = entity("goal", stamp_ns);
      goal["spheres"].push_back({{"pose", pose(number(*g, "x"), number(*g, "y"), 0.1, 0.0)},
                                 {"size", vec3(0.2, 0.2, 0.2)},
                                 {"color", color(0.2, 0.75, 0.3, 0.9)}});
      update["entities"].push_back(std::move(goal));
    }
  }
  return update.dump();
}

bool hasDecision(const Frame& frame) {
  return (frame.command_v_mps && frame.command_w_rad_s) || !frame.debug.empty();
}

void encodeDecision(std::string& out, const Frame& frame, std::uint64_t stamp_ns) {
  nlohmann::ordered_json j = {
      {"timestamp", {{"sec", stamp_ns / kNsPerS}, {"nsec", stamp_ns % kNsPerS}}}};
  if (frame.command_v_mps && frame.command_w_rad_s) {
    j["command"] = {{"v", *frame.command_v_mps}, {"w", *frame.command_w_rad_s}};
  }
  if (!frame.debug.empty()) {
    nlohmann::ordered_json debug = nlohmann::ordered_json::object();
    for (const auto& [name, value] : frame.debug) debug[name] = value;
    j["debug"] = std::move(debug);
  }
  out = j.dump();
}

std::int64_t decodeDecision(std::string_view text, Frame& frame) {
  nlohmann::ordered_json j;
  try {
    j = nlohmann::ordered_json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw CdrError{std::string("not JSON (") + e.what() + ")"};
  }
  const auto stamp = j.is_object() ? j.find("timestamp") : j.end();
  if (stamp == j.end() || !stamp->is_object() || !(*stamp)["sec"].is_number_unsigned() ||
      !(*stamp)["nsec"].is_number_unsigned() || (*stamp)["sec"].get<std::uint64_t>() > 1ULL << 32) {
    throw CdrError{"no timestamp {sec, nsec}"};
  }
  const auto ns = static_cast<std::int64_t>((*stamp)["sec"].get<std::uint64_t>() * kNsPerS +
                                            (*stamp)["nsec"].get<std::uint64_t>() % kNsPerS);
  if (const auto c = j.find("command"); c != j.end()) {
    if (!c->is_object() || !(*c)["v"].is_number() || !(*c)["w"].is_number()) {
      throw CdrError{"command is not {v, w}"};
    }
    frame.command_v_mps = (*c)["v"].get<double>();
    frame.command_w_rad_s = (*c)["w"].get<double>();
  }
  if (const auto d = j.find("debug"); d != j.end()) {
    if (!d->is_object()) throw CdrError{"debug is not an object"};
    for (const auto& [name, value] : d->items()) {
      if (value.is_number()) frame.debug.emplace_back(name, value.get<double>());
    }
  }
  return ns;
}

}  // namespace apfm::bag
