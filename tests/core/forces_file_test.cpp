#include "apfm/forces_file.h"

#include <gtest/gtest.h>

#include "apfm/error.h"
#include "apfm/json_file.h"
#include "apfm/planner.h"
#include "temp_files.h"
#include "test_scans.h"

namespace apfm {
namespace {

using test::errorOf;
using testing::HasSubstr;

// The paper's node: fields from -179 to 180 in the order it writes them, plus `lidar`.
std::string paperNodeText(bool zero_to_359) {
  nlohmann::json forces = nlohmann::json::array();
  nlohmann::json lidar = nlohmann::json::array();
  for (int f = 0; f < 3; ++f) {
    nlohmann::json rep = nlohmann::json::array(), tot = nlohmann::json::array(),
                   samples = nlohmann::json::array();
    for (int i = 0; i < 360; ++i) {
      const int angle = zero_to_359 ? i : -179 + i;
      rep.push_back({{"angle", angle}, {"magnitude", 0.5 * f + i * 0.01}});
      tot.push_back({{"angle", angle}, {"magnitude", 1.0 + f + i * 0.02}});
      samples.push_back({{"angle", angle}, {"distance", i == 10 ? 6.0 : 2.0 + 0.001 * i}});
    }
    forces.push_back({{"repulsive", rep},
                      {"attractive", {{{"angle", 179}, {"magnitude", 1.7672801020674394}}}},
                      {"total", tot}});
    lidar.push_back({{"samples", samples}});
  }
  return nlohmann::json{{"forces", forces}, {"lidar", lidar}}.dump(4);
}

TEST(ForcesFile, ReadsThePaperNodeFormatInBothConventions) {
  test::TempDir dir;
  for (bool zero : {false, true}) {
    const apfm::Run run = readForcesFile(dir.write("node.json", paperNodeText(zero)));
    ASSERT_EQ(run.frames.size(), 3u);
    EXPECT_FALSE(run.meta.has_value());
    const Frame& f = run.frames[2];
    ASSERT_EQ(f.repulsive.size(), 360u);
    ASSERT_EQ(f.attractive.size(), 1u);
    EXPECT_EQ(f.attractive[0], (FieldSample{179, 1.7672801020674394}));
    EXPECT_EQ(f.total[5], (FieldSample{zero ? 5.0 : -174.0, 3.0 + 5 * 0.02}));
    ASSERT_TRUE(f.scan.has_value());
    EXPECT_EQ(f.scan->size(), 360u);
    EXPECT_NEAR(radToDeg(f.scan->angle_min_rad), zero ? 0.0 : -179.0, 1e-12);
    EXPECT_NEAR(radToDeg(f.scan->increment_rad), 1.0, 1e-12);
    EXPECT_DOUBLE_EQ(f.scan->ranges_m[3], 2.003);
    EXPECT_FALSE(f.pose_world.has_value());
    EXPECT_TRUE(run.warnings.empty());
  }
}

TEST(ForcesFile, RecordingRoundTripsExactly) {
  Scan scan = test::makeScan();
  for (int d = -20; d <= 5; ++d) scan.ranges_m[test::paperBeam(d)] = 0.6 + 0.01 * d;
  scan.ranges_m[7] = NAN;
  scan.range_max_m = 6.0;
  const Parameters params;
  apfm::Run run;
  for (int i = 0; i < 4; ++i) {
    Frame f = frameFromSolution(scan, makePlanner(params)->solve(scan));
    f.time_s = i * 1.0;
    f.pose_world = Pose2D{0.1 * i, -0.02 * i, degToRad(3.0)};
    run.frames.push_back(f);
  }
  run.meta = RecordingMeta{};
  run.meta->parameters = params;
  run.meta->room = {{"room", {{"width", 7.4}, {"height", 7.4}}}};
  run.meta->status = "reached";
  run.meta->final_pose = Pose2D{0.4, 0.0, 0.0};

  test::TempDir dir;
  writeForcesFile(dir.file("run.json"), run);
  const apfm::Run back = readForcesFile(dir.file("run.json"));
  ASSERT_EQ(back.frames.size(), run.frames.size());
  for (std::size_t i = 0; i < run.frames.size(); ++i) {
    const Frame& a = run.frames[i];
    const Frame& b = back.frames[i];
    EXPECT_EQ(a.repulsive, b.repulsive);
    EXPECT_EQ(a.attractive, b.attractive);
    EXPECT_EQ(a.total, b.total);
    EXPECT_EQ(a.time_s, b.time_s);
    ASSERT_TRUE(b.pose_world);
    EXPECT_DOUBLE_EQ(a.pose_world->x_m, b.pose_world->x_m);
    EXPECT_NEAR(a.pose_world->yaw_rad, b.pose_world->yaw_rad, 1e-15);
    EXPECT_EQ(a.safe_angle_deg, b.safe_angle_deg);
    ASSERT_TRUE(b.obstacles && b.obstacles->size() == a.obstacles->size());
    EXPECT_EQ((*b.obstacles)[0].first_beam, (*a.obstacles)[0].first_beam);
    EXPECT_DOUBLE_EQ((*b.obstacles)[0].amplitude, (*a.obstacles)[0].amplitude);
    ASSERT_TRUE(b.scan);
    // No return is written as range_max, as the paper's node does.
    EXPECT_EQ(b.scan->ranges_m[7], 6.0);
    EXPECT_EQ(b.scan->ranges_m[100], a.scan->ranges_m[100]);
  }
  ASSERT_TRUE(back.meta);
  EXPECT_EQ(back.meta->status, "reached");
  EXPECT_EQ(back.meta->parameters, params);
  EXPECT_EQ(back.meta->room, run.meta->room);
  // Written twice, the same bytes.
  writeForcesFile(dir.file("run2.json"), back);
  EXPECT_EQ(readTextFile(dir.file("run.json")), readTextFile(dir.file("run2.json")));
}

TEST(ForcesFile, ErrorsGiveTheJsonPath) {
  test::TempDir dir;
  auto err = [&](const std::string& text) {
    return errorOf([&] { readForcesFile(dir.write("f.json", text)); });
  };
  EXPECT_THAT(err(R"({"force": []})"), HasSubstr("f.json: missing key 'forces'"));
  EXPECT_THAT(err(R"([])"), HasSubstr("expected an object, found an array"));
  EXPECT_THAT(
      err(R"({"forces": [{"repulsive": [], "attractive": [], "total": [{"angle": 1, "magnitude": "x"}]}]})"),
      HasSubstr("forces[0].total[0].magnitude: expected a number, found a string"));
  EXPECT_THAT(err(R"({"forces": [{"repulsive": [], "attractive": []}]})"),
              HasSubstr("forces[0]: missing key 'total'"));
  EXPECT_THAT(err(R"({"forces": [], "lidar": [{"samples": [{"angle": 1}]}]})"),
              HasSubstr("lidar[0].samples[0]: missing key 'distance'"));
  EXPECT_THAT(err(R"({"forces": [)"), HasSubstr("f.json: line 1, column"));
}

TEST(ForcesFile, NewerVersionLoadsWithAWarning) {
  test::TempDir dir;
  const apfm::Run run = readForcesFile(
      dir.write("v.json",
                R"({"meta": {"format": "apfm-recording", "version": 7, "parameters": {"warp": 9}},
          "forces": [{"repulsive": [], "attractive": [], "total": [], "new_key": 1}]})"));
  EXPECT_EQ(run.frames.size(), 1u);
  ASSERT_GE(run.warnings.size(), 1u);
  EXPECT_THAT(run.warnings[0], HasSubstr("newer"));
}

TEST(ForcesFile, CancelStopsTheRead) {
  test::TempDir dir;
  std::atomic<bool> cancel{true};
  EXPECT_THAT(
      errorOf([&] { readForcesFile(dir.write("c.json", paperNodeText(false)), {}, &cancel); }),
      HasSubstr("cancelled"));
}

}  // namespace
}  // namespace apfm
