#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "apfm/parameters.h"
#include "apfm/sim/room.h"

namespace apfm::eval {

/// A generated room with its name (`room_0007_hard`) and difficulty.
struct GeneratedRoom {
  std::string name;
  std::string difficulty;
  sim::Room room;
};

/// Makes rooms of graded difficulty with a start on the left and a goal point on the right.
/// Difficulty grows with obstacle density and narrower gaps: easy rooms keep 0.8 m between
/// obstacles, medium 0.5 m, hard 0.3 m (the robot is 0.2 m wide). Every room is checked solvable
/// by a grid search for the robot's disc from start to goal, so a failure is the planner's, never
/// the room's. The same seed gives the same rooms, on any machine (no std distributions).
/// Dynamic rooms are medium ones plus 2 to 4 moving cylinders (0.05 to 0.2 m/s, any heading,
/// bouncing off the walls, see sim::Room); their solvability is checked without the moving ones.
class RoomGenerator {
 public:
  /// `difficulty`: easy, medium, hard, dynamic or mixed (easy, medium, hard in turn, so that a
  /// seed's mixed rooms stay what they were before dynamic existed). Throws apfm::Error
  /// for another name. `robot_width_m` is the disc the solvability check moves.
  RoomGenerator(std::string difficulty, std::uint64_t seed, double robot_width_m = 0.2);
  /// The same for the robot of `params`: the check moves the circle that holds its footprint
  /// (a robot that turns in place can follow any path that circle can).
  RoomGenerator(std::string difficulty, std::uint64_t seed, const Parameters& params);

  /// Room `index` (from 0); independent of the rooms before it.
  GeneratedRoom generate(int index) const;
  std::vector<GeneratedRoom> generate(int first, int count) const;

  static const std::vector<std::string>& difficulties();

 private:
  std::string difficulty_;
  std::uint64_t seed_;
  double robot_width_m_;
};

/// True when a disc of `radius_m` can move from `from` to `to` without touching any shape of the
/// room (8-connected search on a grid of `cell_m`, keeping a 1 cm margin).
bool discPathExists(const sim::Room& room, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                    double radius_m, double cell_m = 0.05);

}  // namespace apfm::eval
