// The fast planner (makePlanner) against the spec's literal transcription (makeReferencePlanner)
// on many random scans: every kernel, wrapped runs, partial scans, negative increments, coarse
// and very fine scans. Agreement is the spec's: fields within 1e-9 * max(1, |reference|), the
// same obstacles, the same safe beam.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "apfm/angles.h"
#include "apfm/kernel.h"
#include "apfm/planner.h"

namespace apfm {
namespace {

struct ScanShape {
  std::size_t beams;
  double angle_min_deg;
  double increment_deg;
};

// Ranges with a few runs below the threshold (the obstacles), odd readings (NaN, inf, <= 0,
// beyond the range) and, one time in four, runs touching both ends.
Scan randomScan(std::mt19937_64& rng, const ScanShape& shape, const Parameters& params) {
  std::uniform_real_distribution<double> far(params.threshold, params.range_max * 1.2);
  std::uniform_real_distribution<double> near(0.05, params.threshold * 0.999);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Scan scan;
  scan.angle_min_rad = degToRad(shape.angle_min_deg);
  scan.increment_rad = degToRad(shape.increment_deg);
  scan.ranges_m.resize(shape.beams);
  for (double& r : scan.ranges_m) {
    const double u = unit(rng);
    r = u < 0.02 ? NAN : u < 0.03 ? INFINITY : u < 0.04 ? -1.0 : far(rng);
  }
  const std::size_t n = shape.beams;
  std::uniform_int_distribution<int> count_of_runs(0, 12);
  const int runs = count_of_runs(rng);
  for (int k = 0; k < runs; ++k) {
    std::uniform_int_distribution<std::size_t> start(0, n - 1);
    std::uniform_int_distribution<std::size_t> length(1, std::max<std::size_t>(1, n / 8));
    const std::size_t s = start(rng), len = length(rng);
    for (std::size_t j = 0; j < len; ++j) scan.ranges_m[(s + j) % n] = near(rng);
  }
  if (unit(rng) < 0.25) {
    scan.ranges_m.front() = near(rng);
    scan.ranges_m.back() = near(rng);
  }
  return scan;
}

void expectSameSolution(const Solution& fast, const Solution& ref, const std::string& what) {
  ASSERT_EQ(fast.obstacles.size(), ref.obstacles.size()) << what;
  for (std::size_t k = 0; k < ref.obstacles.size(); ++k) {
    const Obstacle& a = fast.obstacles[k];
    const Obstacle& b = ref.obstacles[k];
    EXPECT_EQ(a.first_beam, b.first_beam) << what;
    EXPECT_EQ(a.count, b.count) << what;
    EXPECT_EQ(a.center_rad, b.center_rad) << what;
    EXPECT_EQ(a.sigma_rad, b.sigma_rad) << what;
    EXPECT_EQ(a.distance_m, b.distance_m) << what;
    EXPECT_EQ(a.amplitude, b.amplitude) << what;
  }
  ASSERT_EQ(fast.total.size(), ref.total.size()) << what;
  ASSERT_EQ(fast.repulsive.size(), ref.repulsive.size()) << what;
  ASSERT_EQ(fast.attractive.size(), ref.attractive.size()) << what;
  ASSERT_EQ(fast.angles_rad, ref.angles_rad) << what;
  double worst = 0.0;
  std::size_t worst_i = 0;
  for (std::size_t i = 0; i < ref.total.size(); ++i) {
    for (auto [x, y] : {std::pair{fast.repulsive[i], ref.repulsive[i]},
                        std::pair{fast.attractive[i], ref.attractive[i]},
                        std::pair{fast.total[i], ref.total[i]}}) {
      const double err = std::abs(x - y) / std::max(1.0, std::abs(y));
      if (!(err <= worst)) {
        worst = err;
        worst_i = i;
      }
    }
  }
  EXPECT_LE(worst, 1e-9) << what << " at beam " << worst_i;
  EXPECT_EQ(fast.safe_index, ref.safe_index) << what;
  EXPECT_EQ(fast.safe_angle_rad, ref.safe_angle_rad) << what;
}

void compareOn(const ScanShape& shape, int scans, std::uint64_t seed, double robot_width = 0.2) {
  std::mt19937_64 rng(seed);
  for (const std::string& kernel : kernelNames()) {
    Parameters params;
    params.kernel = kernel;
    params.robot_width = robot_width;
    std::uniform_real_distribution<double> goal(-180.0, 180.0);
    params.goal_deg = std::round(goal(rng));
    const auto fast = makePlanner(params);
    const auto ref = makeReferencePlanner(params);
    Solution reused;
    for (int s = 0; s < scans; ++s) {
      const Scan scan = randomScan(rng, shape, params);
      const std::string what = kernel + " scan " + std::to_string(s) + " of " +
                               std::to_string(shape.beams) + " beams from " +
                               std::to_string(shape.angle_min_deg) + " by " +
                               std::to_string(shape.increment_deg);
      const Solution expected = ref->solve(scan);
      expectSameSolution(fast->solve(scan), expected, what);
      fast->solveInto(scan, reused);
      expectSameSolution(reused, expected, what + " (solveInto)");
      if (::testing::Test::HasFailure()) return;
    }
  }
}

TEST(FastPlanner, MatchesReferenceOnThePapersLidar) { compareOn({360, -179.0, 1.0}, 400, 1); }

TEST(FastPlanner, MatchesReferenceFromZeroTo359) { compareOn({360, 0.0, 1.0}, 100, 2); }

TEST(FastPlanner, MatchesReferenceWithNegativeIncrements) {
  compareOn({360, 180.0, -1.0}, 100, 3);
  compareOn({720, 179.75, -0.5}, 50, 4);
}

TEST(FastPlanner, MatchesReferenceOnPartialScans) {
  compareOn({181, -90.0, 1.0}, 100, 5);
  compareOn({270, -135.0, 0.5}, 100, 6);
  compareOn({100, 30.0, -0.25}, 100, 7);
}

TEST(FastPlanner, MatchesReferenceOnCoarseAndMultiTurnScans) {
  compareOn({12, -180.0, 30.0}, 100, 8);
  compareOn({45, -179.0, 8.0}, 100, 9);
  compareOn({20, 0.0, 400.0}, 100, 10);
  compareOn({50, 10.0, 20.0}, 100, 11);  // covers more than one turn
  // Issue 29: increments just short of a turn lay the beams as -0.01 and 0.5 degrees do, and
  // take the runs (not the literal formula, quadratic in the beams): as exact as the reference.
  compareOn({2000, -179.0, 359.99}, 10, 15);
  compareOn({720, 0.0, -359.5}, 10, 16);
  // Increments that stay coarse modulo a turn but repeat their angles (200 degrees every 9
  // beams, 360 every beam, 90 every 4): the period's fields copied along the scan.
  compareOn({1800, -179.0, 200.0}, 5, 17);
  compareOn({900, 10.0, -200.0}, 5, 18);
  compareOn({600, 0.0, 360.0}, 5, 19);
  compareOn({600, -180.0, 90.0}, 5, 20);
  compareOn({400, 5.0, 720.0}, 5, 21);
  compareOn({1000, 0.0, -137.5}, 3, 40);  // 55 turns in 144 beams
}

// Issue 29: increments that stay coarse modulo a turn and repeat no angle within 360 beams. The
// beams split into interleaved sets (every 9th for 200.123 degrees and 1000.7; every 8th to
// every 144th for the golden angle 137.5078 as the scans grow) whose angles each advance by a
// fine step; beam counts that are no multiple of the stride give sets of unequal length.
TEST(FastPlanner, MatchesReferenceOnCoarseScansThatRepeatNoAngle) {
  compareOn({2000, -179.0, 200.123}, 5, 22);
  compareOn({2003, 37.0, -200.123}, 5, 23);
  compareOn({1001, 180.0, -137.50776405003785}, 5, 24);
  compareOn({1500, -90.0, 1000.7}, 5, 25);
  compareOn({997, 0.0, 359.99}, 5, 26);
  compareOn({500, -179.0, 22.6}, 5, 27);  // just coarser than a fine step: stride 15
  compareOn({500, 10.0, -157.3}, 5, 28);
  compareOn({4000, 3.0, 3000.123}, 5, 29);                // eight turns and a third a beam
  compareOn({20000, -179.0, 137.50776405003785}, 2, 41);  // 144 sets
}

TEST(FastPlanner, MatchesReferenceOnSmallCoarseScans) {
  std::uint64_t seed = 30;
  for (std::size_t beams = 2; beams <= 10; ++beams) {
    for (double increment : {200.123, -137.5, -137.50776405003785, 1000.7, 359.99, 22.6, 200.0}) {
      compareOn({beams, -179.0, increment}, 20, seed++);
    }
  }
}

// One obstacle on a strided scan: its field peaks at its own beam and nowhere else, so a set
// mapped back to the wrong beams (or shifted by one) cannot match the reference.
TEST(FastPlanner, StridedFieldsLandOnTheirOwnBeams) {
  for (const std::string& kernel : kernelNames()) {
    Parameters params;
    params.kernel = kernel;
    const auto fast = makePlanner(params);
    const auto ref = makeReferencePlanner(params);
    for (std::size_t blocked : {0u, 1u, 8u, 9u, 500u, 1000u}) {
      Scan scan{degToRad(-179.0), degToRad(200.123), std::vector<double>(1001, NAN), {}};
      scan.ranges_m[blocked] = 0.4;
      const Solution expected = ref->solve(scan);
      const Solution got = fast->solve(scan);
      expectSameSolution(got, expected, kernel + " blocked beam " + std::to_string(blocked));
      const auto peak = std::max_element(got.repulsive.begin(), got.repulsive.end());
      EXPECT_EQ(static_cast<std::size_t>(peak - got.repulsive.begin()), blocked) << kernel;
      EXPECT_GT(*peak - *std::min_element(got.repulsive.begin(), got.repulsive.end()), 1.0);
    }
  }
}

TEST(FastPlanner, MatchesReferenceOnTenThousandBeams) {
  compareOn({10000, -180.0 + 0.036, 0.036}, 5, 12);
  compareOn({10000, -180.0 + 0.036, 0.036}, 5, 13, /*robot_width=*/0.0);  // tiny sigmas
}

TEST(FastPlanner, MatchesReferenceWithoutRobotWidthOnSingleBeamObstacles) {
  compareOn({360, -179.0, 1.0}, 100, 14, /*robot_width=*/0.0);
}

TEST(FastPlanner, MatchesReferenceOnDegenerateScans) {
  Parameters params;
  for (const std::string& kernel : kernelNames()) {
    params.kernel = kernel;
    const auto fast = makePlanner(params);
    const auto ref = makeReferencePlanner(params);
    Scan all_blocked{degToRad(-179.0), degToRad(1.0), std::vector<double>(360, 0.5), {}};
    expectSameSolution(fast->solve(all_blocked), ref->solve(all_blocked), kernel + " all blocked");
    Scan empty_room{degToRad(-179.0), degToRad(1.0), std::vector<double>(360, NAN), {}};
    expectSameSolution(fast->solve(empty_room), ref->solve(empty_room), kernel + " nothing seen");
    Scan one_beam{0.3, 0.01, {0.5}, {}};
    expectSameSolution(fast->solve(one_beam), ref->solve(one_beam), kernel + " one beam");
    Scan none{0.0, 0.01, {}, {}};
    expectSameSolution(fast->solve(none), ref->solve(none), kernel + " no beam");
  }
}

TEST(FastPlanner, SolveIntoFollowsAChangingGeometry) {
  Parameters params;
  const auto fast = makePlanner(params);
  const auto ref = makeReferencePlanner(params);
  std::mt19937_64 rng(15);
  Solution reused;
  for (const ScanShape& shape : {ScanShape{360, -179.0, 1.0}, ScanShape{90, 0.0, -2.0},
                                 ScanShape{360, -179.0, 1.0}, ScanShape{361, -180.0, 1.0}}) {
    const Scan scan = randomScan(rng, shape, params);
    fast->solveInto(scan, reused);
    expectSameSolution(reused, ref->solve(scan), std::to_string(shape.beams) + " beams");
  }
}

// Each kernel's fast run against its own shape(), both directions, near and far from the centre.
TEST(FastPlanner, KernelRunsMatchTheirShape) {
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> x0s(0.0, 30.0), dxs(1e-4, 2.0);
  for (const std::string& name : kernelNames()) {
    const Kernel& kernel = kernelByName(name);
    for (int t = 0; t < 200; ++t) {
      const double dx = dxs(rng);
      const bool approach = t % 2 == 1;
      const std::size_t n = 1 + static_cast<std::size_t>(rng() % 300);
      // An approaching run starts far out and must not cross the centre.
      const double x0 = approach ? x0s(rng) + static_cast<double>(n - 1) * dx : x0s(rng);
      std::vector<double> fast(n, 1.0);
      kernel.addShapeRun(2.5, x0, approach ? -dx : dx, fast);
      for (std::size_t j = 0; j < n; ++j) {
        const double x = x0 + static_cast<double>(j) * (approach ? -dx : dx);
        const double expected = 1.0 + 2.5 * kernel.shape(x);
        ASSERT_NEAR(fast[j], expected, 1e-12 * expected) << name << " x=" << x << " dx=" << dx;
      }
    }
  }
}

}  // namespace
}  // namespace apfm
