#include "panels/room_drawing.h"

#include <QPolygonF>
#include <exception>

#include "apfm/json_path.h"
#include "apfm/sim/cylinder.h"
#include "apfm/sim/polyline.h"
#include "apfm/sim/room.h"
#include "apfm/sim/room_file.h"

namespace apfm::plotter {

namespace {

QPointF toQt(const Eigen::Vector2d& point) { return QPointF(point.x(), point.y()); }

}  // namespace

QPainterPath shapePath(const apfm::sim::Shape& shape) {
  QPainterPath path;
  if (shape.kind() == apfm::sim::ShapeKind::kCylinder) {
    // An exact circle draws better at any zoom than the 64-gon of outline().
    const auto& cylinder = static_cast<const apfm::sim::Cylinder&>(shape);
    path.addEllipse(toQt(cylinder.center()), cylinder.radiusM(), cylinder.radiusM());
    return path;
  }
  if (shape.kind() == apfm::sim::ShapeKind::kPolyline) {
    // One subpath per chain; the path's odd-even fill shows a wall's ring between its outer and
    // inner loop, as the shape's even-odd rule has it.
    for (const auto& chain : static_cast<const apfm::sim::Polyline&>(shape).paths()) {
      QPolygonF polygon;
      for (const Eigen::Vector2d& point : chain.points_m) polygon.append(toQt(point));
      path.addPolygon(polygon);
      if (chain.closed) path.closeSubpath();
    }
    return path;
  }
  QPolygonF polygon;
  for (const Eigen::Vector2d& point : shape.outline()) polygon.append(toQt(point));
  if (shape.kind() == apfm::sim::ShapeKind::kSegment) {
    path.addPolygon(polygon);  // open: a wall of no thickness
  } else {
    path.addPolygon(polygon);
    path.closeSubpath();
  }
  return path;
}

QRectF RoomDrawing::bounds() const {
  QRectF box = walls.value_or(QRectF());
  for (const QPainterPath& shape : shapes) box = box.united(shape.boundingRect());
  if (start) box = box.united(QRectF(*start, QSizeF(0.01, 0.01)));
  if (goal) box = box.united(QRectF(*goal, QSizeF(0.01, 0.01)));
  return box;
}

std::optional<apfm::sim::Room> recordedRoom(const nlohmann::json& room_json, QString* problem) {
  if (!room_json.is_object()) return std::nullopt;
  try {
    return apfm::sim::roomFromJson(room_json, apfm::JsonPath("recording", "meta.room"));
  } catch (const std::exception& error) {
    if (problem) *problem = QString::fromStdString(error.what());
    return std::nullopt;
  }
}

RoomDrawing roomDrawingOf(const apfm::sim::Room& room) {
  RoomDrawing out;
  if (const auto& walls = room.walls()) {
    out.walls = QRectF(-walls->width_m / 2, -walls->height_m / 2, walls->width_m, walls->height_m);
  }
  for (const auto& shape : room.obstacles()) out.shapes.append(shapePath(*shape));
  out.start = QPointF(room.start().x_m, room.start().y_m);
  if (room.goal()) out.goal = toQt(*room.goal());
  return out;
}

}  // namespace apfm::plotter
