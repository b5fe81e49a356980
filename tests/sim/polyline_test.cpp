#include "apfm/sim/polyline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "apfm/json_path.h"
#include "apfm/sim/box.h"
#include "apfm/sim/room_file.h"
#include "apfm/sim/segment.h"
#include "temp_files.h"

namespace apfm::sim {
namespace {

using test::errorOf;

Polyline square(double half) {
  return Polyline({{{{-half, -half}, {half, -half}, {half, half}, {-half, half}}, true}});
}

// A closed square answers every query as the box of the same corners does, and an open chain as
// its pieces, as segments, do: the same exact primitives, only grouped.
TEST(Polyline, AgreesWithTheBoxAndTheSegmentsItIsMadeOf) {
  const Polyline poly = square(0.5);
  const Box box({0.0, 0.0}, 1.0, 1.0, 0.0);
  const Polyline chain({{{{-1.0, 2.0}, {0.0, 2.5}, {1.0, 2.0}}, false}});
  const Segment s1({-1.0, 2.0}, {0.0, 2.5}), s2({0.0, 2.5}, {1.0, 2.0});
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector2d p(u(rng), u(rng));
    const double a = u(rng);
    const Eigen::Vector2d dir(std::cos(a), std::sin(a));
    const Eigen::Vector2d q(u(rng), u(rng));
    EXPECT_EQ(poly.rayDistance(p, dir).has_value(), box.rayDistance(p, dir).has_value());
    if (box.rayDistance(p, dir)) {
      EXPECT_NEAR(*poly.rayDistance(p, dir), *box.rayDistance(p, dir), 1e-12);
    }
    EXPECT_NEAR(poly.distanceTo(p), box.distanceTo(p), 1e-12);
    EXPECT_NEAR(poly.distanceToSegment(p, q), box.distanceToSegment(p, q), 1e-12);
    const auto pc = poly.discContact(p, dir, 0.1), bc = box.discContact(p, dir, 0.1);
    EXPECT_EQ(pc.has_value(), bc.has_value());
    if (pc && bc) {
      EXPECT_NEAR(*pc, *bc, 1e-9);
    }

    EXPECT_NEAR(chain.distanceTo(p), std::min(s1.distanceTo(p), s2.distanceTo(p)), 1e-12);
    const auto r1 = s1.rayDistance(p, dir), r2 = s2.rayDistance(p, dir);
    const auto rc = chain.rayDistance(p, dir);
    EXPECT_EQ(rc.has_value(), r1.has_value() || r2.has_value());
    if (rc) {
      EXPECT_NEAR(*rc, std::min(r1.value_or(1e300), r2.value_or(1e300)), 1e-12);
    }
    const auto d1 = s1.discContact(p, dir, 0.2), d2 = s2.discContact(p, dir, 0.2);
    const auto dc = chain.discContact(p, dir, 0.2);
    EXPECT_EQ(dc.has_value(), d1.has_value() || d2.has_value());
    if (dc) {
      EXPECT_NEAR(*dc, std::min(d1.value_or(1e300), d2.value_or(1e300)), 1e-12);
    }
  }
}

TEST(Polyline, TwoLoopsBoundARingByTheEvenOddRule) {
  const Polyline ring({square(2.0).paths()[0], square(1.5).paths()[0]});
  EXPECT_FALSE(ring.inside({0.0, 0.0}));
  EXPECT_TRUE(ring.inside({1.8, 0.3}));
  EXPECT_FALSE(ring.inside({2.5, 0.0}));
  EXPECT_EQ(ring.distanceTo({0.0, 0.0}), 1.5);
  EXPECT_EQ(ring.distanceTo({1.8, 0.0}), 0.0);
  EXPECT_EQ(*ring.rayDistance({0.0, 0.0}, {1.0, 0.0}), 1.5);
  EXPECT_NEAR(*ring.discContact({0.0, 0.0}, {0.0, 1.0}, 0.25), 1.25, 1e-12);
  EXPECT_EQ(ring.pieceCount(), 8u);
}

TEST(Polyline, RoomFilesWriteItAsPointsAndCheckThem) {
  const std::string doc =
      R"({"start": {"x": -5, "y": -5}, "obstacles": [{"type": "polyline", "paths": [{"points": [[0, 0], [1, 0], [1, 1]],
          "closed": true}, {"points": [[3, 0], [4, 0]]}]}]})";
  const Room room = roomFromJson(nlohmann::json::parse(doc), JsonPath("r.json"));
  ASSERT_EQ(room.obstacles().size(), 1u);
  EXPECT_EQ(room.obstacles()[0]->kind(), ShapeKind::kPolyline);
  const nlohmann::json back = room.obstacles()[0]->toJson();
  EXPECT_EQ(back.dump(), R"({"paths":[{"closed":true,"points":[[0.0,0.0],[1.0,0.0],[1.0,1.0]]},)"
                         R"({"closed":false,"points":[[3.0,0.0],[4.0,0.0]]}],"type":"polyline"})");
  auto err = [](const std::string& obstacle) {
    return errorOf([&] {
      roomFromJson(nlohmann::json::parse(R"({"start": {"x": -9, "y": -9}, "obstacles": [)" +
                                         obstacle + "]}"),
                   JsonPath("r.json"));
    });
  };
  EXPECT_EQ(err(R"({"type": "polyline", "paths": [{"points": [[0, 0], [1, 0]], "closed": true}]})"),
            "r.json: obstacles[0].paths[0].points: a closed path needs at least 3 points");
  EXPECT_EQ(err(R"({"type": "polyline", "paths": [{"points": [[0, 0, 1], [1, 0]]}]})"),
            "r.json: obstacles[0].paths[0].points[0]: a point is [x, y]");
  EXPECT_EQ(err(R"({"type": "polyline", "paths": [{"points": [[0, 0], [1, 0]], "shut": true}]})"),
            "r.json: obstacles[0].paths[0].shut: unknown key 'shut'");
  EXPECT_EQ(err(R"({"type": "polyline", "paths": []})"),
            "r.json: obstacles[0].paths: a polyline needs at least one path");
}

}  // namespace
}  // namespace apfm::sim
