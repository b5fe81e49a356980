#pragma once

#include <QGraphicsView>
#include <QRectF>

/// A QGraphicsView of the world frame (y up): the wheel zooms about the cursor, dragging pans,
/// and a double click fits the room again.
class RoomView : public QGraphicsView {
  Q_OBJECT

 public:
  explicit RoomView(QGraphicsScene* scene, QWidget* parent = nullptr);

  /// The part of the world that "fit" shows (metres), fitted at once; the same rect again keeps
  /// the user's zoom and pan.
  void setHomeRect(const QRectF& world);
  void fitHome();
  void zoomBy(double factor);

 protected:
  void wheelEvent(QWheelEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  QRectF home_;
  bool user_zoomed_ = false;
};
