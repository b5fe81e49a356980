#include "apfm/run_resolver.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "apfm/error.h"
#include "apfm/forces_file.h"
#include "apfm/kernel.h"
#include "apfm/obstacle_detector.h"

namespace apfm {
namespace {

const std::string kPaperNode = std::string(APFM_SAMPLES_DIR) + "/paper_node/paper_node_small.json";

TEST(RunResolver, OwnParametersReproduceTheRecordedFields) {
  // The sample was written by `apfm fields` with the defaults, angles rounded to whole degrees.
  const apfm::Run in = readForcesFile(kPaperNode);
  const apfm::Run out = resolveRun(in, Parameters{}, kPaperNode);
  ASSERT_EQ(out.frames.size(), in.frames.size());
  for (std::size_t i = 0; i < in.frames.size(); ++i) {
    ASSERT_EQ(out.frames[i].total.size(), in.frames[i].total.size());
    for (std::size_t j = 0; j < in.frames[i].total.size(); ++j) {
      EXPECT_EQ(out.frames[i].total[j].angle_deg, in.frames[i].total[j].angle_deg);
      EXPECT_NEAR(out.frames[i].total[j].magnitude, in.frames[i].total[j].magnitude,
                  1e-9 * std::max(1.0, std::abs(in.frames[i].total[j].magnitude)));
    }
  }
  EXPECT_TRUE(changedSafeDirections(in, out).empty());
  EXPECT_EQ(out.meta->parameters, Parameters{});
}

TEST(RunResolver, OtherParametersChangeTheSafeDirection) {
  const apfm::Run in = readForcesFile(kPaperNode);
  Parameters p;
  p.goal_deg = 90;
  const apfm::Run out = resolveRun(in, p, kPaperNode);
  EXPECT_EQ(changedSafeDirections(in, out).size(), in.frames.size());
}

TEST(RunResolver, RecordedSafeAngleFallsBackToTheSmallestTotal) {
  Frame f;
  f.total = {{-1, 3.0}, {0, 1.0}, {359, 0.5}, {1, 0.5}};
  EXPECT_EQ(recordedSafeAngleDeg(f), -1.0);  // 359 is -1 deg: equally far from 0, the first
  // The spec's tie rule, not a plain minimum: the tied beam nearer the goal wins.
  EXPECT_EQ(recordedSafeAngleDeg(f, 10.0), 1.0);
  EXPECT_EQ(recordedSafeAngleDeg(f, -10.0), -1.0);
  // Totals within 1e-9 relative count as a tie too.
  f.total = {{-20, 0.5}, {3, 0.5 + 1e-12}};
  EXPECT_EQ(recordedSafeAngleDeg(f), 3.0);
  f.safe_angle_deg = 12.0;
  EXPECT_EQ(recordedSafeAngleDeg(f), 12.0);
  EXPECT_FALSE(recordedSafeAngleDeg(Frame{}).has_value());
}

TEST(RunResolver, ObstacleAmplitudeIsTheSpecsOneRule) {
  const Kernel& laplace = kernelByName("laplace");
  EXPECT_NEAR(obstacleAmplitude(1.0, 0.5, laplace), 0.5 * std::exp(std::sqrt(2.0)), 1e-12);
  EXPECT_NEAR(obstacleAmplitude(1.0, 0.25, kernelByName("gaussian")), 0.75 * std::exp(0.5), 1e-12);
}

TEST(RunResolver, ARunWithoutScansIsAnError) {
  apfm::Run in;
  in.frames.resize(2);
  EXPECT_THROW(resolveRun(in, Parameters{}, "x.json"), Error);
}

}  // namespace
}  // namespace apfm
