#include "apfm/sim/world_importer.h"

#include <sys/stat.h>

#include <memory>
#include <string_view>

#include "apfm/error.h"
#include "apfm/json_file.h"
#include "apfm/json_path.h"
#include "apfm/sim/box.h"
#include "apfm/sim/cylinder.h"
#include "apfm/sim/polyline.h"
#include "apfm/sim/room_file.h"
#include "plain_world_reader.h"
#include "sdf_module.h"

namespace apfm::sim {

ImportedWorld importWorld(const std::string& path, const Parameters& params,
                          const std::string& robot_name,
                          const std::vector<std::string>& model_paths) {
  // Read once with the cap (a pipe or /dev/zero has no size to check) to count the models;
  // libsdformat then reads the file itself, so it must be a regular one.
  const std::string text = readTextFile(path, kMaxWorldFileBytes);
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) {
    throw Error(path + ": a world must be a regular file");
  }
  std::size_t models = 0;
  for (const std::string_view tag : {"<model", "<include"}) {
    for (std::size_t at = text.find(tag); at != std::string::npos; at = text.find(tag, at + 1)) {
      ++models;
    }
  }
  if (models > kMaxWorldModels) {
    throw Error(path + ": a world has at most " + std::to_string(kMaxWorldModels) +
                " models and includes, this one " + std::to_string(models));
  }
  SdfWorldRequest request;
  request.path = path;
  request.lidar_height_m = params.lidar_height;
  request.robot_name = robot_name;
  request.model_paths = model_paths;
  SdfWorld world;
  // A plain world (BARN's, the TurtleBot3 ones) is read here in milliseconds; any other goes
  // to SDFormat, which takes about 2 s of CPU for one BARN world.
  if (!PlainWorldReader::read(text, request, world)) {
    std::string why;
    const ReadSdfWorldFn read = SdfModule::reader(why);
    if (!read) throw Error(path + ": " + why);
    read(&request, &world);
  }
  if (!world.error.empty()) throw Error(world.error);

  ImportedWorld result;
  for (const SdfObstacle& o : world.obstacles) {
    const Eigen::Vector2d center(o.x_m, o.y_m);
    switch (o.kind) {
      case SdfObstacle::Kind::kBox:
        result.room.addObstacle(std::make_shared<Box>(center, o.size_x_m, o.size_y_m, o.yaw_rad));
        break;
      case SdfObstacle::Kind::kCylinder:
        result.room.addObstacle(std::make_shared<Cylinder>(center, o.radius_m));
        break;
      case SdfObstacle::Kind::kPolyline: {
        std::vector<Polyline::Path> paths;
        for (const SdfPath& chain : o.paths) {
          Polyline::Path points;
          points.closed = chain.closed;
          for (std::size_t i = 0; i + 1 < chain.xy_m.size(); i += 2) {
            points.points_m.emplace_back(chain.xy_m[i], chain.xy_m[i + 1]);
          }
          paths.push_back(std::move(points));
        }
        result.room.addObstacle(std::make_shared<Polyline>(std::move(paths)));
        break;
      }
    }
  }
  if (world.has_robot) {
    result.room.setStart(Pose2D{world.start_x_m, world.start_y_m, world.start_yaw_rad});
  }
  result.warnings = std::move(world.warnings);
  if (!world.has_robot) {
    result.warnings.push_back(path +
                              ": no robot model (turtlebot3_burger, turtlebot3_waffle...): "
                              "the start is the origin facing +x unless given (--start)");
  }
  // Without a robot model the start is a stand-in that may well lie inside an obstacle (the
  // TurtleBot3 world has a pillar at the origin): the caller puts the real one in (--start, a
  // sample's spawn pose) and checks the room then.
  if (world.has_robot) validateRoom(result.room, JsonPath(path));
  return result;
}

}  // namespace apfm::sim
