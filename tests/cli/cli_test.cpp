#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"

namespace {

using testing::HasSubstr;
using testing::Not;

using Result = apfm::test::CliResult;

Result apfmWithEnv(const std::string& env, const std::string& args) {
  return apfm::test::runApfm(args, env);
}

Result apfm(const std::string& args) { return apfm::test::runApfm(args); }

std::string sample(const std::string& rel) { return std::string(APFM_SAMPLES_DIR) + "/" + rel; }

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "/" + std::to_string(getpid()) + "_" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(ApfmCli, HelpAndVersion) {
  EXPECT_EQ(apfm("--version").exit_code, 0);
  const Result help = apfm("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_THAT(help.out, HasSubstr("fields"));
  EXPECT_THAT(help.out, HasSubstr("inspect"));
}

TEST(ApfmCli, FieldsPrintsTheSpecsObject) {
  const Result r = apfm("fields --scan " + sample("scans/two_obstacles.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["safe_angle_deg"].is_number());
  ASSERT_EQ(j["obstacles"].size(), 2u);
  for (const char* key : {"center_deg", "width_deg", "distance", "sigma_deg", "amplitude"}) {
    EXPECT_TRUE(j["obstacles"][0][key].is_number()) << key;
  }
  for (const char* key : {"repulsive", "attractive", "total"}) {
    ASSERT_EQ(j[key].size(), 360u);
    EXPECT_EQ(j[key][0]["angle"], -179.0);
    EXPECT_EQ(j[key][359]["angle"], 180.0);
  }
}

TEST(ApfmCli, FlagsWinOverTheParametersFile) {
  const std::string params = writeTemp("p.json", R"({"threshold": 0.5, "kernel": "gaussian"})");
  const auto base = nlohmann::json::parse(
      apfm("fields --scan " + sample("scans/two_obstacles.json") + " --params " + params).out);
  // Only the 0.6 m obstacle... is not under 0.5 either: no obstacle at all.
  EXPECT_EQ(base["obstacles"].size(), 0u);
  const auto flag =
      nlohmann::json::parse(apfm("fields --scan " + sample("scans/two_obstacles.json") +
                                 " --params " + params + " --threshold 1.0")
                                .out);
  EXPECT_EQ(flag["obstacles"].size(), 2u);
  // The scan file says 6 m; --range-max beats it: A = (5 - d) e^0.5 for the gaussian.
  const auto range =
      nlohmann::json::parse(apfm("fields --scan " + sample("scans/two_obstacles.json") +
                                 " --params " + params + " --threshold 1 --range-max 5")
                                .out);
  const double d = range["obstacles"][0]["distance"];
  EXPECT_NEAR(range["obstacles"][0]["amplitude"].get<double>(), (5 - d) * std::exp(0.5), 1e-9);
}

TEST(ApfmCli, BadInputIsOneLineAndExitTwo) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"angle_min_deg": 0, "angle_increment_deg": 0, "ranges": [1]})", "angle_increment_deg"},
      {"{\"angle_min_deg\": 0,\n \"ranges\": [1,]}", "line 2, column"},
      {"", "empty"},
      {R"({"angle_min_deg": 0, "angle_increment_deg": 1, "ranges": [true]})", "ranges[0]"},
  };
  for (const auto& [text, where] : cases) {
    const std::string f = writeTemp("bad_scan.json", text);
    const Result r = apfm("fields --scan " + f);
    EXPECT_EQ(r.exit_code, 2) << text;
    EXPECT_THAT(r.err, HasSubstr(f));
    EXPECT_THAT(r.err, HasSubstr(where));
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.out.empty());
  }
  const std::string params = writeTemp("bad_params.json", R"({"radious": 1})");
  const Result r =
      apfm("fields --scan " + sample("scans/two_obstacles.json") + " --params " + params);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("radious"));
  EXPECT_EQ(
      apfm("fields --scan " + sample("scans/two_obstacles.json") + " --kernel nope").exit_code, 2);
  EXPECT_EQ(apfm("fields --scan /nonexistent/scan.json").exit_code, 2);
}

