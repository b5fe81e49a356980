#include "apfm/nearest_name.h"

#include <gtest/gtest.h>

namespace apfm {
namespace {

TEST(NearestName, DistanceCountsASwapOfNeighboursOnce) {
  EXPECT_EQ(editDistance("export", "export"), 0u);
  EXPECT_EQ(editDistance("exprot", "export"), 1u);
  EXPECT_EQ(editDistance("fiels", "fields"), 1u);
  EXPECT_EQ(editDistance("", "abc"), 3u);
  EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
}

TEST(NearestName, SuggestsOnlyWhatIsClose) {
  const std::vector<std::string> options = {"--export", "--report", "--frames", "--format"};
  EXPECT_EQ(nearestName("--exprot", options), "--export");
  EXPECT_EQ(nearestName("-export", options), "--export");
  EXPECT_EQ(nearestName("--frame", options), "--frames");
  EXPECT_EQ(nearestName("--bogus", options), std::nullopt);
  EXPECT_EQ(nearestName("--", options), std::nullopt);
  const std::vector<std::string> commands = {"fields", "inspect", "scan", "simulate"};
  EXPECT_EQ(nearestName("feilds", commands), "fields");
  EXPECT_EQ(nearestName("frobnicate", commands), std::nullopt);
  // A unique start is a guess too; two are none.
  EXPECT_EQ(nearestName("insp", commands), "inspect");
  EXPECT_EQ(nearestName("s", commands), std::nullopt);
}

}  // namespace
}  // namespace apfm
