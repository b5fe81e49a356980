#include "apfm/scan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "test_scans.h"

namespace apfm {
namespace {

TEST(CleanRanges, NoReturnAndOddReadingsBecomeRangeMax) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> raw = {NAN, inf, -inf, 0.0, -1.0, 6.5, 6.0, 0.3, 1e-12};
  const std::vector<double> clean = cleanRanges(raw, 6.0);
  const std::vector<double> want = {6.0, 6.0, 6.0, 6.0, 6.0, 6.0, 6.0, 0.3, 1e-12};
  EXPECT_EQ(clean, want);
}

TEST(Scan, FullCircleCoverage) {
  EXPECT_TRUE(test::makeScan(360, -179, 1).coversFullCircle());
  EXPECT_TRUE(test::makeScan(360, 180, -1).coversFullCircle());
  EXPECT_TRUE(test::makeScan(720, 0, 0.5).coversFullCircle());
  EXPECT_FALSE(test::makeScan(359, -179, 1).coversFullCircle());
  EXPECT_FALSE(test::makeScan(361, -90, 0.5).coversFullCircle());
}

TEST(Scan, BeamAngles) {
  const Scan s = test::makeScan(360, -179, 1);
  EXPECT_NEAR(radToDeg(s.angleRad(0)), -179.0, 1e-12);
  EXPECT_NEAR(radToDeg(s.angleRad(359)), 180.0, 1e-12);
}

}  // namespace
}  // namespace apfm
