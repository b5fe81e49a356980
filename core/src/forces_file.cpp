#include "apfm/forces_file.h"

#include <cmath>
#include <limits>

#include "apfm/angles.h"
#include "apfm/error.h"
#include "apfm/fast_forces_reader.h"
#include "apfm/json_file.h"
#include "apfm/parameters_file.h"
#include "forces_parts.h"

namespace apfm {
namespace {

constexpr int kKnownVersion = 1;

FieldSeries readSeries(const nlohmann::json& value, const JsonPath& where) {
  const nlohmann::json& arr = where.array(value);
  FieldSeries out;
  out.reserve(arr.size());
  for (std::size_t i = 0; i < arr.size(); ++i) {
    const JsonPath p = where.index(i);
    const nlohmann::json& s = arr[i];
    out.push_back({p.key("angle").number(p.required(s, "angle")),
                   p.key("magnitude").number(p.required(s, "magnitude"))});
  }
  return out;
}

}  // namespace

Pose2D readPose(const nlohmann::json& value, const JsonPath& where) {
  Pose2D pose;
  pose.x_m = where.key("x").number(where.required(value, "x"));
  pose.y_m = where.key("y").number(where.required(value, "y"));
  if (auto it = value.find("yaw_deg"); it != value.end()) {
    pose.yaw_rad = degToRad(where.key("yaw_deg").number(*it));
  }
  return pose;
}

namespace {

nlohmann::json poseToJson(const Pose2D& pose) {
  return {{"x", pose.x_m}, {"y", pose.y_m}, {"yaw_deg", tidyDeg(radToDeg(pose.yaw_rad))}};
}

}  // namespace

std::vector<Obstacle> readObstacles(const nlohmann::json& value, const JsonPath& where) {
  const nlohmann::json& arr = where.array(value);
  std::vector<Obstacle> out;
  for (std::size_t i = 0; i < arr.size(); ++i) {
    const JsonPath p = where.index(i);
    const nlohmann::json& o = p.object(arr[i]);
    Obstacle ob;
    ob.center_rad = degToRad(p.key("center_deg").number(p.required(o, "center_deg")));
    ob.width_rad = degToRad(p.key("width_deg").number(p.required(o, "width_deg")));
    ob.distance_m = p.key("distance").number(p.required(o, "distance"));
    ob.sigma_rad = degToRad(p.key("sigma_deg").number(p.required(o, "sigma_deg")));
    ob.amplitude = p.key("amplitude").number(p.required(o, "amplitude"));
    if (auto it = o.find("first_beam"); it != o.end()) {
      ob.first_beam = static_cast<std::size_t>(p.key("first_beam").integer(*it, 0, 1LL << 40));
    }
    if (auto it = o.find("count"); it != o.end()) {
      ob.count = static_cast<std::size_t>(p.key("count").integer(*it, 0, 1LL << 40));
    }
    out.push_back(ob);
  }
  return out;
}

// The paper's node writes one `lidar` element per scan as angle/distance pairs; a Scan wants an
// evenly spaced sweep, so the spacing comes from the first and last samples.
Scan scanFromSamples(std::vector<double> angles, std::vector<double> ranges_m,
                     std::optional<double> range_max, const JsonPath& sp,
                     std::vector<std::string>& warnings) {
  Scan scan;
  scan.range_max_m = range_max;
  scan.ranges_m = std::move(ranges_m);
  if (angles.empty()) return scan;
  // A 0..359 file may start past 180 (181, ..., 359, 0, ..., 180): unwrap before taking the
  // spacing, or first and last samples 1 degree apart would read as a sweep of -1 degree.
  for (std::size_t i = 1; i < angles.size(); ++i) {
    angles[i] = angles[i - 1] + wrapAngleDeg(angles[i] - angles[i - 1]);
  }
  const double inc_deg =
      angles.size() > 1 ? (angles.back() - angles.front()) / static_cast<double>(angles.size() - 1)
                        : 1.0;
  if (inc_deg == 0.0) sp.fail("all samples have the same angle");
  scan.angle_min_rad = degToRad(angles.front());
  scan.increment_rad = degToRad(inc_deg);
  for (std::size_t i = 0; i < angles.size(); ++i) {
    const double expected = angles.front() + static_cast<double>(i) * inc_deg;
    if (std::abs(wrapAngleDeg(angles[i] - expected)) > 1e-6) {
      warnings.push_back(sp.source() + ": " + sp.index(i).path() +
                         ": angles are not evenly spaced; the scan is shown evenly spaced");
      break;
    }
  }
  return scan;
}

namespace {

Scan readLidar(const nlohmann::json& value, const JsonPath& where, std::optional<double> range_max,
               std::vector<std::string>& warnings) {
  const JsonPath sp = where.key("samples");
  const nlohmann::json& samples = sp.array(where.required(value, "samples"));
  std::vector<double> angles, ranges;
  angles.reserve(samples.size());
  ranges.reserve(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const JsonPath p = sp.index(i);
    const nlohmann::json& s = samples[i];
    angles.push_back(p.key("angle").number(p.required(s, "angle")));
    ranges.push_back(p.key("distance").numberOrNull(p.required(s, "distance")));
  }
  return scanFromSamples(std::move(angles), std::move(ranges), range_max, sp, warnings);
}

}  // namespace

RecordingMeta readMeta(const nlohmann::json& value, const JsonPath& where,
                       std::vector<std::string>& warnings) {
  where.object(value);
  RecordingMeta meta;
  if (auto it = value.find("format"); it != value.end())
    meta.format = where.key("format").string(*it);
  if (auto it = value.find("version"); it != value.end()) {
    meta.version = static_cast<int>(where.key("version").integer(*it, 0, 1000000));
  }
  const bool newer = meta.version > kKnownVersion;
  if (newer) {
    warnings.push_back(where.source() + ": recording format version " +
                       std::to_string(meta.version) + " is newer than this program knows (" +
                       std::to_string(kKnownVersion) + "); loading what it can");
  }
  if (auto it = value.find("parameters"); it != value.end()) {
    try {
      meta.parameters = parametersFromJson(*it, where.key("parameters"));
    } catch (const Error& e) {
      if (!newer) throw;
      warnings.push_back(e.what());
    }
  }
  if (auto it = value.find("room"); it != value.end()) meta.room = *it;
  if (auto it = value.find("status"); it != value.end())
    meta.status = where.key("status").string(*it);
  if (auto it = value.find("final_pose"); it != value.end() && !it->is_null()) {
    meta.final_pose = readPose(*it, where.key("final_pose"));
  }
  return meta;
}

std::optional<std::int64_t> readStartTime(const nlohmann::json& meta, const JsonPath& where) {
  const auto it = meta.find("start_time_ns");
  if (it == meta.end() || it->is_null()) return std::nullopt;
  const JsonPath at = where.key("start_time_ns");
  if (it->is_number_unsigned()) {
    const auto v = it->get<std::uint64_t>();
    if (v <= static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
      return static_cast<std::int64_t>(v);
    }
  } else if (it->is_number_integer() && it->get<std::int64_t>() >= 0) {
    return it->get<std::int64_t>();
  }
  at.fail("expected a whole number of nanoseconds from 0 to " +
          std::to_string(std::numeric_limits<std::int64_t>::max()));
}

namespace {

Frame readFrame(const nlohmann::json& value, const JsonPath& where) {
  where.object(value);
  Frame f;
  f.repulsive = readSeries(where.required(value, "repulsive"), where.key("repulsive"));
  f.attractive = readSeries(where.required(value, "attractive"), where.key("attractive"));
  f.total = readSeries(where.required(value, "total"), where.key("total"));
  if (auto it = value.find("time"); it != value.end()) f.time_s = where.key("time").number(*it);
  if (auto it = value.find("pose"); it != value.end())
    f.pose_world = readPose(*it, where.key("pose"));
  if (auto it = value.find("safe_angle_deg"); it != value.end()) {
    f.safe_angle_deg = where.key("safe_angle_deg").number(*it);
  }
  if (auto it = value.find("obstacles"); it != value.end()) {
    f.obstacles = readObstacles(*it, where.key("obstacles"));
  }
  if (auto it = value.find("command"); it != value.end()) {
    const JsonPath at = where.key("command");
    at.object(*it);
    at.rejectUnknownKeys(*it, {"v", "w"});
    f.command_v_mps = at.key("v").number(at.required(*it, "v"));
    f.command_w_rad_s = at.key("w").number(at.required(*it, "w"));
  }
  if (auto it = value.find("debug"); it != value.end()) {
    const JsonPath at = where.key("debug");
    at.object(*it);
    for (const auto& [name, v] : it->items()) f.debug.emplace_back(name, at.key(name).number(v));
  }
  return f;
}

}  // namespace

std::string lidarCountWarning(const std::string& source, std::size_t scans, std::size_t frames) {
  return source + ": lidar has " + std::to_string(scans) + " scans for " + std::to_string(frames) +
         " force frames; frames without a scan show none";
}

Run runFromJson(const nlohmann::json& doc, const std::string& source) {
  const JsonPath root(source);
  root.object(doc);
  Run run;
  if (auto it = doc.find("meta"); it != doc.end() && !it->is_null()) {
    run.meta = readMeta(*it, root.key("meta"), run.warnings);
    run.start_time_ns = readStartTime(*it, root.key("meta"));
  }
  const JsonPath fp = root.key("forces");
  const nlohmann::json& forces = fp.array(root.required(doc, "forces"));
  run.frames.reserve(forces.size());
  for (std::size_t i = 0; i < forces.size(); ++i)
    run.frames.push_back(readFrame(forces[i], fp.index(i)));

  if (auto it = doc.find("lidar"); it != doc.end() && !it->is_null()) {
    const JsonPath lp = root.key("lidar");
    const nlohmann::json& lidar = lp.array(*it);
    std::optional<double> range_max;
    if (run.meta && run.meta->parameters) range_max = run.meta->parameters->range_max;
    if (lidar.size() != forces.size()) {
      run.warnings.push_back(lidarCountWarning(source, lidar.size(), forces.size()));
    }
    for (std::size_t i = 0; i < lidar.size(); ++i) {
      Scan scan = readLidar(lidar[i], lp.index(i), range_max, run.warnings);
      if (i < run.frames.size() && !scan.ranges_m.empty()) run.frames[i].scan = std::move(scan);
    }
  }
  return run;
}

Run readForcesFile(const std::string& path, const ProgressFn& progress,
                   const std::atomic<bool>* cancel) {
  // The fast reader takes every file it can vouch for; anything else (bad syntax, a wrong type,
  // an unknown key, ...) goes to the DOM reader below, which gives the same Run or the precise
  // message with line and column or JSON path.
  if (std::optional<Run> run = readForcesFileFast(path, progress, cancel)) return std::move(*run);
  auto cancelled = [&] { return cancel && cancel->load(); };
  if (progress) progress(0.0);
  const std::string text = readTextFile(path, kMaxForcesFileBytes);
  if (cancelled()) throw Error(path + ": cancelled");
  if (progress) progress(0.2);
  const nlohmann::json doc = parseJsonText(text, path);
  if (cancelled()) throw Error(path + ": cancelled");
  if (progress) progress(0.8);
  Run run = runFromJson(doc, path);
  if (progress) progress(1.0);
  return run;
}

nlohmann::json obstaclesToJson(const std::vector<Obstacle>& obstacles) {
  nlohmann::json arr = nlohmann::json::array();
  for (const Obstacle& o : obstacles) {
    arr.push_back({{"center_deg", tidyDeg(radToDeg(o.center_rad))},
                   {"width_deg", tidyDeg(radToDeg(o.width_rad))},
                   {"distance", o.distance_m},
                   {"sigma_deg", radToDeg(o.sigma_rad)},
                   {"amplitude", o.amplitude},
                   {"first_beam", o.first_beam},
                   {"count", o.count}});
  }
  return arr;
}

namespace {

nlohmann::json seriesToJson(const FieldSeries& series) {
  nlohmann::json arr = nlohmann::json::array();
  for (const FieldSample& s : series)
    arr.push_back({{"angle", s.angle_deg}, {"magnitude", s.magnitude}});
  return arr;
}

}  // namespace

nlohmann::json debugToJson(const std::vector<std::pair<std::string, double>>& debug) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, v] : debug) j[name] = v;
  return j;
}

