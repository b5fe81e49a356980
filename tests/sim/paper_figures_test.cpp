#include <gtest/gtest.h>

#include "apfm/angles.h"
#include "apfm/parameters_file.h"
#include "apfm/sim/navigator.h"
#include "apfm/sim/room_loader.h"

// The paper's check figures (laplace-apfm.md, "Check figures"), measured in its own world. The
// paper reads its intervals off plots; the values asserted here are what this simulator gives,
// with bounds wide enough to hold the paper's own reading where the two agree.
namespace apfm::sim {
namespace {

const std::string kWorld = APFM_SAMPLES_DIR "/worlds/obstacle_avoidance.sdf";

struct Interval {
  double from_deg, to_deg;
};

Interval span(const Obstacle& o) {
  const double c = radToDeg(o.center_rad), half = radToDeg(o.width_rad) / 2.0;
  return {c - half, c + half};
}

TEST(PaperFigures, FirstScanWithTheDefaults) {
  for (const std::string& room : {kWorld, std::string(APFM_SAMPLES_DIR "/rooms/paper_room.json")}) {
    Navigator nav(loadRoom(room), Parameters{});
    nav.step();
    const Frame& f = nav.frames().front();
    ASSERT_EQ(f.obstacles->size(), 2u) << room;
    // The paper: [-170, -100] and [+10, +45].
    const Interval a = span((*f.obstacles)[0]);
    const Interval b = span((*f.obstacles)[1]);
    EXPECT_NEAR(a.from_deg, -153.5, 1e-9);
    EXPECT_NEAR(a.to_deg, -109.5, 1e-9);
    EXPECT_NEAR(b.from_deg, 11.5, 1e-9);
    EXPECT_NEAR(b.to_deg, 48.5, 1e-9);
    EXPECT_EQ(*f.safe_angle_deg, -14.0);  // the paper's -14
  }
}

TEST(PaperFigures, DefaultsReachTheWallNearMinus39) {
  Navigator nav(loadRoom(kWorld), Parameters{});
  EXPECT_EQ(nav.run(), NavigationStatus::kReachedWallAhead);
  EXPECT_EQ(nav.frames().size(), 38u);  // more than the paper's 28 at 1 s a step
  EXPECT_EQ(*nav.frames().back().safe_angle_deg, -40.0);
  EXPECT_GT(nav.minClearanceM(), 0.05);
}

TEST(PaperFigures, StepTime14GivesTheirTwentyEightSteps) {
  const Parameters p = readParametersFile(APFM_SAMPLES_DIR "/params/paper.json");
  EXPECT_EQ(p.step_time, 1.4);
  Navigator nav(loadRoom(APFM_SAMPLES_DIR "/rooms/paper_room.json"), p);
  EXPECT_EQ(nav.run(), NavigationStatus::kReachedWallAhead);
  EXPECT_EQ(nav.frames().size(), 28u);
  // t16 (frame 15): one obstacle about 0.3 m off the robot's side near [-110, -45]; the safe
  // direction is the goal direction.
  const Frame& t16 = nav.frames()[15];
  ASSERT_EQ(t16.obstacles->size(), 1u);
  const Interval s = span(t16.obstacles->front());
  EXPECT_NEAR(s.from_deg, -116.5, 1e-9);
  EXPECT_NEAR(s.to_deg, -45.5, 1e-9);
  EXPECT_NEAR(t16.obstacles->front().distance_m, 0.3, 0.01);
  EXPECT_EQ(*t16.safe_angle_deg, 0.0);
  EXPECT_EQ(*nav.frames().back().safe_angle_deg, -50.0);
}

}  // namespace
}  // namespace apfm::sim
