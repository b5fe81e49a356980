// Every usage error of `apfm` as a row: argv, the exit code, the words its one stderr line must
// hold. Rows whose command would write something also check that nothing was written.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_runner.h"

namespace {

namespace fs = std::filesystem;
using testing::HasSubstr;

using Result = apfm::test::CliResult;

Result apfm(const std::string& args) { return apfm::test::runApfm(args); }

/// A folder of this test's files; {D} in a row's argv stands for it.
const std::string& dir() {
  static const std::string d = [] {
    const std::string path = testing::TempDir() + "/apfm_usage_" + std::to_string(getpid());
    fs::remove_all(path);
    fs::create_directories(path);
    auto write = [&](const std::string& name, const std::string& text) {
      std::ofstream(path + "/" + name, std::ios::binary) << text;
    };
    const std::string header =
        "room,difficulty,method,status,steps,path_length_m,path_efficiency,min_clearance_m,"
        "mean_clearance_m,heading_oscillation_deg,mean_compute_us,max_compute_us\n";
    write("a.csv", header + "r1,easy,laplace,reached,10,1,1,0.1,0.2,1,5,6\n");
    write("b.csv", header +
                       "r1,easy,laplace,reached,10,1,1,0.1,0.2,1,5,6\n"
                       "r2,easy,laplace,reached,10,1,1,0.1,0.2,1,5,6\n");
    // Python's json.dumps of a ROS LaserScan: no return is Infinity.
    write("inf_scan.json",
          R"({"angle_min_deg": -179, "angle_increment_deg": 1, "ranges": [1.0, Infinity]})");
    write("nan_scan.json",
          R"({"angle_min_deg": -179, "angle_increment_deg": 1, "ranges": [NaN, 1.0]})");
    return path;
  }();
  return d;
}

std::string expand(std::string text) {
  const std::string samples = APFM_SAMPLES_DIR;
  for (const auto& [key, value] :
       std::vector<std::pair<std::string, std::string>>{{"{D}", dir()}, {"{S}", samples}}) {
    for (std::size_t at; (at = text.find(key)) != std::string::npos;) text.replace(at, 3, value);
  }
  return text;
}

struct Row {
  std::string args;  ///< {D}: the test folder, {S}: samples/
  int exit_code;
  std::vector<std::string> words;  ///< each must be in the one stderr line
  std::string not_written;         ///< a path that must not exist afterwards ("" for none)
};

void PrintTo(const Row& row, std::ostream* os) { *os << "apfm " << row.args; }

const char* const kScan = "--scan {S}/scans/two_obstacles.json";

std::vector<Row> rows() {
  const std::string scan = kScan;
  return {
      // No command, an unknown one, a mistyped one.
      {"", 2, {"apfm: give a command", "fields", "simulate"}, ""},
      {"frobnicate", 2, {"unknown command 'frobnicate'", "commands: fields"}, ""},
      {"feilds " + scan, 2, {"unknown command 'feilds'", "did you mean fields?"}, ""},
      {"evaluate mrege {D}/a.csv", 2, {"did you mean merge?"}, ""},
      // Unknown options, with the nearest known one.
      {"--bogus", 2, {"apfm: unknown option --bogus"}, ""},
      {"fields --bogus " + scan, 2, {"apfm: fields: unknown option --bogus"}, ""},
      {"fields " + scan + " --prety", 2, {"unknown option --prety", "did you mean --pretty?"}, ""},
      {"fields " + scan + " --treshold 1", 2, {"did you mean --threshold?"}, ""},
      {"simulate --room {S}/rooms/corridor.json --otu {D}/x.json",
       2,
       {"unknown option --otu", "did you mean --out?"},
       "{D}/x.json"},
      {"fields " + scan + " stray", 2, {"fields: unexpected argument 'stray'"}, ""},
      {"inspect {D}/a.csv {D}/b.csv", 2, {"inspect: unexpected argument", "b.csv"}, ""},
      // Values of the wrong kind, missing values, missing options.
      {"fields " + scan + " --threshold abc", 2, {"--threshold: 'abc' is not a number"}, ""},
      {"fields " + scan + " --threshold=abc", 2, {"--threshold: 'abc' is not a number"}, ""},
      {"generate --count many --out {D}/g1",
       2,
       {"--count: 'many' is not a whole number"},
       "{D}/g1"},
      {"fields --scan", 2, {"fields: --scan needs a value"}, ""},
      {"generate --out", 2, {"--out needs a value"}, ""},
      {"fields", 2, {"fields: --scan is required", "Scan file"}, ""},
      {"recover {D}/x.journal", 2, {"recover: --out is required"}, ""},
      {"evaluate merge", 2, {"merge: results is required"}, ""},
      // Out of range.
      {"generate --count 0 --out {D}/g2", 2, {"--count", "0", "not in range 1"}, "{D}/g2"},
      {"generate --count 2 --robot-width -1 --out {D}/g3", 2, {"--robot-width"}, "{D}/g3"},
      {"evaluate --generate -5 --out {D}/e1.csv",
       2,
       {"--generate", "-5", "not in range 1"},
       "{D}/e1.csv"},
      {"evaluate --generate 2 --jobs 0 --out {D}/e2.csv",
       2,
       {"--jobs", "0", "not in range 1"},
       "{D}/e2.csv"},
      {"evaluate --generate 2 --jobs -3 --out {D}/e3.csv",
       2,
       {"--jobs", "-3", "not in range 1"},
       "{D}/e3.csv"},
      {"bench raycast --shapes 2", 2, {"--shapes", "not in range 4"}, ""},
      // Options that exclude each other.
      {"evaluate --rooms {D} --generate 3 --out {D}/e4.csv",
       2,
       {"--rooms", "--generate", "cannot be given together"},
       "{D}/e4.csv"},
      // Checks of the commands themselves.
      {"scan --room {S}/rooms/corridor.json --pose 100,0,0",
       2,
       {"apfm: scan: --pose 100,0,0 is outside the room", "--allow-outside"},
       ""},
      // A room without walls ends where its shapes do (the paper room: walls as boxes).
      {"scan --room {S}/rooms/paper_room.json --pose 100,0,0",
       2,
       {"apfm: scan: --pose 100,0,0 is outside the room (no walls; its shapes span x",
        "--allow-outside"},
       ""},
      {"scan --room {S}/rooms/corridor.json --pose 1,2", 2, {"--pose", "X,Y,YAW_DEG"}, ""},
      {"evaluate merge {D}/a.csv {D}/a.csv --out {D}/m1.csv",
       2,
       {"a.csv is given twice"},
       "{D}/m1.csv"},
      {"evaluate merge {D}/a.csv {D}/../" + fs::path(dir()).filename().string() +
           "/a.csv --out {D}/m2.csv",
       2,
       {"is given twice"},
       "{D}/m2.csv"},
      {"evaluate merge {D}/a.csv {D}/b.csv --out {D}/m3.csv",
       2,
       {"a.csv and", "b.csv overlap", "room r1 with laplace"},
       "{D}/m3.csv"},
      {"evaluate --generate 2 --shard 1-2 --out {D}/e5.csv", 2, {"--shard", "I/N"}, "{D}/e5.csv"},
      // Python's Infinity and NaN: JSON has neither; no return is null.
      {"fields --scan {D}/inf_scan.json",
       2,
       {"inf_scan.json: line 1, column", "Infinity", "JSON has no infinity", "null"},
       ""},
      {"fields --scan {D}/nan_scan.json", 2, {"line 1, column", "NaN", "null"}, ""},
      // What must keep exit 0.
      {"--help", 0, {}, ""},
      {"--version", 0, {}, ""},
      {"fields --help", 0, {}, ""},
      {"evaluate merge --help", 0, {}, ""},
      {"scan --room {S}/rooms/corridor.json --pose 100,0,0 --allow-outside", 0, {}, ""},
      {"scan --room {S}/rooms/paper_room.json --pose 0,0,0", 0, {}, ""},
      {"scan --room {S}/rooms/paper_room.json --pose 100,0,0 --allow-outside", 0, {}, ""},
  };
}

class UsageErrors : public testing::TestWithParam<Row> {};

TEST_P(UsageErrors, OneLineExitCodeAndNothingWritten) {
  const Row& row = GetParam();
  const Result r = apfm(expand(row.args));
  EXPECT_EQ(r.exit_code, row.exit_code) << r.err;
  if (row.exit_code == 0) {
    EXPECT_TRUE(r.err.empty()) << r.err;
    return;
  }
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_THAT(r.err, testing::StartsWith("apfm: "));
  for (const std::string& word : row.words) EXPECT_THAT(r.err, HasSubstr(expand(word)));
  EXPECT_TRUE(r.out.empty()) << r.out;
  if (!row.not_written.empty()) {
    EXPECT_FALSE(fs::exists(expand(row.not_written)));
  }
}

std::string rowName(const testing::TestParamInfo<Row>& info) {
  std::string name = std::to_string(info.index) + "_";
  for (char c : info.param.args.substr(0, 40)) {
    name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(Apfm, UsageErrors, testing::ValuesIn(rows()), rowName);

}  // namespace
