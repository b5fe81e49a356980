#include "apfm/sim/room_file.h"

#include <cmath>
#include <memory>

#include "apfm/angles.h"
#include "apfm/json_file.h"
#include "apfm/sim/box.h"
#include "apfm/sim/cylinder.h"
#include "apfm/sim/polyline.h"
#include "apfm/sim/segment.h"

namespace apfm::sim {

namespace {

double numberAt(const nlohmann::json& obj, const JsonPath& where, const std::string& name) {
  return where.key(name).number(where.required(obj, name));
}

double optionalNumberAt(const nlohmann::json& obj, const JsonPath& where, const std::string& name,
                        double fallback) {
  return obj.contains(name) ? where.key(name).number(obj.at(name)) : fallback;
}

double positiveAt(const nlohmann::json& obj, const JsonPath& where, const std::string& name) {
  const double v = numberAt(obj, where, name);
  if (!(v > 0.0)) where.key(name).fail("must be positive, is " + nlohmann::json(v).dump());
  return v;
}

Room::ShapePtr obstacleFromJson(const nlohmann::json& value, const JsonPath& where) {
  const auto& obj = where.object(value);
  const std::string& type = where.key("type").string(where.required(obj, "type"));
  if (type == "cylinder") {
    where.rejectUnknownKeys(obj, {"type", "x", "y", "radius", "vx", "vy"});
    const Eigen::Vector2d c(numberAt(obj, where, "x"), numberAt(obj, where, "y"));
    const double r = positiveAt(obj, where, "radius");
    const Eigen::Vector2d v(optionalNumberAt(obj, where, "vx", 0.0),
                            optionalNumberAt(obj, where, "vy", 0.0));
    for (const char* name : {"vx", "vy"}) {
      const double speed = std::abs(optionalNumberAt(obj, where, name, 0.0));
      if (speed > kMaxObstacleSpeedMps) {
        where.key(name).fail("a moving cylinder is at most " +
                             nlohmann::json(kMaxObstacleSpeedMps).dump() + " m/s fast, is " +
                             nlohmann::json(speed).dump());
      }
    }
    return std::make_shared<Cylinder>(c, r, v);
  }
  if (type == "box") {
    where.rejectUnknownKeys(obj, {"type", "x", "y", "width", "height", "yaw_deg"});
    const Eigen::Vector2d c(numberAt(obj, where, "x"), numberAt(obj, where, "y"));
    const double w = positiveAt(obj, where, "width");
    const double h = positiveAt(obj, where, "height");
    return std::make_shared<Box>(
        Box::fromYawDeg(c, w, h, optionalNumberAt(obj, where, "yaw_deg", 0.0)));
  }
  if (type == "segment") {
    where.rejectUnknownKeys(obj, {"type", "x1", "y1", "x2", "y2"});
    const Eigen::Vector2d a(numberAt(obj, where, "x1"), numberAt(obj, where, "y1"));
    const Eigen::Vector2d b(numberAt(obj, where, "x2"), numberAt(obj, where, "y2"));
    if (a == b) where.fail("a segment needs two different ends");
    return std::make_shared<Segment>(a, b);
  }
  if (type == "polyline") {
    where.rejectUnknownKeys(obj, {"type", "paths"});
    const JsonPath at = where.key("paths");
    const auto& list = at.array(where.required(obj, "paths"));
    if (list.empty()) at.fail("a polyline needs at least one path");
    std::vector<Polyline::Path> paths;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const JsonPath pa = at.index(i);
      const auto& p = pa.object(list[i]);
      pa.rejectUnknownKeys(p, {"points", "closed"});
      Polyline::Path path;
      if (p.contains("closed")) {
        if (!p.at("closed").is_boolean()) pa.key("closed").fail("must be true or false");
        path.closed = p.at("closed").get<bool>();
      }
      const JsonPath pts = pa.key("points");
      const auto& points = pts.array(pa.required(p, "points"));
      for (std::size_t k = 0; k < points.size(); ++k) {
        const JsonPath pk = pts.index(k);
        const auto& xy = pk.array(points[k]);
        if (xy.size() != 2) pk.fail("a point is [x, y]");
        path.points_m.emplace_back(pk.index(0).number(xy[0]), pk.index(1).number(xy[1]));
      }
      const std::size_t least = path.closed ? 3 : 2;
      if (path.points_m.size() < least) {
        pts.fail(std::string("a ") + (path.closed ? "closed" : "open") + " path needs at least " +
                 std::to_string(least) + " points");
      }
      paths.push_back(std::move(path));
    }
    return std::make_shared<Polyline>(std::move(paths));
  }
  where.key("type").fail("unknown obstacle type \"" + type +
                         "\" (known: cylinder, box, segment, polyline)");
}

}  // namespace

