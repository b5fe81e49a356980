#include "apfm/eval/benchmark.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "apfm/angles.h"
#include "apfm/error.h"
#include "apfm/eval/npy_array.h"
#include "apfm/json_file.h"
#include "apfm/json_path.h"
#include "apfm/method_registry.h"
#include "apfm/parameters_file.h"
#include "apfm/reached_file.h"
#include "builtin_benchmarks.h"

namespace apfm::eval {
namespace {

const nlohmann::json& objectOrEmpty(const nlohmann::json& doc, const char* key,
                                    const JsonPath& where) {
  static const nlohmann::json empty = nlohmann::json::object();
  if (!doc.contains(key)) return empty;
  return where.key(key).object(doc[key]);
}

nlohmann::json merged(nlohmann::json a, const nlohmann::json& b) {
  for (const auto& [k, v] : b.items()) a[k] = v;
  return a;
}

}  // namespace

std::vector<std::string> Benchmark::builtinNames() {
  std::vector<std::string> names;
  for (const auto& [name, text] : builtinBenchmarkFiles()) names.push_back(name);
  return names;
}

Benchmark Benchmark::load(const std::string& name_or_path) {
  for (const auto& [name, text] : builtinBenchmarkFiles()) {
    if (name == name_or_path) {
      const std::string source = "samples/benchmarks/" + name + ".json (built in)";
      return fromJson(parseJsonText(text, source), source);
    }
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(name_or_path, ec)) {
    std::string known;
    for (const auto& n : builtinNames()) known += (known.empty() ? "" : ", ") + n;
    throw Error("--benchmark '" + name_or_path + "': not a built-in benchmark (" + known +
                ") nor a protocol file");
  }
  return fromJson(readJsonFile(name_or_path), name_or_path);
}

Benchmark Benchmark::fromJson(const nlohmann::json& doc, const std::string& source) {
  const JsonPath root(source);
  root.object(doc);
  root.rejectUnknownKeys(doc, {"name", "about", "start", "goal", "rules", "parameters", "methods",
                               "scoring", "context"});
  Benchmark b;
  b.source_ = source;
  b.name_ = root.key("name").string(root.required(doc, "name"));
  if (doc.contains("context")) b.context_ = root.key("context").string(doc["context"]);
  if (doc.contains("start")) {
    const JsonPath at = root.key("start");
    const auto& s = at.object(doc["start"]);
    at.rejectUnknownKeys(s, {"x", "y", "yaw_deg"});
    b.start_ =
        Pose2D{at.key("x").number(at.required(s, "x")), at.key("y").number(at.required(s, "y")),
               s.contains("yaw_deg") ? degToRad(at.key("yaw_deg").number(s["yaw_deg"])) : 0.0};
  }
  if (doc.contains("goal")) {
    const JsonPath at = root.key("goal");
    const auto& g = at.object(doc["goal"]);
    at.rejectUnknownKeys(g, {"x", "y"});
    b.goal_ = Eigen::Vector2d(at.key("x").number(at.required(g, "x")),
                              at.key("y").number(at.required(g, "y")));
  }
  b.rules_ = objectOrEmpty(doc, "rules", root);
  b.parameters_ = objectOrEmpty(doc, "parameters", root);
  for (const auto& [key, v] : objectOrEmpty(doc, "methods", root).items()) {
    const JsonPath at = root.key("methods").key(key);
    try {
      methodByName(key);
    } catch (const Error& e) {
      at.fail(std::string("not a method: ") + e.what());
    }
    b.methods_[key] = at.object(v);
  }
  // A rule is the protocol's alone: a method's parameters cannot bend it.
  for (const auto& [key, v] : b.rules_.items()) {
    if (b.parameters_.contains(key)) root.key("parameters").key(key).fail("is a rule (see rules)");
    for (const auto& [m, p] : b.methods_) {
      if (p.contains(key)) root.key("methods").key(m).key(key).fail("is a rule (see rules)");
    }
  }
  if (doc.contains("scoring")) {
    const JsonPath at = root.key("scoring");
    const auto& s = at.object(doc["scoring"]);
    at.rejectUnknownKeys(s, {"kind", "reference", "reference_room_prefix", "reference_speed_mps",
                             "clip_low", "clip_high", "reference_paths"});
    const std::string kind = at.key("kind").string(at.required(s, "kind"));
    if (kind != "barn") at.key("kind").fail("'" + kind + "' is not a known scoring (barn)");
    b.reference_file_ = at.key("reference").string(at.required(s, "reference"));
    if (s.contains("reference_room_prefix")) {
      b.reference_prefix_ = at.key("reference_room_prefix").string(s["reference_room_prefix"]);
    }
    b.reference_speed_mps_ =
        at.key("reference_speed_mps").number(at.required(s, "reference_speed_mps"));
    if (s.contains("clip_low")) b.clip_low_ = at.key("clip_low").number(s["clip_low"]);
    if (s.contains("clip_high")) b.clip_high_ = at.key("clip_high").number(s["clip_high"]);
    if (!(b.reference_speed_mps_ > 0.0)) at.key("reference_speed_mps").fail("must be > 0 (m/s)");
    if (!(b.clip_low_ > 0.0 && b.clip_high_ >= b.clip_low_)) {
      at.fail("want 0 < clip_low <= clip_high");
    }
    if (s.contains("reference_paths")) {
      const JsonPath pat = at.key("reference_paths");
      const auto& r = pat.object(s["reference_paths"]);
      pat.rejectUnknownKeys(r, {"folder", "file_prefix", "cell_m", "origin_m"});
      ReferencePaths paths;
      paths.folder = pat.key("folder").string(pat.required(r, "folder"));
      paths.file_prefix = pat.key("file_prefix").string(pat.required(r, "file_prefix"));
      paths.cell_m = pat.key("cell_m").number(pat.required(r, "cell_m"));
      if (!(paths.cell_m > 0.0)) pat.key("cell_m").fail("must be > 0 (m)");
      const auto& origin = pat.required(r, "origin_m");
      if (!origin.is_array() || origin.size() != 2) pat.key("origin_m").fail("want [x, y] (m)");
      paths.origin_m = Eigen::Vector2d(pat.key("origin_m").index(0).number(origin[0]),
                                       pat.key("origin_m").index(1).number(origin[1]));
      if (!b.start_ || !b.goal_) pat.fail("a path of cells needs the protocol's start and goal");
      b.reference_paths_ = paths;
    }
  }
  // Every method's parameters must stand, and a robot's top speed bounds the speed.
  for (const Method& m : methods()) {
    if (std::string_view(m.name) != "exec") b.parametersFor(m.name, nlohmann::json(), "");
  }
  return b;
}

Parameters Benchmark::parametersFor(const std::string& method, const nlohmann::json& user,
                                    const std::string& user_source) const {
  const JsonPath root(source_);
  nlohmann::json layered = merged(rules_, parameters_);
  const auto it = methods_.find(method);
  if (it != methods_.end()) layered = merged(layered, it->second);
  Parameters p = parametersFromJson(layered, root, Parameters{});
  if (user.is_object()) {
    const JsonPath at(user_source);
    for (const auto& [key, v] : rules_.items()) {
      if (user.contains(key) && user[key] != v) {
        at.key(key).fail("the benchmark '" + name_ + "' fixes it (rules): remove it from the file");
      }
    }
    p = parametersFromJson(user, at, p);
  }
  applyMethodWord(method, p);
  if (p.speed > p.robot.max_speed_mps * (1.0 + 1e-12)) {
    root.key("methods").key(method).key("speed").fail("is above the top speed of robot '" +
                                                      p.robot.name + "'");
  }
  return p;
}

void Benchmark::prepare(GeneratedRoom& room) const {
  if (start_) room.room.setStart(*start_);
  if (goal_) room.room.setGoal(*goal_);
}

double Benchmark::barnScore(bool success, double time_s, double optimal_time_s, double low,
                            double high) {
  if (!success) return 0.0;
  const double clipped = std::clamp(time_s, low * optimal_time_s, high * optimal_time_s);
  return optimal_time_s / clipped;
}

void Benchmark::score(std::vector<RunMetrics>& rows,
                      const std::map<std::string, double>& reference_m,
                      std::vector<std::string>* warnings) const {
  if (!scored()) return;
  std::vector<std::string> missing;
  for (RunMetrics& r : rows) {
    const auto it = reference_m.find(r.room);
    if (it == reference_m.end()) {
      r.score.reset();
      if (std::find(missing.begin(), missing.end(), r.room) == missing.end()) {
        missing.push_back(r.room);
      }
      continue;
    }
    r.score =
        barnScore(r.status == "reached", r.time_s, optimalTimeS(it->second), clip_low_, clip_high_);
  }
  if (warnings) {
    for (const auto& room : missing) {
      warnings->push_back(room + ": no row in " + reference_file_ + ": its score is empty");
    }
  }
}

std::map<std::string, double> Benchmark::readReference(const std::string& dir,
                                                       std::vector<std::string>* warnings) const {
  std::map<std::string, double> out;
  if (!scored()) return out;
  const std::string path = (std::filesystem::path(dir) / reference_file_).string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    if (reference_paths_ &&
        std::filesystem::is_directory(std::filesystem::path(dir) / reference_paths_->folder, ec)) {
      return readReferencePaths(dir);
    }
    if (warnings) warnings->push_back(path + ": not found: no run is scored");
    return out;
  }
  const std::string text = readRegularFile(path, kMaxSmallFileBytes);
  if (const std::size_t nul = text.find('\0'); nul != std::string::npos) {
    throw Error(path + ": byte " + std::to_string(nul) + ": a NUL byte (not a CSV file)");
  }
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line_no == 1) continue;  // the header
    const std::size_t comma = line.find(',');
    const std::string where = path + ": line " + std::to_string(line_no);
    if (comma == std::string::npos) throw Error(where + ": want ROOM,LENGTH_M");
    const std::string room = line.substr(0, comma);
    const std::string value = line.substr(comma + 1);
    char* end = nullptr;
    const double length = std::strtod(value.c_str(), &end);
    if (value.empty() || end != value.c_str() + value.size() || !std::isfinite(length) ||
        length <= 0.0) {
      throw Error(where + ": '" + value + "' is not a length in metres");
    }
    out[reference_prefix_ + room] = length;
  }
  if (out.empty() && warnings) warnings->push_back(path + ": holds no lengths: no run is scored");
  return out;
}

