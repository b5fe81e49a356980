#pragma once

#include <QList>
#include <QPainterPath>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <QStringList>
#include <nlohmann/json.hpp>
#include <optional>

/// A room (formats.md "Room file", as a recording's `meta.room` holds it) in the shapes Qt
/// draws: world metres, x right, y up.
struct RoomDrawing {
  std::optional<QRectF> walls;  ///< inner face of the four walls
  QList<QPainterPath> shapes;   ///< each obstacle's footprint
  std::optional<QPointF> start;
  std::optional<QPointF> goal;
  QStringList problems;  ///< parts that could not be drawn (the rest still is)

  bool isEmpty() const { return !walls && shapes.isEmpty(); }
  QRectF bounds() const;
};

/// The room read with the simulator's own reader (apfm::sim::roomFromJson), as paths. Never
/// throws: a recording whose room does not read still replays, with the reason in `problems`.
RoomDrawing roomDrawingFromJson(const nlohmann::json& room);