Room roomFromJson(const nlohmann::json& doc, const JsonPath& where) {
  const auto& obj = where.object(doc);
  where.rejectUnknownKeys(obj, {"room", "start", "goal", "obstacles"});
  Room room;
  if (obj.contains("room")) {
    const JsonPath at = where.key("room");
    const auto& r = at.object(obj.at("room"));
    at.rejectUnknownKeys(r, {"width", "height"});
    room.setWalls(RoomWalls{positiveAt(r, at, "width"), positiveAt(r, at, "height")});
  }
  if (obj.contains("start")) {
    const JsonPath at = where.key("start");
    const auto& s = at.object(obj.at("start"));
    at.rejectUnknownKeys(s, {"x", "y", "yaw_deg"});
    room.setStart(Pose2D{numberAt(s, at, "x"), numberAt(s, at, "y"),
                         degToRad(optionalNumberAt(s, at, "yaw_deg", 0.0))});
  }
  if (obj.contains("goal")) {
    const JsonPath at = where.key("goal");
    const auto& g = at.object(obj.at("goal"));
    at.rejectUnknownKeys(g, {"x", "y"});
    room.setGoal(Eigen::Vector2d(numberAt(g, at, "x"), numberAt(g, at, "y")));
  }
  if (obj.contains("obstacles")) {
    const JsonPath at = where.key("obstacles");
    const auto& list = at.array(obj.at("obstacles"));
    if (list.size() > kMaxRoomObstacles) {
      at.fail("a room has at most " + std::to_string(kMaxRoomObstacles) + " obstacles, this one " +
              std::to_string(list.size()));
    }
    for (std::size_t i = 0; i < list.size(); ++i) {
      room.addObstacle(obstacleFromJson(list[i], at.index(i)));
    }
  }
  validateRoom(room, where);
  return room;
}

Room readRoomFile(const std::string& path) {
  return roomFromJson(readJsonFile(path), JsonPath(path));
}

void validateRoom(const Room& room, const JsonPath& where) {
  const Eigen::Vector2d start(room.start().x_m, room.start().y_m);
  if (!room.insideWalls(start)) where.key("start").fail("outside the room");
  const auto& obstacles = room.obstacles();
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    if (obstacles[i]->contains(start)) {
      where.key("start").fail("inside obstacles[" + std::to_string(i) + "] (a " +
                              std::string(shapeKindName(obstacles[i]->kind())) + ")");
    }
  }
  if (room.goal() && !room.insideWalls(*room.goal())) where.key("goal").fail("outside the room");
  // A moving cylinder bounces off the walls from the inside; one that starts across a wall would
  // have no path to follow.
  if (room.walls()) {
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      if (obstacles[i]->kind() != ShapeKind::kCylinder) continue;
      const auto& c = static_cast<const Cylinder&>(*obstacles[i]);
      if (!c.moves()) continue;
      const Eigen::Vector2d reach = c.center().cwiseAbs() + Eigen::Vector2d::Constant(c.radiusM());
      if (reach.x() > room.walls()->width_m / 2.0 || reach.y() > room.walls()->height_m / 2.0) {
        where.key("obstacles").index(i).fail("a moving cylinder must be inside the room's walls");
      }
    }
  }
}

nlohmann::json roomToJson(const Room& room) {
  nlohmann::json doc = nlohmann::json::object();
  if (room.walls())
    doc["room"] = {{"width", room.walls()->width_m}, {"height", room.walls()->height_m}};
  doc["start"] = {{"x", room.start().x_m},
                  {"y", room.start().y_m},
                  {"yaw_deg", radToDeg(room.start().yaw_rad)}};
  if (room.goal()) doc["goal"] = {{"x", room.goal()->x()}, {"y", room.goal()->y()}};
  nlohmann::json obstacles = nlohmann::json::array();
  for (const auto& shape : room.obstacles()) obstacles.push_back(shape->toJson());
  doc["obstacles"] = std::move(obstacles);
  return doc;
}

}  // namespace apfm::sim
