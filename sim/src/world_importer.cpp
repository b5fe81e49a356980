#include "apfm/sim/world_importer.h"

#include <fstream>
#include <memory>

#include "apfm/error.h"
#include "apfm/json_path.h"
#include "apfm/sim/box.h"
#include "apfm/sim/cylinder.h"
#include "apfm/sim/room_file.h"
#include "sdf_module.h"

namespace apfm::sim {

ImportedWorld importWorld(const std::string& path, const Parameters& params,
                          const std::string& robot_name) {
  if (!std::ifstream(path).good()) throw Error(path + ": cannot open the file");
  std::string why;
  const ReadSdfWorldFn read = SdfModule::reader(why);
  if (!read) throw Error(path + ": " + why);
  SdfWorld world;
  read(path.c_str(), params.lidar_height, robot_name.c_str(), &world);
  if (!world.error.empty()) throw Error(world.error);

  ImportedWorld result;
  for (const SdfObstacle& o : world.obstacles) {
    const Eigen::Vector2d center(o.x_m, o.y_m);
    if (o.is_box) {
      result.room.addObstacle(std::make_shared<Box>(center, o.size_x_m, o.size_y_m, o.yaw_rad));
    } else {
      result.room.addObstacle(std::make_shared<Cylinder>(center, o.radius_m));
    }
  }
  if (world.has_robot) {
    result.room.setStart(Pose2D{world.start_x_m, world.start_y_m, world.start_yaw_rad});
  }
  result.warnings = std::move(world.warnings);
  if (!world.has_robot) {
    result.warnings.push_back(path +
                              ": no robot model (turtlebot3_burger, turtlebot3_waffle...): "
                              "the start is the origin facing +x");
  }
  validateRoom(result.room, JsonPath(path));
  return result;
}

}  // namespace apfm::sim
