#include "panels/room_drawing.h"

#include <QTransform>
#include <cmath>

namespace {

double numberAt(const nlohmann::json& object, const char* key, double fallback) {
  if (!object.is_object()) return fallback;
  const auto it = object.find(key);
  return (it != object.end() && it->is_number()) ? it->get<double>() : fallback;
}

std::optional<QPointF> pointAt(const nlohmann::json& room, const char* key) {
  const auto it = room.find(key);
  if (it == room.end() || !it->is_object()) return std::nullopt;
  return QPointF(numberAt(*it, "x", 0.0), numberAt(*it, "y", 0.0));
}

}  // namespace

QRectF RoomDrawing::bounds() const {
  QRectF box = walls.value_or(QRectF());
  for (const QPainterPath& shape : shapes) box = box.united(shape.boundingRect());
  if (start) box = box.united(QRectF(*start, QSizeF(0.01, 0.01)));
  if (goal) box = box.united(QRectF(*goal, QSizeF(0.01, 0.01)));
  return box;
}

RoomDrawing roomDrawingFromJson(const nlohmann::json& room) {
  RoomDrawing out;
  if (!room.is_object()) return out;
  if (const auto it = room.find("room"); it != room.end() && it->is_object()) {
    const double width = numberAt(*it, "width", 0.0);
    const double height = numberAt(*it, "height", 0.0);
    if (width > 0.0 && height > 0.0) out.walls = QRectF(-width / 2, -height / 2, width, height);
  }
  out.start = pointAt(room, "start");
  out.goal = pointAt(room, "goal");
  const auto obstacles = room.find("obstacles");
  if (obstacles == room.end() || !obstacles->is_array()) return out;
  int index = 0;
  for (const nlohmann::json& obstacle : *obstacles) {
    const std::string type =
        obstacle.is_object() && obstacle.contains("type") && obstacle["type"].is_string()
            ? obstacle["type"].get<std::string>()
            : std::string();
    const QPointF centre(numberAt(obstacle, "x", 0.0), numberAt(obstacle, "y", 0.0));
    QPainterPath path;
    if (type == "cylinder" || type == "sphere" || type == "circle") {
      const double radius = numberAt(obstacle, "radius", 0.0);
      path.addEllipse(centre, radius, radius);
    } else if (type == "box") {
      const double width = numberAt(obstacle, "width", 0.0);
      const double height = numberAt(obstacle, "height", 0.0);
      QPainterPath box;
      box.addRect(QRectF(-width / 2, -height / 2, width, height));
      QTransform place;
      place.translate(centre.x(), centre.y());
      place.rotate(numberAt(obstacle, "yaw_deg", 0.0));
      path = place.map(box);
    } else if (type == "segment") {
      path.moveTo(numberAt(obstacle, "x1", 0.0), numberAt(obstacle, "y1", 0.0));
      path.lineTo(numberAt(obstacle, "x2", 0.0), numberAt(obstacle, "y2", 0.0));
    } else {
      out.problems.append(QStringLiteral("obstacles[%1]: unknown type '%2'")
                              .arg(index)
                              .arg(QString::fromStdString(type)));
    }
    if (!path.isEmpty()) out.shapes.append(path);
    ++index;
  }
  return out;
}
