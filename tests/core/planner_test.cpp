#include "apfm/planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "apfm/error.h"
#include "apfm/kernel.h"
#include "test_scans.h"

namespace apfm {
namespace {

using test::makeScan;
using test::paperBeam;

Solution solve(const Scan& s, const Parameters& p = {}) { return makePlanner(p)->solve(s); }

void expectClose(double got, double want) {
  EXPECT_LE(std::abs(got - want), 1e-9 * std::max(1.0, std::abs(want))) << got << " vs " << want;
}

TEST(Kernels, ShapesAtZeroAndAtTheEdge) {
  // g(1) by hand: exp(-sqrt 2) = 0.2431167345, exp(-1/2) = 0.6065306597,
  // sech(pi/2) = 0.3985368153, sech^2(pi / (2 sqrt 3)) = 0.4821170178.
  const std::vector<std::pair<std::string, double>> edges = {{"laplace", 0.24311673443421425},
                                                             {"gaussian", 0.6065306597126334},
                                                             {"sech", 0.3985368153383867},
                                                             {"logistic", 0.4821170178045853}};
  for (const auto& [name, g1] : edges) {
    const Kernel& k = kernelByName(name);
    EXPECT_EQ(k.name(), name);
    EXPECT_DOUBLE_EQ(k.shape(0.0), 1.0) << name;
    EXPECT_NEAR(k.edgeValue(), g1, 1e-15) << name;
    EXPECT_GT(k.shape(2.0), 0.0);
    EXPECT_LT(k.shape(2.0), k.shape(1.0));
    EXPECT_EQ(k.shape(INFINITY), 0.0) << name;
  }
  EXPECT_EQ(kernelNames(), (std::vector<std::string>{"laplace", "gaussian", "sech", "logistic"}));
  EXPECT_THROW(kernelByName("cauchy"), Error);
}

TEST(ApfmPlanner, LaplaceFieldsOfOneObstacleByHand) {
  Scan s = makeScan();
  s.ranges_m[paperBeam(0)] = 0.5;
  const Solution sol = solve(s);
  ASSERT_EQ(sol.obstacles.size(), 1u);
  // A = (6 - 0.5) * e^sqrt2 = 22.6228770833061 (eq. 5).
  expectClose(sol.obstacles[0].amplitude, 22.6228770833061);
  // At 10 deg: A * exp(-sqrt2 * 0.174533 / 0.205773) = 6.817198394162333 (eq. 6),
  // attraction 6.36 * 0.174533 = 1.1100294042683936 (eq. 7).
  const std::size_t i = paperBeam(10);
  expectClose(sol.repulsive[i], 6.817198394162333);
  expectClose(sol.attractive[i], 1.1100294042683936);
  expectClose(sol.total[i], 6.817198394162333 + 1.1100294042683936);
  // At the centre the field is A; at the goal the attraction is 0.
  expectClose(sol.repulsive[paperBeam(0)], 22.6228770833061);
  EXPECT_EQ(sol.attractive[paperBeam(0)], 0.0);
  // Dead ahead is blocked: the safe direction moves off 0 and, the scene being symmetric,
  // the tie between +x and -x goes to the lower index, the negative side.
  EXPECT_LT(radToDeg(sol.safe_angle_rad), 0.0);
  EXPECT_NEAR(sol.total[sol.safe_index],
              sol.total[paperBeam(static_cast<int>(-std::round(radToDeg(sol.safe_angle_rad))))],
              1e-9);
}

TEST(ApfmPlanner, NoObstacleMeansNoRepulsionAndTheGoalDirection) {
  Parameters p;
  p.goal_deg = 37.0;
  const Solution sol = solve(makeScan(), p);
  EXPECT_TRUE(sol.obstacles.empty());
  for (double r : sol.repulsive) EXPECT_EQ(r, 0.0);
  EXPECT_NEAR(radToDeg(sol.safe_angle_rad), 37.0, 1e-9);
  // Attraction at -179 deg, goal 37: |wrap(37 + 179)| = 144 deg -> 6.36 * 2.51327 = 15.9844.
  expectClose(sol.attractive[0], 6.36 * degToRad(144.0));
}

TEST(ApfmPlanner, EveryKernelScalesToTheSameEdgeValue) {
  Scan s = makeScan();
  for (int d = 20; d <= 22; ++d) s.ranges_m[paperBeam(d)] = 0.7 + 0.1 * (d - 20);
  for (const auto& name : kernelNames()) {
    Parameters p;
    p.kernel = name;
    const Solution sol = solve(s, p);
    ASSERT_EQ(sol.obstacles.size(), 1u) << name;
    const Obstacle& o = sol.obstacles[0];
    expectClose(o.amplitude * kernelByName(name).edgeValue(), 6.0 - o.distance_m);
    expectClose(sol.repulsive[paperBeam(21)], o.amplitude);
  }
  // Gaussian by hand: A = (6 - 0.8) * e^0.5 = 8.573350607640666.
  Parameters g;
  g.kernel = "gaussian";
  expectClose(solve(s, g).obstacles[0].amplitude, 8.573350607640666);
}

TEST(ApfmPlanner, MirrorSymmetricScanGivesMirrorSymmetricField) {
  // Beam i at -179 + i; its mirror -(-179 + i) is beam 358 - i (beam 359, 180 deg, is its own).
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> r(0.1, 7.0);
  for (int trial = 0; trial < 20; ++trial) {
    Scan s = makeScan();
    for (int i = 0; i <= 179; ++i) s.ranges_m[i] = s.ranges_m[358 - i] = r(rng);
    s.ranges_m[359] = r(rng);
    for (const auto& name : kernelNames()) {
      Parameters p;
      p.kernel = name;
      const Solution sol = solve(s, p);
      for (int i = 0; i <= 179; ++i) {
        EXPECT_NEAR(sol.total[i], sol.total[358 - i], 1e-9 * std::max(1.0, sol.total[i]));
      }
    }
  }
}

TEST(ApfmPlanner, NeverNaNOnOddScans) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::vector<double> odd = {NAN, INFINITY, -INFINITY, 0.0, -1.0, 1e-300, 1e300, 0.05};
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t n = 1 + static_cast<std::size_t>(u(rng) * 800);
    const double inc = (u(rng) < 0.5 ? -1 : 1) * (0.01 + u(rng) * 3.0);
    Scan s = makeScan(n, -180 + u(rng) * 360, inc);
    for (double& x : s.ranges_m) x = u(rng) < 0.3 ? odd[trial % odd.size()] : u(rng) * 8.0;
    for (const auto& method : {"apfm", "apf"}) {
      for (const auto& name : kernelNames()) {
        Parameters p;
        p.kernel = name;
        p.method = method;
        const Solution sol = solve(s, p);
        ASSERT_EQ(sol.total.size(), n);
        for (std::size_t i = 0; i < n; ++i) {
          ASSERT_TRUE(std::isfinite(sol.total[i]) && std::isfinite(sol.repulsive[i]) &&
                      std::isfinite(sol.attractive[i]));
        }
        ASSERT_TRUE(std::isfinite(sol.safe_angle_rad));
        ASSERT_LT(sol.safe_index, n);
      }
    }
  }
}

