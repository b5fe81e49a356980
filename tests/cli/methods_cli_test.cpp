// The method registry is the one list: every method in it runs through every command.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "apfm/method_registry.h"
#include "cli_runner.h"

namespace {

using testing::HasSubstr;
using Result = apfm::test::CliResult;

std::string sample(const std::string& rel) { return std::string(APFM_SAMPLES_DIR) + "/" + rel; }

std::string temp(const std::string& name) {
  return testing::TempDir() + "/" + std::to_string(getpid()) + "_methods_" + name;
}

// The word a user gives: exec with the sample planner.
std::string wordOf(const apfm::Method& m) {
  if (std::string_view(m.name) != "exec") return m.name;
  return "exec:/usr/bin/python3 " + sample("planners/open_space.py");
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

TEST(MethodsCli, EveryRegisteredMethodRunsThroughEveryCommand) {
  const std::string params = temp("params.json");
  std::ofstream(params) << R"({"max_steps": 30})";
  for (const apfm::Method& m : apfm::methods()) {
    const std::string word = wordOf(m), method = " --method " + quoted(word);
    SCOPED_TRACE(word);

    const Result fields =
        apfm::test::runApfm("fields --scan " + sample("scans/two_obstacles.json") + method);
    ASSERT_EQ(fields.exit_code, 0) << fields.err;
    const auto f = nlohmann::json::parse(fields.out);
    EXPECT_TRUE(f.contains("safe_angle_deg") || f.contains("command"));
    EXPECT_EQ(f["total"].empty(), m.fields == nullptr);

    const Result scan = apfm::test::runApfm("scan --room " + sample("rooms/cluttered.json") +
                                            " --pose 0,0,0" + method);
    ASSERT_EQ(scan.exit_code, 0) << scan.err;
    EXPECT_TRUE(nlohmann::json::parse(scan.out).contains("scan"));

    const std::string run = temp(std::string(m.name) + ".json");
    const Result sim = apfm::test::runApfm("simulate --room " + sample("rooms/cluttered.json") +
                                           " --out " + run + " --params " + params + method);
    ASSERT_EQ(sim.exit_code, 0) << sim.err;
    const auto summary = nlohmann::json::parse(sim.out);
    EXPECT_NE(summary["status"], "planner_error") << sim.err;
    EXPECT_GE(summary["steps"].get<int>(), 1);

    // resolve re-solves (fields) or re-decides (the others) every frame, to JSON and MCAP; with
    // the run's own method and parameters nothing changes.
    for (const std::string ext : {".json", ".mcap"}) {
      const Result resolve =
          apfm::test::runApfm("resolve " + run + " --out " + temp("resolved" + ext) + method);
      ASSERT_EQ(resolve.exit_code, 0) << resolve.err;
      const auto r = nlohmann::json::parse(resolve.out);
      EXPECT_EQ(r["frames"], summary["steps"]);
      EXPECT_EQ(r["changed_safe_direction"], nlohmann::json::array()) << ext;
    }
    std::ifstream resolved(temp("resolved.json"));
    const auto doc = nlohmann::json::parse(resolved);
    const auto& first = doc["forces"][0];
    EXPECT_TRUE(first.contains("safe_angle_deg") || first.contains("command"));
    EXPECT_EQ(first["total"].empty(), m.fields == nullptr);

    const std::string csv = temp("results.csv");
    const Result eval = apfm::test::runApfm("evaluate --generate 2 --methods " + quoted(word) +
                                            " --params " + params + " --out " + csv);
    ASSERT_EQ(eval.exit_code, 0) << eval.err;
    std::ifstream in(csv);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_THAT(text, HasSubstr(std::string(m.name)));
    std::filesystem::remove(run);
  }
}

TEST(MethodsCli, TheFieldsBenchmarkListsTheRegistrysMethodsWithFields) {
#ifndef APFM_BENCH_EXE
  GTEST_SKIP() << "built without the benchmarks";
#else
  const Result list =
      apfm::test::runCommand(std::string(APFM_BENCH_EXE) + " --benchmark_list_tests=true");
  ASSERT_EQ(list.exit_code, 0) << list.err;
  std::set<std::string> listed;
  std::istringstream lines(list.out);
  for (std::string line; std::getline(lines, line);) {
    if (line.starts_with("fields_")) listed.insert(line);
  }
  std::set<std::string> expected;
  for (const apfm::Method& m : apfm::methods()) {
    if (!m.fields) continue;
    for (const char* kind : {"/baseline", "/ours", "/ours_alloc"}) {
      expected.insert(std::string("fields_") + m.name + kind);
    }
  }
  EXPECT_EQ(listed, expected);
#endif
}

TEST(MethodsCli, AFailingPlannerIsPlannerErrorAndEvaluateGoesOn) {
  const std::string planner = temp("dies.py");
  std::ofstream(planner) << "import sys\nsys.stdin.readline()\nprint('{\"safe_angle_deg\": 0}', "
                            "flush=True)\nsys.stdin.readline()\nsys.exit(4)\n";
  const std::string run = temp("dies.json");
  const std::string word = quoted("exec:/usr/bin/python3 " + planner);
  const Result sim = apfm::test::runApfm("simulate --room " + sample("rooms/cluttered.json") +
                                         " --out " + run + " --method " + word);
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  EXPECT_EQ(nlohmann::json::parse(sim.out)["status"], "planner_error");
  EXPECT_THAT(sim.err, HasSubstr("step 1: the planner '/usr/bin/python3' exited with status 4"));
  // The frame before it is kept in the recording.
  std::ifstream in(run);
  const auto rec = nlohmann::json::parse(in);
  EXPECT_EQ(rec["forces"].size(), 1u);
  EXPECT_EQ(rec["meta"]["status"], "planner_error");
  // A planner that fails at once leaves a recording of no frame (no crash, no frame repeated).
  const Result at_once =
      apfm::test::runApfm("simulate --room " + sample("rooms/cluttered.json") + " --out " + run +
                          " --method " + quoted("exec:/usr/bin/false"));
  ASSERT_EQ(at_once.exit_code, 0) << at_once.err;
  EXPECT_THAT(at_once.err, HasSubstr("step 0: "));
  std::ifstream again(run);
  EXPECT_EQ(nlohmann::json::parse(again)["forces"].size(), 0u);

  const std::string csv = temp("dies.csv");
  const Result eval =
      apfm::test::runApfm("evaluate --generate 2 --methods laplace," + word + " --out " + csv);
  ASSERT_EQ(eval.exit_code, 0) << eval.err;
  std::ifstream rows(csv);
  const std::string text((std::istreambuf_iterator<char>(rows)), std::istreambuf_iterator<char>());
  EXPECT_THAT(text, HasSubstr("planner_error"));
  EXPECT_THAT(text, HasSubstr("laplace"));
}

}  // namespace