// Gazebo worlds are read by a module loaded on demand, so that room files never pay for
// libsdformat: without the module a room still runs, and a world says what is missing.
TEST(ApfmCli, WorldsNeedTheSdfModuleAndRoomsDoNot) {
  const std::string world = std::string(APFM_SAMPLES_DIR) + "/../tests/sim/data/corners_world.sdf";
  const std::string room = testing::TempDir() + "/" + std::to_string(getpid()) + "_world_room.json";
  std::filesystem::remove(room);
  const Result imported = apfm("import-world " + world + " --out " + room);
  ASSERT_EQ(imported.exit_code, 0) << imported.err;
  std::ifstream in(room);
  EXPECT_FALSE(nlohmann::json::parse(in).at("obstacles").empty());

  const std::string no_module = "APFM_SDF_MODULE=/nonexistent/libapfm_sdf_world.so ";
  const std::string missing = room + ".missing.json";
  const Result r = apfmWithEnv(no_module, "import-world " + world + " --out " + missing);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr(world + ": reading Gazebo worlds needs libapfm_sdf_world.so"));
  EXPECT_THAT(r.err, HasSubstr("APFM_SDF_MODULE"));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(missing));

  const std::string run = room + ".run.json";
  const Result sim = apfmWithEnv(
      no_module, "simulate --room " + sample("rooms/paper_room.json") + " --out " + run);
  EXPECT_EQ(sim.exit_code, 0) << sim.err;
  EXPECT_TRUE(std::filesystem::exists(run));
}

// The heavy files of the scrubbing benchmark (docs/performance.md) come from make-file options:
// noisy scans, 2048 beams over 360 degrees, and a simulated 1081-beam 270-degree LiDAR.
TEST(ApfmCli, BenchMakeFileMakesTheScrubbingFiles) {
  const std::string noisy = writeTemp("noisy.json", "");
  ASSERT_EQ(apfm("bench make-file " + noisy + " --scans 2 --ranges uniform").exit_code, 0);
  auto j = nlohmann::json::parse(apfm("inspect " + noisy).out);
  EXPECT_EQ(j["frames"], 2);
  EXPECT_EQ(j["beams"]["repulsive"], 360);

  const std::string wide = writeTemp("wide.json", "");
  ASSERT_EQ(apfm("bench make-file " + wide + " --scans 2 --beams 2048").exit_code, 0);
  j = nlohmann::json::parse(apfm("inspect " + wide).out);
  EXPECT_EQ(j["beams"]["repulsive"], 2048);
  EXPECT_NEAR(j["angle_max_deg"].get<double>(), 180.0, 1e-9);

  const std::string lidar = writeTemp("lidar.json", "");
  const Result sim = apfm("bench make-file " + lidar + " --room " + sample("rooms/cluttered.json") +
                          " --beams 1081 --fov 270 --noise 0.01");
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  j = nlohmann::json::parse(apfm("inspect " + lidar).out);
  EXPECT_GT(j["frames"].get<int>(), 1);
  EXPECT_EQ(j["beams"]["repulsive"], 1081);
  EXPECT_NEAR(j["angle_min_deg"].get<double>(), -135.0, 1e-9);
  EXPECT_NEAR(j["angle_max_deg"].get<double>(), 135.0, 1e-9);

  const Result few = apfm("bench make-file " + wide + " --beams 30");
  EXPECT_EQ(few.exit_code, 2);
  EXPECT_THAT(few.err, HasSubstr("--beams"));
}