nlohmann::json frameToJson(const Frame& frame) {
  nlohmann::json j;
  j["repulsive"] = seriesToJson(frame.repulsive);
  j["attractive"] = seriesToJson(frame.attractive);
  j["total"] = seriesToJson(frame.total);
  if (frame.time_s) j["time"] = *frame.time_s;
  if (frame.pose_world) j["pose"] = poseToJson(*frame.pose_world);
  if (frame.safe_angle_deg) j["safe_angle_deg"] = *frame.safe_angle_deg;
  if (frame.obstacles) j["obstacles"] = obstaclesToJson(*frame.obstacles);
  if (frame.command_v_mps && frame.command_w_rad_s) {
    j["command"] = {{"v", *frame.command_v_mps}, {"w", *frame.command_w_rad_s}};
  }
  if (!frame.debug.empty()) j["debug"] = debugToJson(frame.debug);
  return j;
}

nlohmann::json lidarToJson(const Scan& scan, double range_max_m) {
  nlohmann::json samples = nlohmann::json::array();
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const double r = scan.ranges_m[i];
    const bool ret = std::isfinite(r) && r > 0.0 && r <= range_max_m;
    samples.push_back(
        {{"angle", tidyDeg(radToDeg(scan.angleRad(i)))}, {"distance", ret ? r : range_max_m}});
  }
  return {{"samples", std::move(samples)}};
}

