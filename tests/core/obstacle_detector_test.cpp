#include "apfm/obstacle_detector.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_scans.h"

namespace apfm {
namespace {

using test::makeScan;
using test::paperBeam;

std::vector<Obstacle> detect(const Scan& s, const Parameters& p = {}) {
  return detectObstacles(s, cleanRanges(s.ranges_m, p.range_max), p);
}

TEST(DetectObstacles, NoneInAnOpenRoom) { EXPECT_TRUE(detect(makeScan()).empty()); }

TEST(DetectObstacles, ThresholdIsStrict) {
  Scan s = makeScan();
  s.ranges_m[paperBeam(0)] = 1.0;  // exactly the threshold: not blocked
  EXPECT_TRUE(detect(s).empty());
  s.ranges_m[paperBeam(0)] = std::nextafter(1.0, 0.0);
  EXPECT_EQ(detect(s).size(), 1u);
}

TEST(DetectObstacles, SingleBeamObstacleIsEnlargedByTheRobot) {
  Scan s = makeScan();
  s.ranges_m[paperBeam(0)] = 0.5;
  const auto obs = detect(s);
  ASSERT_EQ(obs.size(), 1u);
  EXPECT_EQ(obs[0].first_beam, paperBeam(0));
  EXPECT_EQ(obs[0].count, 1u);
  EXPECT_NEAR(obs[0].center_rad, 0.0, 1e-12);
  EXPECT_NEAR(obs[0].width_rad, degToRad(1.0), 1e-15);
  EXPECT_DOUBLE_EQ(obs[0].distance_m, 0.5);
  // By hand: sigma = atan2(0.5 * tan(0.5 deg) + 0.2 / 2, 0.5)
  //               = atan2(0.5 * 0.00872686779 + 0.1, 0.5) = 0.20577252400984178 rad.
  EXPECT_NEAR(obs[0].sigma_rad, 0.20577252400984178, 1e-15);
}

TEST(DetectObstacles, MeanDistanceAndCentreOfARun) {
  Scan s = makeScan();
  s.ranges_m[paperBeam(20)] = 0.7;
  s.ranges_m[paperBeam(21)] = 0.8;
  s.ranges_m[paperBeam(22)] = 0.9;
  const auto obs = detect(s);
  ASSERT_EQ(obs.size(), 1u);
  EXPECT_EQ(obs[0].count, 3u);
  EXPECT_NEAR(radToDeg(obs[0].center_rad), 21.0, 1e-9);
  EXPECT_NEAR(obs[0].distance_m, 0.8, 1e-15);  // (0.7 + 0.8 + 0.9) / 3
  // By hand: atan2(0.8 * tan(1.5 deg) + 0.1, 0.8) = 0.15004957084106366 rad.
  EXPECT_NEAR(obs[0].sigma_rad, 0.15004957084106366, 1e-14);
}

TEST(DetectObstacles, EvenRunCentreFallsBetweenBeams) {
  Scan s = makeScan();
  s.ranges_m[paperBeam(10)] = 0.5;
  s.ranges_m[paperBeam(11)] = 0.5;
  const auto obs = detect(s);
  ASSERT_EQ(obs.size(), 1u);
  EXPECT_NEAR(radToDeg(obs[0].center_rad), 10.5, 1e-9);
}

TEST(DetectObstacles, RunAcrossTheEndsOfAFullCircleIsOne) {
  Scan s = makeScan();
  // Beams at 178, 179, 180 (the last three) and -179, -178 (the first two): five beams
  // centred on 180 deg.
  for (int d : {178, 179, 180, -179, -178}) s.ranges_m[paperBeam(d)] = 0.5;
  s.ranges_m[paperBeam(0)] = 0.5;
  const auto obs = detect(s);
  ASSERT_EQ(obs.size(), 2u);
  EXPECT_EQ(obs[0].count, 1u);
  const Obstacle& w = obs[1];
  EXPECT_EQ(w.first_beam, paperBeam(178));
  EXPECT_EQ(w.count, 5u);
  // first + (count - 1) / 2 = 357 + 2 = beam 359 + 1 = 180 deg, wrapped into (-pi, pi].
  EXPECT_NEAR(w.center_rad, kPi, 1e-12);
  EXPECT_NEAR(radToDeg(w.width_rad), 5.0, 1e-12);
}

TEST(DetectObstacles, NoWrapOnAPartialScan) {
  // -90..90 at 0.5 deg: 361 beams covering 180.5 deg, so the ends are not neighbours.
  Scan s = makeScan(361, -90.0, 0.5);
  s.ranges_m.front() = 0.5;
  s.ranges_m.back() = 0.5;
  const auto obs = detect(s);
  ASSERT_EQ(obs.size(), 2u);
  EXPECT_NEAR(radToDeg(obs[0].center_rad), -90.0, 1e-9);
  EXPECT_NEAR(radToDeg(obs[1].center_rad), 90.0, 1e-9);
  EXPECT_NEAR(radToDeg(obs[0].width_rad), 0.5, 1e-12);
}

TEST(DetectObstacles, AllBeamsBlockedIsOneObstacleFromBeamZero) {
  const Scan s = makeScan(360, -179, 1, 0.4);
  const auto obs = detect(s);
  ASSERT_EQ(obs.size(), 1u);
  EXPECT_EQ(obs[0].first_beam, 0u);
  EXPECT_EQ(obs[0].count, 360u);
  // Wider than 180 deg: sigma is half the width, no enlargement.
  EXPECT_NEAR(obs[0].sigma_rad, kPi, 1e-12);
}

TEST(DetectObstacles, NegativeIncrementTurnsTheOtherWay) {
  // 180 down to -179: beam i points at 180 - i degrees.
  Scan s = makeScan(360, 180.0, -1.0);
  s.ranges_m[170] = 0.5;  // 10 deg
  s.ranges_m[171] = 0.5;  // 9 deg
  const auto obs = detect(s);
  ASSERT_EQ(obs.size(), 1u);
  EXPECT_NEAR(radToDeg(obs[0].center_rad), 9.5, 1e-9);
  EXPECT_NEAR(radToDeg(obs[0].width_rad), 2.0, 1e-12);
}

TEST(DetectObstacles, OddReadingsAreNotObstacles) {
  Scan s = makeScan();
  s.ranges_m[0] = NAN;
  s.ranges_m[1] = 0.0;
  s.ranges_m[2] = -0.3;
  s.ranges_m[3] = 7.0;
  s.ranges_m[4] = INFINITY;
  EXPECT_TRUE(detect(s).empty());
}

TEST(SelectSafeBeam, SmallestTotalWins) {
  EXPECT_EQ(selectSafeBeam({3, 1, 2}, {-0.1, 0.0, 0.1}, 0.0), 1u);
}

TEST(SelectSafeBeam, TiesGoToTheBeamClosestToTheGoalThenTheLowestIndex) {
  const std::vector<double> angles = {-0.2, -0.1, 0.1, 0.2};
  // Beams 1 and 2 tie within 1e-9 and are equally far from the goal: the lower index wins.
  EXPECT_EQ(selectSafeBeam({5, 1.0, 1.0 + 1e-12, 5}, angles, 0.0), 1u);
  // Goal at 0.15 rad: beam 2 is closer.
  EXPECT_EQ(selectSafeBeam({5, 1.0 + 1e-12, 1.0, 5}, angles, 0.15), 2u);
  EXPECT_EQ(selectSafeBeam({1.0, 5, 5, 1.0}, angles, 0.15), 3u);
  // Not tied: 1e-6 apart on a total of 1.
  EXPECT_EQ(selectSafeBeam({5, 1.0 + 1e-6, 1.0, 5}, angles, -0.1), 2u);
}

}  // namespace
}  // namespace apfm
