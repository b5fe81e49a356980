#include "apfm/eval/benchmark.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "apfm/error.h"
#include "apfm/eval/benchmark_replay.h"
#include "apfm/eval/evaluator.h"
#include "apfm/eval/npy_array.h"
#include "apfm/eval/results_csv.h"
#include "apfm/eval/summary.h"
#include "apfm/sim/world_importer.h"

namespace apfm::eval {
namespace {

const std::string kBarn = std::string(APFM_SAMPLES_DIR) + "/benchmarks/barn";

TEST(BarnScore, HandWorkedRuns) {
  // Reference 10 m at 2 m/s: t_opt = 5 s; the time is clipped to [10 s, 40 s].
  const Benchmark barn = Benchmark::load("barn");
  const double t_opt = barn.optimalTimeS(10.0);
  EXPECT_DOUBLE_EQ(t_opt, 5.0);
  EXPECT_DOUBLE_EQ(Benchmark::barnScore(true, 8.0, t_opt), 0.5);     // inside 2x: 5 / 10
  EXPECT_DOUBLE_EQ(Benchmark::barnScore(true, 20.0, t_opt), 0.25);   // between: 5 / 20
  EXPECT_DOUBLE_EQ(Benchmark::barnScore(true, 50.0, t_opt), 0.125);  // beyond 8x: 5 / 40
  EXPECT_DOUBLE_EQ(Benchmark::barnScore(false, 8.0, t_opt), 0.0);    // a failure scores 0
}

TEST(BarnScore, RowsAreScoredFromTheReferenceAndWarnWithout) {
  const Benchmark barn = Benchmark::load("barn");
  std::vector<RunMetrics> rows(3);
  rows[0].room = "world_0";
  rows[0].status = "reached";
  rows[0].time_s = 20.0;
  rows[1].room = "world_0";
  rows[1].status = "timeout";
  rows[1].time_s = 100.0;
  rows[2].room = "world_999";
  rows[2].status = "reached";
  std::vector<std::string> warnings;
  barn.score(rows, {{"world_0", 10.0}}, &warnings);
  ASSERT_TRUE(rows[0].score && rows[1].score);
  EXPECT_DOUBLE_EQ(*rows[0].score, 0.25);
  EXPECT_DOUBLE_EQ(*rows[1].score, 0.0);
  EXPECT_FALSE(rows[2].score);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("world_999"), std::string::npos);
}

TEST(BarnScore, AReferenceOfNulBytesIsRefusedAndAnEmptyOneSaid) {
  // Issue 29: an optimal_paths.csv of NUL bytes was read as a header and no rows.
  const Benchmark barn = Benchmark::load("barn");
  const std::string dir = testing::TempDir() + "/nul_reference_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/optimal_paths.csv", std::ios::binary) << std::string(4096, '\0');
  try {
    (void)barn.readReference(dir, nullptr);
    ADD_FAILURE() << "NUL bytes accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("optimal_paths.csv: byte 0: a NUL byte"),
              std::string::npos)
        << e.what();
  }
  std::ofstream(dir + "/optimal_paths.csv", std::ios::binary) << "world,length\n";
  std::vector<std::string> warnings;
  EXPECT_TRUE(barn.readReference(dir, &warnings).empty());
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("holds no lengths"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(BarnWorld, CylindersImportedExactly) {
  // Every unit_cylinder's pose in the world's <state>, read from the text, against the room.
  const std::string path = kBarn + "/world_0.world";
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string all = text.str();
  const std::string state = all.substr(all.find("<state"));
  const std::regex model(
      "<model name='unit_cylinder_[0-9]+'>\\s*<pose frame=''>([-0-9.e]+) ([-0-9.e]+) ");
  std::vector<std::pair<double, double>> expected;
  for (auto it = std::sregex_iterator(state.begin(), state.end(), model);
       it != std::sregex_iterator(); ++it) {
    expected.emplace_back(std::stod((*it)[1]), std::stod((*it)[2]));
  }
  ASSERT_GE(expected.size(), 200u);
  ASSERT_LE(expected.size(), 300u);
  const sim::ImportedWorld world = sim::importWorld(path, Parameters{});
  std::vector<std::pair<double, double>> got;
  for (const auto& shape : world.room.obstacles()) {
    ASSERT_EQ(shape->kind(), sim::ShapeKind::kCylinder);
    EXPECT_DOUBLE_EQ(shape->boundingCircle().radius_m, 0.075);
    got.emplace_back(shape->boundingCircle().center_m.x(), shape->boundingCircle().center_m.y());
  }
  std::sort(expected.begin(), expected.end());
  std::sort(got.begin(), got.end());
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_DOUBLE_EQ(got[i].first, expected[i].first) << i;
    EXPECT_DOUBLE_EQ(got[i].second, expected[i].second) << i;
  }
}