TEST(ApfmCli, InspectSummarizesAPaperNodeFile) {
  const Result r = apfm("inspect " + sample("paper_node/paper_node_small.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["frames"], 4);
  EXPECT_EQ(j["beams"]["repulsive"], 360);
  EXPECT_EQ(j["beams"]["attractive"], 1);
  EXPECT_EQ(j["has_lidar"], true);
  EXPECT_EQ(j["angle_min_deg"], -179.0);
  EXPECT_EQ(j["angle_max_deg"], 180.0);
  EXPECT_TRUE(j["total_min"].is_number());
  EXPECT_LE(j["total_min"].get<double>(), j["total_max"].get<double>());
  const Result bad =
      apfm("inspect " + writeTemp("bad_forces.json", R"({"forces": [{"total": 1}]})"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("forces[0]"));
}

}  // namespace

namespace {

TEST(ApfmCli, ResolveWritesARecordingAndNamesChangedFrames) {
  const std::string out = testing::TempDir() + "/resolved.json";
  const Result same =
      apfm("resolve " + sample("paper_node/paper_node_small.json") + " --out " + out);
  ASSERT_EQ(same.exit_code, 0) << same.err;
  EXPECT_EQ(nlohmann::json::parse(same.out)["changed_safe_direction"].size(), 0u);
  const Result other =
      apfm("resolve " + sample("paper_node/paper_node_small.json") + " --goal-deg 90 --out " + out);
  ASSERT_EQ(other.exit_code, 0) << other.err;
  EXPECT_EQ(nlohmann::json::parse(other.out)["changed_safe_direction"].size(), 4u);
  const Result inspect = apfm("inspect " + out);
  EXPECT_EQ(nlohmann::json::parse(inspect.out)["format"], "apfm-recording");
  const Result none =
      apfm("resolve " +
           writeTemp("no_lidar.json",
                     R"({"forces": [{"repulsive": [], "attractive": [], "total": []}]})") +
           " --out " + out);
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_THAT(none.err, HasSubstr("no scans"));
}

}  // namespace

namespace {

TEST(ApfmCli, BarnBenchmarkWritesWhatAReplayNeedsBesideItsResults) {
  // Two of BARN's worlds (plain SDF 1.6: read without SDFormat) and their reference rows.
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(testing::TempDir()) / ("apfm_cli_barn_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "worlds");
  for (const char* name : {"world_0.world", "world_75.world", "optimal_paths.csv"}) {
    fs::copy_file(sample(std::string("benchmarks/barn/") + name), dir / "worlds" / name);
  }
  const std::string csv = (dir / "barn.csv").string();
  const Result r = apfm("evaluate --benchmark barn --rooms " + (dir / "worlds").string() +
                        " --kernels laplace,apf --jobs 2 --out " + csv);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("mean score"));
  EXPECT_THAT(r.out, HasSubstr("BARN's published reference"));
  std::ifstream in(csv + ".benchmark.json");
  const nlohmann::json sidecar = nlohmann::json::parse(in);
  EXPECT_EQ(sidecar["benchmark"], "barn");
  EXPECT_EQ(sidecar["rooms"], fs::absolute(dir / "worlds").string());
  EXPECT_EQ(sidecar["params"], "");
  EXPECT_TRUE(sidecar["goal"].is_null());
  std::ifstream results(csv);
  const std::string text((std::istreambuf_iterator<char>(results)), {});
  EXPECT_THAT(text, HasSubstr("world_75,,laplace,"));
  fs::remove_all(dir);
}

// BARN as its repository lays it out (issue 28): world_N.world beside path_files/path_N.npy and
// no optimal_paths.csv scores every world, with no warning, as the CSV does.
TEST(ApfmCli, BarnOwnLayoutScoresEveryWorldAsTheCsvDoes) {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::path(testing::TempDir()) / ("apfm_cli_barn_npy_" + std::to_string(getpid()));
  fs::remove_all(dir);
  const fs::path barn = sample("benchmarks/barn");
  for (const char* layout : {"npy", "csv"}) {
    fs::create_directories(dir / layout);
    for (const auto& entry : fs::directory_iterator(barn)) {
      if (entry.path().extension() == ".world") {
        fs::copy_file(entry.path(), dir / layout / entry.path().filename());
      }
    }
  }
  fs::copy(barn / "path_files", dir / "npy" / "path_files");
  fs::copy_file(barn / "optimal_paths.csv", dir / "csv" / "optimal_paths.csv");
  ASSERT_FALSE(fs::exists(dir / "npy" / "optimal_paths.csv"));
  // layout -> "world,method" -> score
  std::map<std::string, std::map<std::string, double>> scores;
  for (const char* layout : {"npy", "csv"}) {
    SCOPED_TRACE(layout);
    const std::string csv = (dir / (std::string(layout) + ".csv")).string();
    const Result r = apfm("evaluate --benchmark barn --rooms " + (dir / layout).string() +
                          " --kernels laplace,apf --jobs 2 --out " + csv);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // Progress lines only: no warning of any kind.
    std::istringstream err(r.err);
    for (std::string line; std::getline(err, line);) {
      EXPECT_THAT(line, testing::MatchesRegex("evaluate: [0-9]+/24 runs")) << line;
    }
    EXPECT_THAT(r.out, Not(HasSubstr(" - "))) << r.out;
    std::ifstream in(csv);
    std::string line;
    std::getline(in, line);
    ASSERT_TRUE(line.ends_with(",score")) << line;
    while (std::getline(in, line)) {
      const std::string score = line.substr(line.rfind(',') + 1);
      EXPECT_FALSE(score.empty()) << line;
      const auto first = line.find(','), second = line.find(',', first + 1);
      const auto third = line.find(',', second + 1);
      if (score.empty()) continue;
      scores[layout][line.substr(0, first) + "," + line.substr(second + 1, third - second - 1)] =
          std::stod(score);
    }
  }
  ASSERT_EQ(scores["npy"].size(), 24u);
  ASSERT_EQ(scores["csv"].size(), 24u);
  // The CSV's lengths are the .npy paths' rounded to the micrometre.
  for (const auto& [run, score] : scores["csv"]) {
    ASSERT_TRUE(scores["npy"].count(run)) << run;
    EXPECT_NEAR(scores["npy"][run], score, 1e-6) << run;
  }
  fs::remove_all(dir);
}

TEST(ApfmCli, GenerateEvaluateAndMergeShards) {
  const std::string dir = testing::TempDir() + "/apfm_cli_rooms";
  std::filesystem::remove_all(dir);
  const Result gen = apfm("generate --count 4 --difficulty mixed --seed 5 --out " + dir);
  ASSERT_EQ(gen.exit_code, 0) << gen.err;
  EXPECT_THAT(gen.out, HasSubstr("room_0001_medium.json"));
  const std::string all = testing::TempDir() + "/all.csv";
  const Result one =
      apfm("evaluate --rooms " + dir + " --kernels laplace,apf --jobs 2 --out " + all);
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_THAT(one.out, HasSubstr("laplace"));
  EXPECT_THAT(one.out, HasSubstr("success"));
  const std::string s0 = testing::TempDir() + "/s0.csv", s1 = testing::TempDir() + "/s1.csv";
  ASSERT_EQ(
      apfm("evaluate --rooms " + dir + " --kernels laplace,apf --shard 0/2 --out " + s0).exit_code,
      0);
  ASSERT_EQ(
      apfm("evaluate --rooms " + dir + " --kernels laplace,apf --shard 1/2 --out " + s1).exit_code,
      0);
  const std::string sum_one = testing::TempDir() + "/sum_one.json";
  const std::string sum_merged = testing::TempDir() + "/sum_merged.json";
  ASSERT_EQ(apfm("evaluate merge " + all + " --summary " + sum_one).exit_code, 0);
  const Result merged = apfm("evaluate merge " + s0 + " " + s1 + " --summary " + sum_merged);
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  auto load = [](const std::string& f) {
    std::ifstream in(f);
    auto j = nlohmann::json::parse(in);
    for (auto* list : {&j["methods"], &j["by_difficulty"]}) {
      for (auto& g : *list) g.erase("median_compute_us");
    }
    return j;
  };
  EXPECT_EQ(load(sum_one), load(sum_merged));
  EXPECT_EQ(apfm("evaluate --rooms " + dir + " --kernels cauchy --out " + all).exit_code, 2);
  EXPECT_EQ(apfm("evaluate --rooms " + dir + " --shard 3/2 --out " + all).exit_code, 2);
  EXPECT_EQ(apfm("evaluate merge " + writeTemp("bad.csv", "x,y\n")).exit_code, 2);
  EXPECT_EQ(apfm("generate --count 2 --difficulty brutal --out " + dir).exit_code, 2);
}

}  // namespace

namespace {

// The output's extension chooses the recording's format; any other is refused before any work,
// in one line, with nothing written.
TEST(ApfmCli, RecordingFormatIsTheOutputsExtension) {
  const std::string dir = testing::TempDir() + "/apfm_cli_formats";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string room = sample("rooms/corridor.json");
  for (const std::string& cmd :
       {"simulate --room " + room + " --out " + dir + "/run.txt",
        "resolve " + sample("runs/paper_room.json") + " --out " + dir + "/run.bag"}) {
    const Result r = apfm(cmd);
    EXPECT_EQ(r.exit_code, 2) << cmd;
    EXPECT_THAT(r.err, HasSubstr("unknown recording format"));
    EXPECT_THAT(r.err, HasSubstr("(want .json or .mcap)"));
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir));

  ASSERT_EQ(apfm("simulate --room " + room + " --out " + dir + "/run.mcap").exit_code, 0);
  ASSERT_EQ(apfm("simulate --room " + room + " --out " + dir + "/run.json").exit_code, 0);
  std::ifstream mcap(dir + "/run.mcap", std::ios::binary);
  std::string magic(8, '\0');
  mcap.read(magic.data(), 8);
  EXPECT_EQ(magic, std::string("\x89MCAP0\r\n", 8));
  EXPECT_FALSE(std::filesystem::exists(dir + "/run.mcap.journal"));
  std::ifstream json(dir + "/run.json");
  const std::string text((std::istreambuf_iterator<char>(json)), {});
  EXPECT_EQ(text.find('\n'), text.size() - 1) << "compact: one line";
  EXPECT_EQ(text.find("  "), std::string::npos);
  EXPECT_LT(std::filesystem::file_size(dir + "/run.mcap"), text.size() / 4);
  // inspect reads the MCAP as the recording it is: the same summary as its JSON twin's.
  const Result from_mcap = apfm("inspect " + dir + "/run.mcap");
  const Result from_json = apfm("inspect " + dir + "/run.json");
  ASSERT_EQ(from_mcap.exit_code, 0) << from_mcap.err;
  const auto m = nlohmann::json::parse(from_mcap.out), j = nlohmann::json::parse(from_json.out);
  EXPECT_EQ(m["format"], "apfm-recording");
  for (const char* key : {"frames", "beams", "has_lidar", "format"}) {
    EXPECT_EQ(m[key], j[key]) << key;
  }
  // The MCAP holds the fields as float32 (Fields layout 2): the JSON's, rounded to float.
  for (const char* key : {"total_min", "total_max"}) {
    EXPECT_EQ(m[key].get<double>(), static_cast<double>(static_cast<float>(j[key].get<double>())))
        << key;
  }
}

TEST(ApfmCli, EvaluateRecordsMcapByDefaultJsonOnAskingAndFailuresOnly) {
  const std::string dir = testing::TempDir() + "/apfm_cli_record";
  std::filesystem::remove_all(dir);
  const std::string base =
      "evaluate --generate 4 --difficulty hard --seed 7 --kernels laplace,apf ";
  auto list = [](const std::string& folder, const std::string& ext) {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(folder)) {
      const std::string name = e.path().filename().string();
      if (e.path().extension() == ext && !name.ends_with(".room.json")) names.push_back(name);
    }
    std::sort(names.begin(), names.end());
    return names;
  };
  ASSERT_EQ(apfm(base + "--record " + dir + "/all --out " + dir + "/all.csv").exit_code, 0);
  EXPECT_EQ(list(dir + "/all", ".mcap").size(), 8u);
  EXPECT_TRUE(list(dir + "/all", ".json").empty());
  ASSERT_EQ(apfm(base + "--record " + dir + "/json --record-format json --out " + dir + "/j.csv")
                .exit_code,
            0);
  EXPECT_EQ(list(dir + "/json", ".json").size(), 8u);

  const Result only =
      apfm(base + "--record " + dir + "/failed --record-only failures --out " + dir + "/f.csv");
  ASSERT_EQ(only.exit_code, 0) << only.err;
  std::vector<std::string> failed;
  std::ifstream csv(dir + "/f.csv");
  std::string line;
  std::getline(csv, line);  // header: room,difficulty,method,status,...
  while (std::getline(csv, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (cells.at(3) != "reached") failed.push_back(cells[0] + "_" + cells[2] + ".mcap");
  }
  std::sort(failed.begin(), failed.end());
  EXPECT_FALSE(failed.empty()) << "hard rooms: some runs fail";
  EXPECT_EQ(list(dir + "/failed", ".mcap"), failed);
  EXPECT_EQ(std::filesystem::exists(dir + "/failed/room_0000_hard.room.json"), true);

  const Result bad =
      apfm(base + "--record " + dir + "/x --record-format yaml --out " + dir + "/x.csv");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("--record-format 'yaml'"));
  EXPECT_EQ(
      apfm(base + "--record " + dir + "/x --record-only some --out " + dir + "/x.csv").exit_code,
      2);
}

}  // namespace
