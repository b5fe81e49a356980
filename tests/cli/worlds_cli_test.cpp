// The command line on Gazebo worlds as users have them: the TurtleBot3 worlds, --start, --goal,
// --model-path, and a missing model's exit status.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.h"

namespace {

using testing::HasSubstr;

using Result = apfm::test::CliResult;

Result apfm(const std::string& args) { return apfm::test::runApfm(args); }

std::string world(const std::string& name) {
  return std::string(APFM_SAMPLES_DIR) + "/worlds/turtlebot3/worlds/" + name + ".world";
}

std::string temp(const std::string& name) {
  return testing::TempDir() + "/" + std::to_string(getpid()) + "_" + name;
}

// `apfm simulate` runs in each TurtleBot3 world from its launch file's spawn pose and ends the
// way a run without a goal point ends by the paper's rule, or another honest way.
TEST(WorldsCli, SimulateRunsInEveryTurtleBot3World) {
  const std::pair<const char*, const char*> worlds[] = {
      {"turtlebot3_world", "-2.0,-0.5,0"}, {"turtlebot3_house", "-2.0,-0.5,0"},
      {"turtlebot3_dqn_stage1", "0,0,0"},  {"turtlebot3_dqn_stage2", "0,0,0"},
      {"turtlebot3_dqn_stage3", "0,0,0"},  {"turtlebot3_dqn_stage4", "0,0,0"}};
  for (const auto& [name, start] : worlds) {
    const std::string out = temp(std::string(name) + ".run.json");
    const Result r = apfm("simulate --room " + world(name) + " --start " + start + " --out " + out);
    ASSERT_EQ(r.exit_code, 0) << name << ": " << r.err;
    const auto summary = nlohmann::json::parse(r.out);
    EXPECT_THAT(summary["status"].get<std::string>(),
                testing::AnyOf("reached_wall_ahead", "collision", "stuck", "max_steps"))
        << name;
    EXPECT_NE(summary["status"], "reached") << name;  // no goal point: never a bare "reached"
    std::ifstream in(out);
    const auto recording = nlohmann::json::parse(in);
    EXPECT_EQ(recording["meta"]["status"], summary["status"]) << name;
    EXPECT_GT(summary["steps"].get<int>(), 0) << name;
  }
}

TEST(WorldsCli, GoalAndStartReplaceTheRooms) {
  const std::string room = temp("tb3.room.json");
  const Result imported = apfm("import-world " + world("turtlebot3_world") +
                               " --start -2,-0.5,90 --goal 2,0.5 --out " + room);
  ASSERT_EQ(imported.exit_code, 0) << imported.err;
  std::ifstream in(room);
  const auto doc = nlohmann::json::parse(in);
  EXPECT_EQ(doc["start"]["x"], -2.0);
  EXPECT_EQ(doc["start"]["yaw_deg"], 90.0);
  EXPECT_EQ(doc["goal"]["x"], 2.0);
  bool polyline = false;
  for (const auto& o : doc["obstacles"]) polyline = polyline || o["type"] == "polyline";
  EXPECT_TRUE(polyline);  // the wall and hexagons are meshes

  // A goal point: the run ends "reached" when it gets there, never "reached_wall_ahead".
  const Result run = apfm("simulate --room " + std::string(APFM_SAMPLES_DIR) +
                          "/rooms/corridor.json --goal 1.0,0 --out " + temp("goal.run.json"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(nlohmann::json::parse(run.out)["status"], "reached_wall_ahead");

  // Without --start the TurtleBot3 world's origin is a pillar: one line, exit 2.
  const Result inside =
      apfm("import-world " + world("turtlebot3_world") + " --out " + temp("x.json"));
  EXPECT_EQ(inside.exit_code, 2);
  EXPECT_THAT(inside.err, HasSubstr("start: inside obstacles["));
  EXPECT_EQ(
      apfm("simulate --room " + world("turtlebot3_world") + " --start 1,2 --out " + temp("y.json"))
          .exit_code,
      2);
  EXPECT_FALSE(std::filesystem::exists(temp("x.json")));
}

TEST(WorldsCli, AMissingModelIsExitTwoNamingItAndModelPathFindsIt) {
  namespace fs = std::filesystem;
  const fs::path dir = temp("mp");
  fs::create_directories(dir / "lib" / "crate");
  std::ofstream(dir / "lib" / "crate" / "model.config")
      << "<model><name>c</name><sdf version=\"1.7\">model.sdf</sdf></model>";
  std::ofstream(dir / "lib" / "crate" / "model.sdf")
      << "<?xml version=\"1.0\"?><sdf version=\"1.7\"><model name=\"crate\"><static>1</static>"
         "<link name=\"l\"><collision name=\"c\"><pose>0 0 0.25 0 0 0</pose><geometry><box>"
         "<size>0.5 0.5 0.5</size></box></geometry></collision></link></model></sdf>";
  std::ofstream(dir / "w.sdf") << "<?xml version=\"1.0\"?><sdf version=\"1.7\"><world name=\"w\">"
                                  "<include><uri>model://crate</uri><pose>2 0 0 0 0 0</pose>"
                                  "</include></world></sdf>";
  const std::string w = (dir / "w.sdf").string();
  const Result missing = apfm("scan --room " + w + " --pose 0,0,0");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.err, HasSubstr("model 'model://crate'"));
  EXPECT_THAT(missing.err, HasSubstr("searched: "));
  EXPECT_EQ(std::count(missing.err.begin(), missing.err.end(), '\n'), 1);
  const Result found = apfm("scan --room " + w + " --pose 0,0,0 --model-path " +
                            (dir / "none").string() + " --model-path " + (dir / "lib").string());
  ASSERT_EQ(found.exit_code, 0) << found.err;
  const auto scan = nlohmann::json::parse(found.out);
  // Beam 179 points along +x (-179 + 179 = 0): the crate's face at 2 - 0.25.
  EXPECT_NEAR(scan["ranges"][179].get<double>(), 1.75, 1e-9);
}

}  // namespace
