#include "apfm/eval/benchmark_replay.h"

#include <filesystem>
#include <map>

#include "apfm/error.h"
#include "apfm/eval/benchmark.h"
#include "apfm/eval/evaluator.h"
#include "apfm/json_file.h"
#include "apfm/json_path.h"
#include "apfm/method_registry.h"
#include "apfm/sim/room_loader.h"

namespace apfm::eval {

namespace fs = std::filesystem;

std::string BenchmarkReplay::pathFor(const std::string& csv_path) {
  return csv_path + ".benchmark.json";
}

std::optional<BenchmarkReplay> BenchmarkReplay::forResults(const std::string& csv_path) {
  const std::string path = pathFor(csv_path);
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return std::nullopt;
  const nlohmann::json doc = readJsonFile(path);
  const JsonPath root(path);
  root.object(doc);
  root.rejectUnknownKeys(doc, {"benchmark", "rooms", "params", "model_paths", "goal"});
  BenchmarkReplay r;
  r.benchmark = root.key("benchmark").string(root.required(doc, "benchmark"));
  r.rooms = root.key("rooms").string(root.required(doc, "rooms"));
  if (doc.contains("params")) r.params = root.key("params").string(doc["params"]);
  if (doc.contains("model_paths")) {
    const JsonPath at = root.key("model_paths");
    const auto& list = at.array(doc["model_paths"]);
    for (std::size_t i = 0; i < list.size(); ++i)
      r.model_paths.push_back(at.index(i).string(list[i]));
  }
  if (doc.contains("goal") && !doc["goal"].is_null()) {
    const JsonPath at = root.key("goal");
    const auto& g = at.array(doc["goal"]);
    if (g.size() != 2) at.fail("want [x, y]");
    r.goal_m = Eigen::Vector2d(at.index(0).number(g[0]), at.index(1).number(g[1]));
  }
  return r;
}

void BenchmarkReplay::writeFor(const std::string& csv_path) const {
  nlohmann::json doc = {
      {"benchmark", benchmark}, {"rooms", rooms}, {"params", params}, {"model_paths", model_paths}};
  doc["goal"] = goal_m ? nlohmann::json::array({goal_m->x(), goal_m->y()}) : nlohmann::json();
  writeFileAtomic(pathFor(csv_path), doc.dump(2) + "\n");
}

std::string BenchmarkReplay::record(const std::string& room, const std::string& method,
                                    const std::string& dir, RunMetrics* metrics) const {
  const Benchmark protocol = Benchmark::load(benchmark);
  const nlohmann::json user = params.empty() ? nlohmann::json() : readJsonFile(params);
  const Parameters p = protocol.parametersFor(method, user, params);
  // The world of that name, as loadRoomDir would have found it.
  std::string file;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(rooms, ec)) {
    std::string stem = e.path().stem().string();
    if (stem.size() > 5 && stem.ends_with(".room")) stem.resize(stem.size() - 5);
    const std::string ext = e.path().extension().string();
    if (stem == room && e.is_regular_file() &&
        (ext == ".json" || sim::isWorldFile(e.path().string()))) {
      file = e.path().string();
      break;
    }
  }
  if (ec) throw Error(rooms + ": cannot read the folder: " + ec.message());
  if (file.empty()) throw Error(rooms + ": no world or room named '" + room + "' to replay");
  GeneratedRoom generated{room, "", sim::loadRoom(file, p, "", nullptr, model_paths)};
  if (goal_m) generated.room.setGoal(*goal_m);
  protocol.prepare(generated);

  fs::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create the folder: " + ec.message());
  Evaluator evaluator({method}, p, 1);
  evaluator.setMethodParameters({{method, p}});
  evaluator.setRecordDir(dir);
  std::vector<RunMetrics> rows = {evaluator.runOne(generated, method)};
  if (metrics) {
    std::vector<std::string> warnings;
    protocol.score(rows, protocol.readReference(rooms, &warnings), &warnings);
    *metrics = rows.front();
  }
  return (fs::path(dir) / (room + "_" + methodFileWord(method) + ".mcap")).string();
}

}  // namespace apfm::eval
