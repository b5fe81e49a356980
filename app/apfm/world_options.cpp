#include "world_options.h"

#include <cmath>
#include <sstream>

#include "apfm/angles.h"
#include "apfm/error.h"
#include "apfm/json_path.h"
#include "apfm/sim/room_file.h"

namespace apfm::cli {
namespace {

/// `count` comma-separated numbers, or an error naming the option and the form wanted.
std::vector<double> numbers(const std::string& text, int count, const std::string& option,
                            const std::string& form) {
  std::istringstream in(text);
  std::vector<double> v(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    char comma = ',';
    if (i > 0) in >> comma;
    in >> v[static_cast<std::size_t>(i)];
    if (!in || comma != ',' || !std::isfinite(v[static_cast<std::size_t>(i)])) {
      throw Error(option + ": \"" + text + "\" is not " + form);
    }
  }
  if (!(in >> std::ws).eof()) throw Error(option + ": \"" + text + "\" is not " + form);
  return v;
}

}  // namespace

void addWorldOptions(CLI::App& cmd, WorldOptions& opt, bool placement) {
  cmd.add_option("--model-path", opt.model_paths,
                 "Folder searched first for a Gazebo world's model:// URIs (repeatable)")
      ->take_all()
      ->allow_extra_args(false);
  if (!placement) return;
  cmd.add_option("--start", opt.start,
                 "X,Y,YAW_DEG: the start pose (world frame; m, m, degrees) instead of the room's");
  cmd.add_option("--goal", opt.goal,
                 "X,Y: the goal point (world frame, m) instead of the room's; without one a run "
                 "drives ahead until the wall (status reached_wall_ahead)");
}

Pose2D parsePose(const std::string& text, const std::string& option) {
  const std::vector<double> v = numbers(text, 3, option, "X,Y,YAW_DEG");
  return Pose2D{v[0], v[1], degToRad(v[2])};
}

sim::Room placed(sim::Room room, const WorldOptions& opt) {
  if (!opt.start.empty()) room.setStart(parsePose(opt.start, "--start"));
  if (!opt.goal.empty()) {
    const std::vector<double> v = numbers(opt.goal, 2, "--goal", "X,Y");
    room.setGoal(Eigen::Vector2d(v[0], v[1]));
  }
  sim::validateRoom(
      room, JsonPath(opt.start.empty() && opt.goal.empty() ? "the room" : "--start/--goal"));
  return room;
}

}  // namespace apfm::cli
