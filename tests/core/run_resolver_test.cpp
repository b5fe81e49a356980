#include "apfm/run_resolver.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "apfm/error.h"
#include "apfm/forces_file.h"
#include "apfm/kernel.h"
#include "apfm/obstacle_detector.h"
#include "apfm/planner.h"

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

// `frames` frames of 90 beams without fields, a wall that comes and goes, every seventh frame
// without a scan; the odd frames' scans are held compactly, as a bag's in the plotter.
apfm::Run longRun(std::size_t frames) {
  apfm::Run run;
  run.frames.resize(frames);
  for (std::size_t k = 0; k < frames; ++k) {
    Frame& f = run.frames[k];
    f.time_s = 0.1 * static_cast<double>(k);
    f.pose_world = Pose2D{0.01 * static_cast<double>(k), 0.0, 0.0};
    if (k % 7 == 3) continue;
    Scan scan;
    scan.angle_min_rad = -M_PI + 2.0 * M_PI / 90;
    scan.increment_rad = 2.0 * M_PI / 90;
    scan.ranges_m.assign(90, 2.5);
    for (std::size_t i = 40; i < 50; ++i) {
      scan.ranges_m[i] = 0.5 + 0.4 * std::abs(std::sin(0.05 * static_cast<double>(k)));
    }
    scan.ranges_m[(k * 11) % 90] = 0.75;
    f.scan = std::move(scan);
  }
  return run;
}

bool sameFields(const FieldSeries& a, const FieldSeries& b) {
  return a.size() == b.size() &&
         std::equal(a.begin(), a.end(), b.begin(), [](const FieldSample& x, const FieldSample& y) {
           return x.angle_deg == y.angle_deg && x.magnitude == y.magnitude;
         });
}

TEST(RunResolver, FramesSolvedOnThreadsComeInOrderAsAloneSolved) {
  const apfm::Run in = longRun(3001);
  const auto planner = makePlanner(Parameters{});
  for (unsigned threads : {1u, 2u, 4u}) {
    std::size_t next = 0;
    bool in_order = true;
    bool same = true;
    const std::size_t solved =
        resolveFrames(
            in, Parameters{}, "long",
            [&](std::size_t i, Frame&& f) {
              in_order = in_order && i == next++;
              const Frame& original = in.frames[i];
              if (!original.scan) {
                same = same && f.total.empty() && !f.scan && f.time_s == original.time_s;
                return;
              }
              const Frame alone = frameFromSolution(*original.scan, planner->solve(*original.scan));
              same = same && sameFields(f.total, alone.total) &&
                     sameFields(f.repulsive, alone.repulsive) &&
                     f.safe_angle_deg == alone.safe_angle_deg &&
                     f.obstacles->size() == alone.obstacles->size() &&
                     f.time_s == original.time_s && f.pose_world == original.pose_world;
            },
            threads)
            .solved;
    EXPECT_TRUE(in_order) << threads;
    EXPECT_TRUE(same) << threads;
    EXPECT_EQ(next, in.frames.size()) << threads;
    EXPECT_EQ(solved, in.frames.size() - (in.frames.size() + 3) / 7) << threads;
  }
  // resolveRun is the same frames, held.
  const apfm::Run held = resolveRun(in, Parameters{}, "long");
  ASSERT_EQ(held.frames.size(), in.frames.size());
  EXPECT_EQ(held.warnings.size(), 1u);
  EXPECT_TRUE(
      sameFields(held.frames[1].total,
                 frameFromSolution(*in.frames[1].scan, planner->solve(*in.frames[1].scan)).total));
}

TEST(RunResolver, AFailingSinkStopsEveryThread) {
  const apfm::Run in = longRun(5000);
  std::size_t calls = 0;
  EXPECT_THROW(resolveFrames(
                   in, Parameters{}, "long",
                   [&](std::size_t i, Frame&&) {
                     ++calls;
                     if (i == 1200) throw Error("disk full");
                   },
                   2),
               Error);
  EXPECT_EQ(calls, 1201u);
  // A scan the planner refuses stops the run the same way (the error reaches the caller).
  apfm::Run bad = longRun(3000);
  bad.frames[2500].scan->increment_rad = 0.0;
  bad.frames[2500].scan->ranges_m.clear();
  std::size_t seen = 0;
  EXPECT_THROW(resolveFrames(
                   bad, Parameters{}, "bad", [&](std::size_t, Frame&&) { ++seen; }, 2),
               Error);
  EXPECT_LE(seen, 2500u);
  Parameters invalid;
  invalid.range_max = -1.0;
  EXPECT_THROW(resolveFrames(in, invalid, "long", [](std::size_t, Frame&&) {}), Error);
}

TEST(RunResolver, TheBaseIsTheRecordingsParametersOrTheDefaultsWithABagsRange) {
  apfm::Run bag;
  Frame f;
  f.scan = Scan{};
  f.scan->ranges_m = {1.0, 2.0};
  f.scan->range_max_m = 12.5;
  bag.frames.push_back(f);
  EXPECT_EQ(resolveBase(bag).parameters, Parameters{});
  EXPECT_EQ(resolveBase(bag).sensor_range_m, 12.5);
  // A recording's own parameters, and its scans' range is not the sensor's to override them.
  apfm::Run recording = bag;
  recording.meta = RecordingMeta{};
  recording.meta->parameters = Parameters{};
  recording.meta->parameters->threshold = 0.7;
  EXPECT_EQ(resolveBase(recording).parameters.threshold, 0.7);
  EXPECT_FALSE(resolveBase(recording).sensor_range_m);
  // A paper-node file: no meta, no lidar.
  const apfm::Run paper = readForcesFile(kPaperNode);
  EXPECT_EQ(resolveBase(paper).parameters, Parameters{});
  EXPECT_EQ(resolveBase(paper).sensor_range_m,
            paper.frames[0].scan ? paper.frames[0].scan->range_max_m : std::nullopt);
  EXPECT_FALSE(resolveBase(apfm::Run{}).sensor_range_m);
}

TEST(RunResolver, ARunWithoutScansIsAnError) {
  apfm::Run in;
  in.frames.resize(2);
  EXPECT_THROW(resolveRun(in, Parameters{}, "x.json"), Error);
}

}  // namespace
}  // namespace apfm
