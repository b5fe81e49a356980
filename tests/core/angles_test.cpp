#include "apfm/angles.h"

#include <gtest/gtest.h>

namespace apfm {
namespace {

TEST(Angles, WrapMapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrapAngle(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrapAngle(-kPi), kPi);
  EXPECT_NEAR(wrapAngle(3 * kPi / 2), -kPi / 2, 1e-15);
  EXPECT_NEAR(wrapAngle(-7 * kPi), kPi, 1e-12);
  EXPECT_DOUBLE_EQ(wrapAngleDeg(-180.0), 180.0);
  EXPECT_DOUBLE_EQ(wrapAngleDeg(359.0), -1.0);
  EXPECT_DOUBLE_EQ(wrapAngleDeg(540.0), 180.0);
}

TEST(Angles, TidyDegRemovesFloatNoiseOnly) {
  EXPECT_EQ(tidyDeg(-177.99999999999997), -178.0);
  EXPECT_EQ(tidyDeg(0.5), 0.5);
  EXPECT_EQ(tidyDeg(12.3456789), 12.3456789);
}

}  // namespace
}  // namespace apfm
