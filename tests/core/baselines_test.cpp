// The baselines against cases worked by hand from their papers (README, "Methods").
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "apfm/angles.h"
#include "apfm/method_registry.h"
#include "dwa_planner.h"
#include "ftg_planner.h"
#include "test_scans.h"
#include "vfh_planner.h"

namespace apfm {
namespace {

constexpr double kNone = std::numeric_limits<double>::infinity();

PlannerRequest requestFor(const Scan& scan, const Parameters& params) {
  PlannerRequest r;
  r.scan = &scan;
  r.params = &params;
  return r;
}

// DWA: the window is the speeds reachable in one period (Fox et al. 1997, section 4.2).
TEST(DwaTest, WindowIsWhatTheAccelerationsReachInOneStep) {
  Parameters p;
  p.method = "dwa";
  p.step_time = 0.1;
  p.speed = 1.0;  // the top speed (the Burger's own is 0.22: the lower wins)
  p.robot.max_speed_mps = 2.0;
  p.robot.max_turn_rate_rad_s = 1.0;
  DwaPlanner dwa(p);  // PythonRobotics: 0.2 m/s^2, 40 deg/s^2
  const auto w = dwa.window(0.5, 0.0);
  EXPECT_NEAR(w.v_min, 0.48, 1e-12);
  EXPECT_NEAR(w.v_max, 0.52, 1e-12);
  EXPECT_NEAR(w.w_min, -degToRad(4.0), 1e-12);
  EXPECT_NEAR(w.w_max, degToRad(4.0), 1e-12);
  // At the top speed the window stops there; turning fast, at the robot's top turn rate.
  const auto top = dwa.window(1.0, 0.99);
  EXPECT_NEAR(top.v_max, 1.0, 1e-12);
  EXPECT_NEAR(top.w_max, 1.0, 1e-12);
}

TEST(DwaTest, OpenFieldGoalAheadChoosesTheFastestStraightArc) {
  Parameters p;
  p.method = "dwa";
  p.step_time = 0.1;
  p.speed = 1.0;
  p.robot.max_speed_mps = 2.0;
  const Scan scan = test::makeScan(360, -179.0, 1.0, kNone);
  PlannerRequest r = requestFor(scan, p);
  r.goal_world = Eigen::Vector2d(10.0, 0.0);
  r.v_mps = 0.5;
  DwaPlanner dwa(p);
  PlannerCommand c;
  dwa.plan(r, c);
  // cost = 0.15 * heading error + (1.0 - v) + 1 / 0.5 m: least at v = 0.52, w = 0.
  ASSERT_TRUE(c.velocity);
  EXPECT_NEAR(c.v_mps, 0.52, 1e-12);
  EXPECT_NEAR(c.w_rad_s, 0.0, 1e-12);
}

TEST(DwaTest, EveryArcOfTheWindowMeetsTheWallSoItStops) {
  Parameters p;
  p.method = "dwa";
  p.step_time = 0.1;
  p.speed = 1.0;
  p.robot.max_speed_mps = 2.0;
  // A wall across the way 1 m ahead: the window (0.48-0.52 m/s, +-4 deg/s) rolled out for 3 s
  // runs 1.5 m, and no arc turns away in time.
  Scan scan = test::makeScan(360, -179.0, 1.0, kNone);
  for (int deg = -80; deg <= 80; ++deg) {
    scan.ranges_m[test::paperBeam(deg)] = 1.0 / std::cos(degToRad(deg));
  }
  PlannerRequest r = requestFor(scan, p);
  r.goal_world = Eigen::Vector2d(10.0, 0.0);
  r.v_mps = 0.5;
  DwaPlanner dwa(p);
  PlannerCommand c;
  dwa.plan(r, c);
  EXPECT_EQ(c.v_mps, 0.0);
  EXPECT_EQ(c.w_rad_s, 0.0);
  // Stopped against it (0.09 m, inside the 0.1 m disc: no arc at all is admissible),
  // PythonRobotics' rule turns it on the spot.
  for (int deg = -80; deg <= 80; ++deg) {
    scan.ranges_m[test::paperBeam(deg)] = 0.09 / std::cos(degToRad(deg));
  }
  r.v_mps = 0.0;
  dwa.plan(r, c);
  EXPECT_EQ(c.v_mps, 0.0);
  EXPECT_NEAR(c.w_rad_s, -degToRad(4.0), 1e-12);
}

// VFH+: one cell 1 m ahead. d_max = 30 cells * 0.1 m = 3 m, so m = 2 - 1 / 9; the enlargement
// asin((0.1 + 0.1) / 1) = 11.54 deg covers sectors -2..2 (5 deg each).
TEST(VfhTest, OneCellAheadFillsFiveSectorsAndTheWideValleyGivesItsBorderPlusEight) {
  Parameters p;
  p.method = "vfh";
  p.method_values["vfh_threshold_low"] = 1.0;
  p.method_values["vfh_threshold_high"] = 1.5;
  Scan scan = test::makeScan(360, -179.0, 1.0, kNone);
  scan.ranges_m[test::paperBeam(0)] = 1.0;
  VfhPlanner vfh(p);
  PlannerCommand c;
  vfh.plan(requestFor(scan, p), c);
  const auto& h = vfh.primary();
  ASSERT_EQ(h.size(), 72u);
  const double m = 2.0 - 1.0 / 9.0;
  for (int k = 0; k < 72; ++k) {
    const bool hit = k <= 2 || k >= 70;
    EXPECT_NEAR(h[static_cast<std::size_t>(k)], hit ? m : 0.0, 1e-12) << "sector " << k;
    EXPECT_EQ(vfh.blocked()[static_cast<std::size_t>(k)], hit ? 1 : 0) << "sector " << k;
  }
  // The valley 3..69 is wider than s_max = 16: candidates 3 + 8 = 11 (55 deg) and 69 - 8 = 61
  // (-55 deg), each 11 sectors from the goal, the heading and the last direction (all 0): cost
  // (5 + 2 + 2) * 11 each; the first wins the tie.
  ASSERT_FALSE(c.velocity);
  EXPECT_NEAR(radToDeg(c.safe_angle_rad), 55.0, 1e-9);
}

TEST(VfhTest, AFreeGoalSectorInAWideValleyIsTheGoal) {
  Parameters p;
  p.method = "vfh";
  Scan scan = test::makeScan(360, -179.0, 1.0, kNone);
  scan.ranges_m[test::paperBeam(90)] = 0.5;  // one cell to the left
  VfhPlanner vfh(p);
  PlannerCommand c;
  vfh.plan(requestFor(scan, p), c);
  EXPECT_NEAR(c.safe_angle_rad, 0.0, 1e-12);
}

// Follow the Gap: an obstacle 0.5 m ahead and one 0.8 m at 30 deg, robot radius 0.1 m.
TEST(FtgTest, WidestGapCentreAndHeadingAsThePaperComputesThem) {
  Parameters p;
  p.method = "ftg";
  Scan scan = test::makeScan(360, -179.0, 1.0, kNone);
  scan.ranges_m[test::paperBeam(0)] = 0.5;
  scan.ranges_m[test::paperBeam(30)] = 0.8;
  FtgPlanner ftg(p);
  PlannerCommand c;
  ftg.plan(requestFor(scan, p), c);
  // Borders: the first at +-asin(0.1 / 0.5) = 11.54 deg, the second at 30 +- 7.18 deg. Gaps:
  // -90..-11.54 (78.5 deg, the widest), 11.54..22.82, 37.18..90. Its centre angle, by the
  // paper's formula with phi1 = 90 deg, d1 = 1 m (the view's edge: the threshold), phi2 =
  // -11.54 deg, d2 = 0.5 m, is the direction of the midpoint of its two border points.
  const double e = std::asin(0.2);
  const Eigen::Vector2d p1(0.0, -1.0), p2(0.5 * std::cos(-e), 0.5 * std::sin(-e));
  const Eigen::Vector2d mid = 0.5 * (p1 + p2);
  const double gap = std::atan2(mid.y(), mid.x());
  EXPECT_NEAR(radToDeg(gap), -65.99, 0.01);
  EXPECT_NEAR(FtgPlanner::gapCentreRad(-kPi / 2.0, 1.0, -e, 0.5), gap, 1e-12);
  // Heading: ((100 / 0.5) * gap + 0) / (100 / 0.5 + 1).
  ASSERT_FALSE(c.velocity);
  EXPECT_NEAR(c.safe_angle_rad, 200.0 * gap / 201.0, 1e-12);
  ASSERT_FALSE(c.debug.empty());
  EXPECT_EQ(c.debug[0].first, "ftg_gap_deg");
  EXPECT_NEAR(c.debug[0].second, radToDeg(gap), 1e-9);
}

TEST(FtgTest, NoObstacleInViewIsTheGoal) {
  Parameters p;
  p.method = "ftg";
  const Scan scan = test::makeScan(360, -179.0, 1.0, 5.0);
  FtgPlanner ftg(p);
  PlannerCommand c;
  PlannerRequest r = requestFor(scan, p);
  r.goal_rad = 0.3;
  ftg.plan(r, c);
  EXPECT_NEAR(c.safe_angle_rad, 0.3, 1e-12);
}

}  // namespace
}  // namespace apfm
