#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <memory>

#include "apfm/error.h"
#include "apfm/eval/evaluator.h"
#include "apfm/eval/results_csv.h"
#include "apfm/eval/room_generator.h"
#include "apfm/eval/statistics.h"
#include "apfm/eval/summary.h"
#include "apfm/external_planner.h"
#include "apfm/sim/cylinder.h"
#include "apfm/sim/room_file.h"

namespace apfm::eval {
namespace {

TEST(Statistics, WilsonIntervalKnownValues) {
  // By hand: p = 8/10, z = 1.96: centre (0.8 + 0.19207) / 1.38415 = 0.71683,
  // half 1.96 sqrt(0.016 + 0.0096040) / 1.38415 = 0.22656 -> [0.4902, 0.9433].
  const Proportion p = wilson(8, 10);
  EXPECT_DOUBLE_EQ(p.rate, 0.8);
  EXPECT_NEAR(p.low, 0.4902, 1e-4);
  EXPECT_NEAR(p.high, 0.9433, 1e-4);
  const Proportion none = wilson(0, 20);
  EXPECT_EQ(none.low, 0.0);
  EXPECT_NEAR(none.high, 0.1611, 1e-4);
  EXPECT_EQ(wilson(0, 0).rate, 0.0);
}

TEST(Statistics, MeanIntervalKnownValues) {
  // By hand: 1, 2, 3, 4, 5: mean 3, s = sqrt(2.5) = 1.58114, t(0.975, 4) = 2.776445,
  // half 2.776445 * 1.58114 / sqrt(5) = 1.96324.
  const MeanInterval m = meanInterval({1, 2, 3, 4, 5});
  EXPECT_DOUBLE_EQ(m.mean, 3.0);
  EXPECT_NEAR(m.low, 3.0 - 1.96324, 1e-5);
  EXPECT_NEAR(m.high, 3.0 + 1.96324, 1e-5);
  const MeanInterval one = meanInterval({0.25});
  EXPECT_EQ(one.low, 0.25);
  EXPECT_EQ(one.high, 0.25);
  EXPECT_TRUE(std::isnan(meanInterval({}).mean));
}

TEST(Statistics, Median) {
  EXPECT_EQ(median({3, 1, 2}), 2);
  EXPECT_EQ(median({4, 1, 3, 2}), 2.5);
  EXPECT_TRUE(std::isnan(median({})));
}

TEST(RoomGenerator, SameSeedSameRoomsAndAllSolvable) {
  const RoomGenerator a("mixed", 7), b("mixed", 7), c("mixed", 8);
  for (int i = 0; i < 9; ++i) {
    const auto ra = a.generate(i), rb = b.generate(i);
    EXPECT_EQ(sim::roomToJson(ra.room), sim::roomToJson(rb.room));
    EXPECT_EQ(ra.difficulty, (std::vector<std::string>{"easy", "medium", "hard"})[i % 3]);
    ASSERT_TRUE(ra.room.goal().has_value());
    const Eigen::Vector2d start(ra.room.start().x_m, ra.room.start().y_m);
    EXPECT_TRUE(discPathExists(ra.room, start, *ra.room.goal(), 0.1)) << ra.name;
  }
  EXPECT_NE(sim::roomToJson(a.generate(0).room), sim::roomToJson(c.generate(0).room));
  // Room i does not depend on how many were made before it.
  EXPECT_EQ(sim::roomToJson(a.generate(5).room), sim::roomToJson(a.generate(0, 6)[5].room));
  EXPECT_THROW(RoomGenerator("insane", 1), Error);
}

TEST(RoomGenerator, HarderRoomsAreDenser) {
  const RoomGenerator easy("easy", 3), hard("hard", 3);
  std::size_t n_easy = 0, n_hard = 0;
  for (int i = 0; i < 10; ++i) {
    n_easy += easy.generate(i).room.obstacles().size();
    n_hard += hard.generate(i).room.obstacles().size();
  }
  EXPECT_GT(n_hard, 2 * n_easy);
}

TEST(RoomGenerator, DynamicRoomsAreMediumWithMovingCylinders) {
  const RoomGenerator dynamic("dynamic", 5), again("dynamic", 5);
  for (int i = 0; i < 8; ++i) {
    const auto room = dynamic.generate(i);
    EXPECT_EQ(room.difficulty, "dynamic");
    EXPECT_EQ(room.name.substr(room.name.size() - 8), "_dynamic");
    const std::size_t moving = room.room.movingCylinders().size();
    EXPECT_GE(moving, 2u) << room.name;
    EXPECT_LE(moving, 4u) << room.name;
    EXPECT_GE(room.room.obstacles().size() - moving, 1u) << room.name;
    EXPECT_EQ(sim::roomToJson(room.room), sim::roomToJson(again.generate(i).room));
    // What it writes reads back as a valid room (moving cylinders inside the walls).
    EXPECT_NO_THROW(sim::roomFromJson(sim::roomToJson(room.room), JsonPath("r")));
  }
  // Mixed rooms never move: a seed's mixed rooms are what they were before dynamic existed.
  for (const auto& room : RoomGenerator("mixed", 5).generate(0, 6)) {
    EXPECT_FALSE(room.room.hasMovingObstacles()) << room.name;
  }
}

TEST(DiscPath, BlockedCorridorIsUnsolvable) {
  sim::Room room;
  room.setWalls(sim::RoomWalls{4.0, 1.0});
  room.setStart(Pose2D{-1.5, 0, 0});
  room.setGoal(Eigen::Vector2d(1.5, 0));
  EXPECT_TRUE(discPathExists(room, {-1.5, 0}, {1.5, 0}, 0.1));
  // A cylinder of radius 0.45 in a corridor 1 m high leaves gaps of 0.05 m: too narrow.
  room.addObstacle(std::make_shared<sim::Cylinder>(Eigen::Vector2d(0, 0), 0.45));
  EXPECT_FALSE(discPathExists(room, {-1.5, 0}, {1.5, 0}, 0.1));
}

TEST(Evaluator, DeterministicWhateverTheThreadsAndShards) {
  const auto rooms = RoomGenerator("mixed", 7).generate(0, 6);
  const Evaluator one({"laplace", "apf"}, Parameters{}, 1);
  const Evaluator two({"laplace", "apf"}, Parameters{}, 2);
  const auto a = one.run(rooms);
  const auto b = two.run(rooms);
  ASSERT_EQ(a.size(), 12u);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(a[i].sameOutcome(b[i])) << i;
  EXPECT_EQ(a[0].method, "laplace");
  EXPECT_EQ(a[1].method, "apf");
  // Two shards merged summarize like one run.
  auto s0 = one.run(shard(rooms, 0, 2));
  const auto s1 = one.run(shard(rooms, 1, 2));
  s0.insert(s0.end(), s1.begin(), s1.end());
  auto strip = [](nlohmann::json j) {
    for (auto* list : {&j["methods"], &j["by_difficulty"]}) {
      for (auto& g : *list) g.erase("median_compute_us");
    }
    return j;
  };
  EXPECT_EQ(strip(Summary(a).toJson()), strip(Summary(s0).toJson()));
  for (const auto& r : a) {
    EXPECT_THAT(r.status,
                testing::AnyOf("reached", "reached_wall_ahead", "collision", "stuck", "max_steps"));
    EXPECT_GE(r.path_efficiency, 0.0);
    EXPECT_LE(r.path_efficiency, 1.0);
    EXPECT_GT(r.steps, 0);
  }
}

// A planner outside the registry: it answers "straight on" until step `fail_at`, then fails.
class StraightOn final : public ExternalPlanner {
 public:
  explicit StraightOn(int fail_at) : fail_at_(fail_at) {}
  nlohmann::json answer(const nlohmann::json& request) override {
    if (request["step"].get<int>() == fail_at_) throw PlannerError("raised ValueError: enough");
    return {{"safe_angle_deg", 0.0}};
  }

