#include "room_editor.h"

#include <QUndoStack>
#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

#include "apfm/error.h"
#include "apfm/json_path.h"
#include "apfm/sim/box.h"
#include "apfm/sim/cylinder.h"
#include "apfm/sim/room_file.h"
#include "room_edit_command.h"

namespace apfm::plotter {

namespace {

// Smaller obstacles would vanish under the cursor and could not be picked again.
constexpr double kMinSizeM = 0.04;
constexpr double kNewCylinderRadiusM = 0.15;
constexpr double kNewBoxSideM = 0.3;

using ShapePtr = apfm::sim::Room::ShapePtr;

Eigen::Vector2d centerOf(const apfm::sim::Shape& shape) { return shape.boundingCircle().center_m; }

/// Walls and mesh cuts stay where the file put them: they have no centre or size to drag.
bool isFixed(const apfm::sim::Shape& shape) {
  return shape.kind() == apfm::sim::ShapeKind::kSegment ||
         shape.kind() == apfm::sim::ShapeKind::kPolyline;
}

ShapePtr movedTo(const apfm::sim::Shape& shape, const Eigen::Vector2d& center_m) {
  if (shape.kind() == apfm::sim::ShapeKind::kCylinder) {
    const auto& c = static_cast<const apfm::sim::Cylinder&>(shape);
    return std::make_shared<apfm::sim::Cylinder>(center_m, c.radiusM(), c.velocityMps());
  }
  if (shape.kind() == apfm::sim::ShapeKind::kBox) {
    const auto& b = static_cast<const apfm::sim::Box&>(shape);
    return std::make_shared<apfm::sim::Box>(
        apfm::sim::Box::fromYawDeg(center_m, b.widthM(), b.heightM(), b.yawDeg()));
  }
  return nullptr;  // walls and mesh cuts stay where the file put them (isFixed)
}

/// The shape with its resize handle brought to `handle_m`: a cylinder's radius becomes the
/// distance from its centre, a box's half sizes the handle's distance along its own axes.
ShapePtr resizedTo(const apfm::sim::Shape& shape, const Eigen::Vector2d& handle_m) {
  if (shape.kind() == apfm::sim::ShapeKind::kCylinder) {
    const auto& c = static_cast<const apfm::sim::Cylinder&>(shape);
    const double radius = std::max(kMinSizeM / 2.0, (handle_m - c.center()).norm());
    return std::make_shared<apfm::sim::Cylinder>(c.center(), radius, c.velocityMps());
  }
  if (shape.kind() == apfm::sim::ShapeKind::kBox) {
    const auto& b = static_cast<const apfm::sim::Box&>(shape);
    const Eigen::Vector2d d = handle_m - b.center();
    const double cos_yaw = std::cos(b.yawRad());
    const double sin_yaw = std::sin(b.yawRad());
    const Eigen::Vector2d local(cos_yaw * d.x() + sin_yaw * d.y(),
                                -sin_yaw * d.x() + cos_yaw * d.y());
    return std::make_shared<apfm::sim::Box>(
        apfm::sim::Box::fromYawDeg(b.center(), std::max(kMinSizeM, 2.0 * std::abs(local.x())),
                                   std::max(kMinSizeM, 2.0 * std::abs(local.y())), b.yawDeg()));
  }
  return nullptr;
}

}  // namespace

RoomEditor::RoomEditor(QObject* parent) : QObject(parent), stack_(new QUndoStack(this)) {}

void RoomEditor::setRoom(const apfm::sim::Room& room) {
  drag_.reset();
  stack_->clear();
  room_ = room;
  selected_ = -1;
  emit selectionChanged(selected_);
  emit roomChanged();
}

void RoomEditor::clear() {
  if (!room_) return;
  drag_.reset();
  stack_->clear();
  room_.reset();
  selected_ = -1;
  emit selectionChanged(selected_);
  emit roomChanged();
}

void RoomEditor::select(int obstacle) {
  if (!room_ || obstacle >= static_cast<int>(room_->obstacles().size())) obstacle = -1;
  if (obstacle == selected_) return;
  selected_ = std::max(-1, obstacle);
  emit selectionChanged(selected_);
  emit roomChanged();
}

RoomEditor::Hit RoomEditor::hitTest(const Eigen::Vector2d& point_m, double tolerance_m) const {
  if (!room_) return {};
  if (room_->goal() && (*room_->goal() - point_m).norm() <= tolerance_m) return {Part::kGoal, -1};
  if (const auto handle = resizeHandle(); handle && (*handle - point_m).norm() <= tolerance_m) {
    return {Part::kResizeHandle, selected_};
  }
  const Eigen::Vector2d start(room_->start().x_m, room_->start().y_m);
  if ((start - point_m).norm() <= tolerance_m) return {Part::kStart, -1};
  const auto& obstacles = room_->obstacles();
  for (int i = static_cast<int>(obstacles.size()) - 1; i >= 0; --i) {
    const apfm::sim::Shape& shape = *obstacles[static_cast<std::size_t>(i)];
    if (isFixed(shape)) continue;
    // Half the tolerance around the outline, so that thin boxes can be picked too.
    if (shape.distanceTo(point_m) <= 0.5 * tolerance_m) return {Part::kObstacle, i};
  }
  return {};
}

std::optional<Eigen::Vector2d> RoomEditor::resizeHandle() const {
  if (!room_ || selected_ < 0) return std::nullopt;
  const apfm::sim::Shape& shape = *room_->obstacles()[static_cast<std::size_t>(selected_)];
  if (shape.kind() == apfm::sim::ShapeKind::kCylinder) {
    const auto& c = static_cast<const apfm::sim::Cylinder&>(shape);
    return c.center() + Eigen::Vector2d(c.radiusM(), 0.0);
  }
  if (shape.kind() == apfm::sim::ShapeKind::kBox) {
    // corners() runs counter-clockwise from the box's own -x -y corner: the third is +x +y.
    return static_cast<const apfm::sim::Box&>(shape).corners()[2];
  }
  return std::nullopt;
}

bool RoomEditor::beginDrag(const Hit& hit, const Eigen::Vector2d& point_m) {
  if (!room_ || hit.part == Part::kNone) return false;
  if (hit.part == Part::kObstacle || hit.part == Part::kResizeHandle) {
    const apfm::sim::Shape& shape = *room_->obstacles().at(static_cast<std::size_t>(hit.obstacle));
    if (isFixed(shape)) return false;
    select(hit.obstacle);
  }
  drag_ = Drag{hit, point_m, *room_};
  return true;
}

apfm::sim::Room RoomEditor::dragged(const Drag& drag, const Eigen::Vector2d& point_m) const {
  apfm::sim::Room room = drag.before;
  const Eigen::Vector2d delta = point_m - drag.from_m;
  switch (drag.hit.part) {
    case Part::kObstacle: {
      const auto index = static_cast<std::size_t>(drag.hit.obstacle);
      const apfm::sim::Shape& shape = *room.obstacles()[index];
      room.replaceObstacle(index, movedTo(shape, centerOf(shape) + delta));
      break;
    }
    case Part::kResizeHandle: {
      const auto index = static_cast<std::size_t>(drag.hit.obstacle);
      room.replaceObstacle(index, resizedTo(*room.obstacles()[index], point_m));
      break;
    }
    case Part::kStart: {
      apfm::Pose2D start = room.start();
      start.x_m += delta.x();
      start.y_m += delta.y();
      room.setStart(start);
      break;
    }
    case Part::kGoal:
      room.setGoal(*drag.before.goal() + delta);
      break;
    case Part::kNone:
      break;
  }
  return room;
}

void RoomEditor::dragTo(const Eigen::Vector2d& point_m) {
  if (!drag_) return;
  room_ = dragged(*drag_, point_m);
  emit roomChanged();
}

void RoomEditor::finishDrag() {
  if (!drag_) return;
  const Drag drag = std::move(*drag_);
  drag_.reset();
  const apfm::sim::Room after = *room_;
  room_ = drag.before;
  if (apfm::sim::roomToJson(after) == apfm::sim::roomToJson(drag.before)) {
    emit roomChanged();  // a click without a move: nothing to undo
    return;
  }
  commit(drag.before, after, selected_, dragName(drag.hit.part));
}

QString RoomEditor::dragName(Part part) {
  switch (part) {
    case Part::kObstacle:
      return tr("Move obstacle");
    case Part::kResizeHandle:
      return tr("Resize obstacle");
    case Part::kStart:
      return tr("Move start");
    case Part::kGoal:
      return tr("Move goal");
    case Part::kNone:
      break;
  }
  return QString();
}

void RoomEditor::cancelDrag() {
  if (!drag_) return;
  room_ = drag_->before;
  drag_.reset();
  emit roomChanged();
}

void RoomEditor::addCylinder(const Eigen::Vector2d& point_m) {
  if (!room_) return;
  apfm::sim::Room after = *room_;
  after.addObstacle(std::make_shared<apfm::sim::Cylinder>(point_m, kNewCylinderRadiusM));
  commit(*room_, after, static_cast<int>(after.obstacles().size()) - 1, tr("Add cylinder"));
}

void RoomEditor::addBox(const Eigen::Vector2d& point_m) {
  if (!room_) return;
  apfm::sim::Room after = *room_;
  after.addObstacle(std::make_shared<apfm::sim::Box>(
      apfm::sim::Box::fromYawDeg(point_m, kNewBoxSideM, kNewBoxSideM, 0.0)));
  commit(*room_, after, static_cast<int>(after.obstacles().size()) - 1, tr("Add box"));
}

void RoomEditor::deleteSelected() {
  if (!room_ || selected_ < 0) return;
  apfm::sim::Room after = *room_;
  after.removeObstacle(static_cast<std::size_t>(selected_));
  commit(*room_, after, -1, tr("Delete obstacle"));
}

void RoomEditor::setGoal(const std::optional<Eigen::Vector2d>& point_m) {
  if (!room_ || room_->goal() == point_m) return;
  apfm::sim::Room after = *room_;
  after.setGoal(point_m);
  commit(*room_, after, selected_, point_m ? tr("Set goal") : tr("Remove goal"));
}

void RoomEditor::commit(const apfm::sim::Room& before, const apfm::sim::Room& after,
                        int selected_after, const QString& text) {
  try {
    apfm::sim::validateRoom(after, apfm::JsonPath("room"));
  } catch (const apfm::Error& error) {
    restore(before, selected_);
    emit rejected(tr("%1 refused: %2").arg(text, QString::fromUtf8(error.what())));
    return;
  }
  // push() calls redo(), which makes `after` the room.
  stack_->push(new RoomEditCommand(this, before, selected_, after, selected_after, text));
}

void RoomEditor::applyStep(const apfm::sim::Room& room, int selected) {
  restore(room, selected);
  emit roomEdited();
}

void RoomEditor::restore(const apfm::sim::Room& room, int selected) {
  drag_.reset();
  room_ = room;
  const int valid = selected < static_cast<int>(room.obstacles().size()) ? selected : -1;
  if (valid != selected_) {
    selected_ = valid;
    emit selectionChanged(selected_);
  }
  emit roomChanged();
}

}  // namespace apfm::plotter