TEST(BarnProtocol, RulesHoldAndAUserFileCannotBendThem) {
  const Benchmark barn = Benchmark::load("barn");
  const Parameters p = barn.parametersFor("laplace", nlohmann::json(), "");
  EXPECT_EQ(p.robot.name, "jackal");
  EXPECT_EQ(p.turn_time, "max_rate");
  EXPECT_DOUBLE_EQ(p.time_limit, 100.0);
  EXPECT_DOUBLE_EQ(p.goal_tolerance, 1.0);
  EXPECT_EQ(p.lidar_beams, 720);
  EXPECT_THROW(barn.parametersFor("laplace", {{"time_limit", 500.0}}, "user.json"), Error);
  EXPECT_DOUBLE_EQ(barn.parametersFor("laplace", {{"gamma", 3.0}}, "user.json").gamma, 3.0);
  GeneratedRoom room;
  barn.prepare(room);
  EXPECT_DOUBLE_EQ(room.room.start().x_m, -2.25);
  EXPECT_DOUBLE_EQ(room.room.start().y_m, 3.0);
  EXPECT_DOUBLE_EQ(room.room.goal()->y(), 13.0);
}

TEST(BarnProtocol, ShardsMergedEqualOneRun) {
  const Benchmark barn = Benchmark::load("barn");
  const std::vector<std::string> methods = {"laplace", "apf"};
  std::map<std::string, Parameters> per_method;
  for (const auto& m : methods) per_method[m] = barn.parametersFor(m, nlohmann::json(), "");
  auto rooms = loadRoomDir(kBarn, per_method["laplace"]);
  rooms.resize(4);
  for (auto& r : rooms) barn.prepare(r);
  const auto reference = barn.readReference(kBarn, nullptr);
  auto runRooms = [&](const std::vector<GeneratedRoom>& some) {
    Evaluator evaluator(methods, per_method["laplace"], 2);
    evaluator.setMethodParameters(per_method);
    auto rows = evaluator.run(some);
    barn.score(rows, reference, nullptr);
    return rows;
  };
  const auto whole = runRooms(rooms);
  std::vector<RunMetrics> merged;
  for (int i = 0; i < 2; ++i) {
    // Through results.csv, as `evaluate merge` reads the shards.
    const auto part = parseResultsCsv(resultsToCsv(runRooms(shard(rooms, i, 2))), "shard");
    merged.insert(merged.end(), part.begin(), part.end());
  }
  ASSERT_EQ(merged.size(), whole.size());
  for (const auto& w : whole) {
    EXPECT_EQ(std::count_if(merged.begin(), merged.end(),
                            [&](const RunMetrics& m) { return m.sameOutcome(w); }),
              1)
        << w.room << " " << w.method;
    EXPECT_TRUE(w.score.has_value());
  }
  const Summary a(whole), b(merged);
  ASSERT_EQ(a.methods().size(), b.methods().size());
  for (std::size_t i = 0; i < a.methods().size(); ++i) {
    EXPECT_EQ(a.methods()[i].success.rate, b.methods()[i].success.rate);
    EXPECT_EQ(a.methods()[i].timeout.rate, b.methods()[i].timeout.rate);
    EXPECT_EQ(a.methods()[i].mean_score, b.methods()[i].mean_score);
  }
  EXPECT_EQ(a.benchmarkTable(), b.benchmarkTable());
}

