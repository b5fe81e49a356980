#include <gtest/gtest.h>

#include <cmath>

#include "apfm/angles.h"
#include "apfm/sim/box.h"
#include "apfm/sim/cylinder.h"
#include "apfm/sim/segment.h"

namespace apfm::sim {
namespace {

constexpr double kExact = 1e-12;

Eigen::Vector2d unit(double angle_deg) {
  return {std::cos(degToRad(angle_deg)), std::sin(degToRad(angle_deg))};
}

TEST(Cylinder, RayHitsNearSideAndMissesBeside) {
  const Cylinder c({3.0, 0.0}, 1.0);
  EXPECT_NEAR(*c.rayDistance({0, 0}, unit(0)), 2.0, kExact);
  // Tangent-ish ray at 1.0 + 1e-9 off the axis misses; one just inside hits.
  EXPECT_FALSE(c.rayDistance({0, 1.0 + 1e-9}, unit(0)).has_value());
  const double y = 0.6;
  EXPECT_NEAR(*c.rayDistance({0, y}, unit(0)), 3.0 - std::sqrt(1.0 - y * y), kExact);
  EXPECT_FALSE(c.rayDistance({0, 0}, unit(180)).has_value());
  // From inside, the boundary ahead.
  EXPECT_NEAR(*c.rayDistance({3.0, 0.0}, unit(90)), 1.0, kExact);
}

TEST(Cylinder, RayFromFarAwayStaysExact) {
  // A ray grazing close to the circle from 5 m away: the stable root keeps 1e-9 m.
  const Cylinder c({5.0, 0.0}, 0.25);
  const double y = 0.2499;
  const double expected = 5.0 - std::sqrt(0.25 * 0.25 - y * y);
  EXPECT_NEAR(*c.rayDistance({0, y}, unit(0)), expected, 1e-9);
}

TEST(Box, AxisAlignedRays) {
  const Box b({2.0, 0.0}, 1.0, 2.0, 0.0);
  EXPECT_NEAR(*b.rayDistance({0, 0}, unit(0)), 1.5, kExact);
  EXPECT_NEAR(*b.rayDistance({2.0, 3.0}, unit(-90)), 2.0, kExact);
  EXPECT_FALSE(b.rayDistance({0, 1.01}, unit(0)).has_value());
  EXPECT_NEAR(*b.rayDistance({0, 1.0}, unit(0)), 1.5, kExact);  // along the top edge's line
}

TEST(Box, RotatedBoxCornerFirst) {
  // A unit square turned 45 degrees: its corner points at the origin, sqrt(0.5) from the centre.
  const Box b({3.0, 0.0}, 1.0, 1.0, degToRad(45.0));
  EXPECT_NEAR(*b.rayDistance({0, 0}, unit(0)), 3.0 - std::sqrt(0.5), kExact);
  // A ray parallel to the x axis at height h meets the edge where |x - 3| + |y| = sqrt(0.5).
  const double h = 0.3;
  EXPECT_NEAR(*b.rayDistance({0, h}, unit(0)), 3.0 - (std::sqrt(0.5) - h), kExact);
  EXPECT_FALSE(b.rayDistance({0, 0.71}, unit(0)).has_value());
  EXPECT_NEAR(b.distanceTo({0, 0}), 3.0 - std::sqrt(0.5), kExact);
  EXPECT_TRUE(b.contains({3.0, 0.69}));
  EXPECT_FALSE(b.contains({3.0, 0.72}));
}

TEST(Box, YawDegreesWriteBackAsGiven) {
  const Box b = Box::fromYawDeg({1, 2}, 0.5, 0.25, 30.0);
  EXPECT_EQ(b.toJson()["yaw_deg"], 30.0);
  EXPECT_NEAR(b.yawRad(), degToRad(30.0), 1e-15);
}

TEST(Segment, RayAndParallelRay) {
  const Segment s({1.0, -1.0}, {1.0, 1.0});
  EXPECT_NEAR(*s.rayDistance({0, 0}, unit(0)), 1.0, kExact);
  EXPECT_NEAR(*s.rayDistance({0, 0}, unit(45)), std::sqrt(2.0), kExact);
  EXPECT_FALSE(s.rayDistance({0, 0}, unit(90)).has_value());
  EXPECT_FALSE(s.rayDistance({0, 0}, unit(60)).has_value());  // passes above the end
  EXPECT_NEAR(s.distanceTo({0, 2}), std::sqrt(2.0), kExact);
}

TEST(DiscContact, DiscStopsTouchingEachKind) {
  const double r = 0.1;
  const Cylinder c({2.0, 0.0}, 0.5);
  EXPECT_NEAR(*c.discContact({0, 0}, unit(0), r), 2.0 - 0.5 - r, kExact);
  const Segment wall({1.0, -5.0}, {1.0, 5.0});
  EXPECT_NEAR(*wall.discContact({0, 0}, unit(0), r), 0.9, kExact);
  // Heading 60 degrees at a wall: the centre stops 0.1 m short of it, measured across.
  EXPECT_NEAR(*wall.discContact({0, 0}, unit(60), r), 0.9 / std::cos(degToRad(60)), kExact);
  // The end of a segment acts as a circle of radius r.
  const Segment stub({1.0, 0.05}, {1.0, 3.0});
  EXPECT_NEAR(*stub.discContact({0, 0}, unit(0), r), 1.0 - std::sqrt(r * r - 0.05 * 0.05), kExact);
  const Box b({2.0, 0.0}, 1.0, 1.0, 0.0);
  EXPECT_NEAR(*b.discContact({0, 0}, unit(0), r), 1.5 - r, kExact);
  // Passing beside the box corner within r touches it at the rounded corner.
  const double y = 0.55;
  EXPECT_NEAR(*b.discContact({0, y}, unit(0), r), 1.5 - std::sqrt(r * r - 0.05 * 0.05), kExact);
  EXPECT_FALSE(b.discContact({0, 0.61}, unit(0), r).has_value());
  // Already overlapping: no motion at all.
  EXPECT_EQ(*b.discContact({1.45, 0}, unit(180), r), 0.0);
}

TEST(DistanceToSegment, PathsPastEachKind) {
  const Cylinder c({0.0, 1.0}, 0.5);
  EXPECT_NEAR(c.distanceToSegment({-1, 0}, {1, 0}), 0.5, kExact);
  const Box b({0.0, 2.0}, 1.0, 1.0, 0.0);
  EXPECT_NEAR(b.distanceToSegment({-1, 0}, {1, 0}), 1.5, kExact);
  EXPECT_EQ(b.distanceToSegment({0, 0}, {0, 5}), 0.0);  // passes through
  const Segment s({2, -1}, {2, 1});
  EXPECT_NEAR(s.distanceToSegment({0, 0}, {1.5, 0}), 0.5, kExact);
}

TEST(Shapes, BoundingCirclesHoldTheOutline) {
  const Box b({1.0, -1.0}, 2.0, 0.5, 0.3);
  const Cylinder c({0.0, 0.0}, 0.4);
  const Segment s({0, 0}, {3, 4});
  for (const Shape* shape : std::initializer_list<const Shape*>{&b, &c, &s}) {
    const BoundingCircle bc = shape->boundingCircle();
    for (const auto& p : shape->outline(16)) {
      EXPECT_LE((p - bc.center_m).norm(), bc.radius_m + 1e-12);
    }
  }
  EXPECT_EQ(b.outline().size(), 4u);
  EXPECT_EQ(s.outline().size(), 2u);
  EXPECT_EQ(c.outline(10).size(), 10u);
}

}  // namespace
}  // namespace apfm::sim
