#pragma once

#include <QBrush>
#include <QGraphicsPathItem>
#include <QList>
#include <QPainterPath>
#include <QPen>

#include "panels/off_thread_painter.h"

namespace apfm::plotter {

/// A path item whose path is rasterized off the GUI thread when it paints on screen
/// (OffThreadPainter): for the room's per-frame drawing (the LiDAR fan, its hits, the path and
/// the headings), which a noisy or long run makes heavy. Drawn as QGraphicsPathItem draws it
/// (its pen and brush); vector figures get the path itself.
class OffThreadPathItem : public QGraphicsPathItem {
 public:
  using QGraphicsPathItem::QGraphicsPathItem;

  /// Whether edges are antialiased (the view's hint, by default). A LiDAR fan of a noisy scan
  /// is a star of hundreds of spikes: Qt's antialiasing rasterizer keeps a sorted list of the
  /// cells each row crosses, so its cost grows with the square of the spikes, while the plain
  /// scanline fill's does not; a light translucent fill shows no jagged edge.
  void setAntialiasing(bool on) { antialiasing_ = on; }

  /// Whether the path is a track (open polylines drawn with a cosmetic pen, no fill) that may be
  /// thinned on screen: points closer than half a pixel to the last one kept are left out. A
  /// bag's track is 36,000 points, a few per pixel at the usual zoom, and the raster engine's
  /// stroker pays per point for a pen wider than a pixel; vector figures get every point.
  void setThinnedOnScreen(bool on) { thinned_ = on; }

  /// Paths drawn after path(), with its pen and brush, in order: a long path kept in pieces that
  /// are shared, not copied, from one frame to the next (RoomTrack's chunks). `bounds` holds
  /// their control points. None by default.
  void setPieces(const QList<QPainterPath>& pieces, const QRectF& bounds);
  const QList<QPainterPath>& pieces() const { return pieces_; }

  /// The path's control points, widened by half a pen that scales with the scene. Qt's own
  /// strokes the whole path with the pen (QPainterPathStroker) to find it, at every setPath:
  /// for the path of a long run that was most of a frame switch.
  QRectF boundingRect() const override;
  /// The path itself: these items are drawn, never picked, so no stroke is needed.
  QPainterPath shape() const override;

  void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

 private:
  OffThreadPainter painter_;
  QList<QPainterPath> pieces_;
  QRectF pieces_bounds_;
  bool antialiasing_ = true;
  bool thinned_ = false;
  // What the last paint drew (a copy of a path shares its data: comparing it with the current
  // one is immediate while it has not been replaced).
  QPainterPath drawn_path_;
  QList<QPainterPath> drawn_pieces_;
  QPen drawn_pen_;
  QBrush drawn_brush_;
  bool drawn_antialiasing_ = true;
};

}  // namespace apfm::plotter
