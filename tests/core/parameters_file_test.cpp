#include "apfm/parameters_file.h"

#include <gtest/gtest.h>

#include "apfm/angles.h"
#include "apfm/scan_file.h"
#include "temp_files.h"

namespace apfm {
namespace {

using test::errorOf;
using testing::HasSubstr;

TEST(ParametersFile, MissingNamesKeepDefaults) {
  test::TempDir dir;
  const Parameters p =
      readParametersFile(dir.write("p.json", R"({"step_time": 1.4, "kernel": "sech", "seed": 9})"));
  Parameters want;
  want.step_time = 1.4;
  want.kernel = "sech";
  want.seed = 9;
  EXPECT_EQ(p, want);
}

TEST(ParametersFile, RoundTripsEveryName) {
  Parameters p;
  p.threshold = 0.8;
  p.max_steps = 42;
  p.method = "apf";
  p.lidar_beams = 720;
  p.lidar_increment_deg = 0.5;
  const Parameters back = parametersFromJson(parametersToJson(p), JsonPath("mem"));
  EXPECT_EQ(back, p);
  EXPECT_EQ(parametersToJson(p).size(), 20u);
}

// planner_cpu is written only when it is not the default, so that older files stay as they were.
TEST(ParametersFile, PlannerCpuIsAutoOrAny) {
  Parameters p;
  EXPECT_FALSE(parametersToJson(p).contains("planner_cpu"));
  p.planner_cpu = "any";
  EXPECT_EQ(parametersToJson(p).at("planner_cpu"), "any");
  EXPECT_EQ(parametersFromJson(parametersToJson(p), JsonPath("mem")), p);
  EXPECT_THAT(errorOf([] {
                parametersFromJson({{"planner_cpu", "one"}}, JsonPath("mem"));
              }),
              HasSubstr("planner_cpu"));
}

TEST(ParametersFile, ErrorsNameTheFileAndTheKey) {
  test::TempDir dir;
  auto err = [&](const std::string& text) {
    return errorOf([&] { readParametersFile(dir.write("p.json", text)); });
  };
  EXPECT_THAT(err(R"({"treshold": 1})"), HasSubstr("p.json: treshold: unknown parameter"));
  EXPECT_THAT(err(R"({"gamma": "big"})"), HasSubstr("gamma: expected a number, found a string"));
  EXPECT_THAT(err(R"({"threshold": -1})"), HasSubstr("threshold"));
  EXPECT_THAT(err(R"({"range_max": 0})"), HasSubstr("range_max"));
  EXPECT_THAT(err(R"({"kernel": "cauchy"})"), HasSubstr("unknown kernel 'cauchy'"));
  EXPECT_THAT(err(R"({"max_steps": 2.5})"), HasSubstr("max_steps: expected a whole number"));
  EXPECT_THAT(err(R"([1, 2])"), HasSubstr("expected an object"));
  EXPECT_THAT(err(R"({"gamma": 1e999})"),
              HasSubstr("line 1, column 11: number out of range: 1e999"));
}

TEST(ScanFile, ReadsNullsAndRange) {
  test::TempDir dir;
  const Scan s = readScanFile(dir.write(
      "s.json",
      R"({"angle_min_deg": -90, "angle_increment_deg": 0.5, "range_max": 3.5, "ranges": [1, null, 2]})"));
  EXPECT_NEAR(radToDeg(s.angle_min_rad), -90, 1e-12);
  EXPECT_NEAR(radToDeg(s.increment_rad), 0.5, 1e-12);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_TRUE(std::isnan(s.ranges_m[1]));
  EXPECT_EQ(s.range_max_m, 3.5);
  const nlohmann::json back = scanToJson(s);
  EXPECT_TRUE(back["ranges"][1].is_null());
  EXPECT_EQ(back["angle_min_deg"], -90.0);
}

TEST(ScanFile, Errors) {
  test::TempDir dir;
  auto err = [&](const std::string& text) {
    return errorOf([&] { readScanFile(dir.write("s.json", text)); });
  };
  EXPECT_THAT(err(R"({"angle_min_deg": 0, "angle_increment_deg": 0, "ranges": [1]})"),
              HasSubstr("s.json: angle_increment_deg: the increment must not be zero"));
  EXPECT_THAT(err(R"({"angle_min_deg": 0, "angle_increment_deg": 1, "ranges": []})"),
              HasSubstr("ranges: a scan needs at least one beam"));
  EXPECT_THAT(err(R"({"angle_min_deg": 0, "angle_increment_deg": 1, "ranges": [1, "2"]})"),
              HasSubstr("ranges[1]: expected a number or null"));
  EXPECT_THAT(err(R"({"angle_increment_deg": 1, "ranges": [1]})"),
              HasSubstr("missing key 'angle_min_deg'"));
  EXPECT_THAT(err(R"({"angle_min_deg": 0, "angle_increment_deg": 1, "ranges": [1e400]})"),
              HasSubstr("number out of range"));
}

}  // namespace
}  // namespace apfm