TEST(ApfPlanner, ClassicFieldByHand) {
  // One beam at 90 deg (left) 0.5 m away: repulsion -k_rep (1/0.5 - 1/6) (0, 1) = (0, -1.8333);
  // attraction (1, 0). The total points right of ahead: atan2(-1.8333, 1) = -61.39 deg.
  Scan s = makeScan();
  s.ranges_m[paperBeam(90)] = 0.5;
  Parameters p;
  p.method = "apf";
  const Solution sol = solve(s, p);
  const double rep_y = -(1.0 / 0.5 - 1.0 / 6.0);
  // At beam 0 deg: -(F . u) = -(1 * 1 + rep_y * 0) = -1 for the attraction, 0 for repulsion.
  expectClose(sol.attractive[paperBeam(0)], -1.0);
  EXPECT_NEAR(sol.repulsive[paperBeam(0)], 0.0, 1e-12);
  // At beam -90 deg: repulsion -(rep_y * -1) = rep_y.
  expectClose(sol.repulsive[paperBeam(-90)], rep_y);
  EXPECT_NEAR(radToDeg(sol.safe_angle_rad), std::round(radToDeg(std::atan2(rep_y, 1.0))), 1e-9);
}

TEST(Parameters, ValidationNamesTheParameter) {
  Parameters p;
  p.threshold = -1;
  try {
    p.validate();
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("threshold"), std::string::npos);
  }
  p = {};
  p.range_max = 0;
  EXPECT_THROW(p.validate(), Error);
  p = {};
  p.kernel = "nope";
  EXPECT_THROW(p.validate(), Error);
  p = {};
  p.method = "rrt";  // not a method of the registry
  EXPECT_THROW(p.validate(), Error);
  p = {};
  p.lidar_increment_deg = 0;
  EXPECT_THROW(p.validate(), Error);
  EXPECT_NO_THROW(Parameters{}.validate());
}

}  // namespace
}  // namespace apfm