 private:
  int fail_at_;
};

TEST(Evaluator, AnExternalMethodIsEvaluatedAfterTheNamedOnes) {
  const auto rooms = RoomGenerator("mixed", 7).generate(0, 2);
  Evaluator e({"laplace"}, Parameters{}, 2);
  std::atomic<int> made{0};
  e.addExternalMethod("python:straight", [&made] {
    ++made;
    return std::make_unique<StraightOn>(3);
  });
  const auto rows = e.run(rooms);
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(made.load(), 2);  // one planner per run
  for (std::size_t i : {1u, 3u}) {
    EXPECT_EQ(rows[i].method, "python:straight");
    EXPECT_EQ(rows[i].room, rows[i - 1].room);
    // Ended by the planner at step 3 unless the room ended the run first, the frames kept.
    if (rows[i].status == "planner_error") {
      EXPECT_EQ(rows[i].steps, 3) << i;
    }
  }
  EXPECT_THROW(e.addExternalMethod("laplace", [] { return std::make_unique<StraightOn>(0); }),
               Error);
  // The external method alone is a method enough.
  Evaluator alone({}, Parameters{}, 1);
  alone.addExternalMethod("python:straight", [] { return std::make_unique<StraightOn>(0); });
  const auto lone = alone.run(rooms);
  ASSERT_EQ(lone.size(), 2u);
  EXPECT_EQ(lone[0].status, "planner_error");
  EXPECT_EQ(lone[0].steps, 0);
  EXPECT_THROW(Evaluator({}, Parameters{}, 1).run(rooms), Error);
}

TEST(ResultsCsv, RoundTripsExactly) {
  RunMetrics r;
  r.room = "room, \"odd\" name";
  r.difficulty = "hard";
  r.method = "sech";
  r.status = "stuck";
  r.steps = 21;
  r.path_length_m = 0.1 + 0.2;
  r.min_clearance_m = INFINITY;
  r.heading_oscillation_deg = 1.0 / 3.0;
  const auto back = parseResultsCsv(resultsToCsv({r, r}), "mem");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_TRUE(back[1].sameOutcome(r));
  EXPECT_THROW(parseResultsCsv("a,b\n1,2\n", "x.csv"), Error);
  EXPECT_THAT(
      [] {
        try {
          parseResultsCsv(resultsToCsv({}) + "r,,laplace,reached,ten,1,1,1,1,1,1,1,1,\n", "x.csv");
        } catch (const Error& e) {
          return std::string(e.what());
        }
        return std::string();
      }(),
      testing::HasSubstr("x.csv: line 2: column steps"));
}

}  // namespace
}  // namespace apfm::eval