std::map<std::string, double> Benchmark::readReferencePaths(const std::string& dir) const {
  // BARN's run.py: start -> the centre of each cell of the path -> goal, straight segments.
  std::map<std::string, double> out;
  const ReferencePaths& paths = *reference_paths_;
  const std::filesystem::path folder = std::filesystem::path(dir) / paths.folder;
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name.starts_with(paths.file_prefix) && name.ends_with(".npy")) {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  for (const auto& file : files) {
    const std::string name = file.filename().string();
    const std::string room =
        name.substr(paths.file_prefix.size(), name.size() - paths.file_prefix.size() - 4);
    const NpyArray cells = NpyArray::readFile(file.string());
    if (cells.shape().size() != 2 || cells.shape()[1] != 2) {
      throw Error(file.string() + ": want cells of shape (n, 2) (col, row)");
    }
    Eigen::Vector2d at(start_->x_m, start_->y_m);
    double length = 0.0;
    for (std::size_t i = 0; i < cells.shape()[0]; ++i) {
      const Eigen::Vector2d next =
          paths.origin_m + paths.cell_m * Eigen::Vector2d(cells.at(i, 0), cells.at(i, 1));
      length += (next - at).norm();
      at = next;
    }
    length += (*goal_ - at).norm();
    out[reference_prefix_ + room] = length;
  }
  return out;
}

}  // namespace apfm::eval