nlohmann::json runToJson(const Run& run) {
  nlohmann::json doc;
  nlohmann::json forces = nlohmann::json::array();
  for (const Frame& f : run.frames) forces.push_back(frameToJson(f));
  doc["forces"] = std::move(forces);
  bool any_scan = false;
  for (const Frame& f : run.frames) any_scan = any_scan || f.scan.has_value();
  if (any_scan) {
    const double default_max =
        run.meta && run.meta->parameters ? run.meta->parameters->range_max : Parameters{}.range_max;
    nlohmann::json lidar = nlohmann::json::array();
    for (const Frame& f : run.frames) {
      if (f.scan)
        lidar.push_back(lidarToJson(*f.scan, f.scan->range_max_m.value_or(default_max)));
      else
        lidar.push_back({{"samples", nlohmann::json::array()}});
    }
    doc["lidar"] = std::move(lidar);
  }
  if (run.meta) {
    const RecordingMeta& m = *run.meta;
    nlohmann::json meta = {{"format", m.format}, {"version", m.version}, {"status", m.status}};
    if (m.parameters) meta["parameters"] = parametersToJson(*m.parameters);
    if (!m.room.is_null()) meta["room"] = m.room;
    if (m.final_pose) meta["final_pose"] = poseToJson(*m.final_pose);
    if (run.start_time_ns) meta["start_time_ns"] = *run.start_time_ns;
    doc["meta"] = std::move(meta);
  }
  return doc;
}

Frame frameFromSolution(const Scan& scan, const Solution& solution) {
  Frame f;
  const std::size_t n = solution.angles_rad.size();
  f.repulsive.resize(n);
  f.attractive.resize(n);
  f.total.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double deg = tidyDeg(radToDeg(solution.angles_rad[i]));
    f.repulsive[i] = {deg, solution.repulsive[i]};
    f.attractive[i] = {deg, solution.attractive[i]};
    f.total[i] = {deg, solution.total[i]};
  }
  f.scan = scan;
  f.safe_angle_deg = safeAngleDeg(solution);
  f.obstacles = solution.obstacles;
  return f;
}

double safeAngleDeg(const Solution& solution) { return tidyDeg(radToDeg(solution.safe_angle_rad)); }

}  // namespace apfm