TEST(BenchmarkReplayFile, RoundTripsAndRebuildsTheEvaluationsRun) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("apfm_replay_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string csv = (dir / "barn.csv").string();
  EXPECT_FALSE(BenchmarkReplay::forResults(csv));  // nothing beside it: no replay

  BenchmarkReplay replay;
  replay.benchmark = "barn";
  replay.rooms = kBarn;
  replay.writeFor(csv);
  const auto back = BenchmarkReplay::forResults(csv);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->benchmark, "barn");
  EXPECT_EQ(back->rooms, kBarn);
  EXPECT_TRUE(back->params.empty());
  EXPECT_FALSE(back->goal_m);

  // The run rebuilt from the file is the evaluation's own, row and score.
  const Benchmark barn = Benchmark::load("barn");
  const Parameters p = barn.parametersFor("sech", nlohmann::json(), "");
  GeneratedRoom room{"world_50", "", sim::importWorld(kBarn + "/world_50.world", p).room};
  barn.prepare(room);
  Evaluator evaluator({"sech"}, p, 1);
  evaluator.setMethodParameters({{"sech", p}});
  std::vector<RunMetrics> rows = {evaluator.runOne(room, "sech")};
  barn.score(rows, barn.readReference(kBarn, nullptr), nullptr);
  RunMetrics rebuilt;
  const std::string path = back->record("world_50", "sech", (dir / "replays").string(), &rebuilt);
  EXPECT_TRUE(fs::is_regular_file(path)) << path;
  EXPECT_TRUE(rebuilt.sameOutcome(rows.front())) << rebuilt.status << " " << rows.front().status;
  ASSERT_TRUE(rebuilt.score);

  // A world that is not there, and a damaged file: one line naming what and where.
  EXPECT_THROW((void)back->record("world_9999", "sech", dir.string()), Error);
  std::ofstream(BenchmarkReplay::pathFor(csv)) << "{\"benchmark\": \"barn\", \"roomz\": 1}";
  try {
    (void)BenchmarkReplay::forResults(csv);
    ADD_FAILURE() << "a damaged file was read";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(BenchmarkReplay::pathFor(csv), 0), 0u) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos);
  }
  fs::remove_all(dir);
}

// BARN as its repository lays it out: world_N.world beside path_files/path_N.npy, no CSV. The
// lengths measured from the cells are the CSV's (which was computed from the same files).
TEST(BarnProtocol, ReferencePathsFromNpyAsTheCsv) {
  const Benchmark barn = Benchmark::load("barn");
  const auto from_csv = barn.readReference(kBarn, nullptr);
  ASSERT_EQ(from_csv.size(), 12u);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("apfm_barn_npy_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::filesystem::copy(std::filesystem::path(kBarn) / "path_files", dir / "path_files");
  std::vector<std::string> warnings;
  const auto from_npy = barn.readReference(dir.string(), &warnings);
  EXPECT_TRUE(warnings.empty());
  ASSERT_EQ(from_npy.size(), from_csv.size());
  for (const auto& [room, length] : from_csv) {
    ASSERT_TRUE(from_npy.count(room)) << room;
    EXPECT_NEAR(from_npy.at(room), length, 1e-5) << room;
  }
  // A file that is no array is named.
  { std::ofstream(dir / "path_files" / "path_7.npy") << "not numpy"; }
  try {
    barn.readReference(dir.string(), nullptr);
    ADD_FAILURE() << "a bad .npy was read";
  } catch (const apfm::Error& error) {
    EXPECT_NE(std::string(error.what()).find("path_7.npy: not a NumPy"), std::string::npos)
        << error.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(NpyArray, ReadsTypesAndRejectsDamage) {
  // '<f4' of shape (3,), written by hand from the format's description.
  std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (3,), }";
  while ((10 + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  std::string bytes("\x93NUMPY\x01\x00", 8);
  bytes += static_cast<char>(header.size() & 0xff);
  bytes += static_cast<char>(header.size() >> 8);
  bytes += header;
  for (float v : {1.5f, -2.0f, 4.25f}) bytes.append(reinterpret_cast<const char*>(&v), 4);
  const NpyArray a = NpyArray::parse(bytes, "a.npy");
  ASSERT_EQ(a.shape(), std::vector<std::size_t>{3});
  EXPECT_EQ(a.values(), (std::vector<double>{1.5, -2.0, 4.25}));
  // Cut short: the values announced are not there.
  EXPECT_THROW(NpyArray::parse(bytes.substr(0, bytes.size() - 2), "a.npy"), apfm::Error);
  std::string fortran = bytes;
  fortran.replace(fortran.find("False"), 5, "True ");
  EXPECT_THROW(NpyArray::parse(fortran, "a.npy"), apfm::Error);
}

}  // namespace
}  // namespace apfm::eval
