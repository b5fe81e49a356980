#pragma once

#include <QList>
#include <QPainterPath>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <nlohmann/json.hpp>
#include <optional>

#include "apfm/sim/room.h"

namespace apfm::plotter {

/// A room (formats.md "Room file", as a recording's `meta.room` holds it) in the shapes Qt
/// draws: world metres, x right, y up.
struct RoomDrawing {
  std::optional<QRectF> walls;  ///< inner face of the four walls
  QList<QPainterPath> shapes;   ///< each obstacle's footprint
  std::optional<QPointF> start;
  std::optional<QPointF> goal;

  bool isEmpty() const { return !walls && shapes.isEmpty(); }
  QRectF bounds() const;
};

/// One shape's footprint: an exact circle for a cylinder, the polygon of the others (a segment
/// open).
QPainterPath shapePath(const apfm::sim::Shape& shape);
/// The room as it is at its instant (call it on room.at(t) for a later one).
RoomDrawing roomDrawingOf(const apfm::sim::Room& room);

/// A recording's `meta.room` read with the simulator's own reader (apfm::sim::roomFromJson).
/// Never throws: a recording whose room does not read still replays; nothing is returned then
/// and the reason goes to `problem` (left alone for a missing room).
std::optional<apfm::sim::Room> recordedRoom(const nlohmann::json& room, QString* problem);

}  // namespace apfm::plotter
