#pragma once

#include <QColor>
#include <QFont>
#include <QGraphicsView>
#include <QRectF>

namespace apfm::plotter {

/// A QGraphicsView of the world frame (y up): the wheel zooms about the cursor, dragging pans,
/// and a double click fits the room again. With axes on, the world is drawn to scale inside a
/// frame with ticks and labels in metres along its left and bottom edges and a grid at the ticks.
class RoomView : public QGraphicsView {
  Q_OBJECT

 public:
  explicit RoomView(QGraphicsScene* scene, QWidget* parent = nullptr);

  /// How the axes look; `visible` false draws the bare world over the whole view.
  struct Axes {
    bool visible = true;
    bool grid = true;
    QFont font;
    QColor text;
    QColor frame;
    QColor grid_color;
    QColor background;
    double grid_width_px = 0.7;
  };
  void setAxes(const Axes& axes);
  /// The part of the viewport the world is drawn in (inside the axes' frame), viewport pixels.
  QRectF plotRect() const;

  /// The part of the world that "fit" shows (metres), fitted at once; the same rect again keeps
  /// the user's zoom and pan.
  void setHomeRect(const QRectF& world);
  void fitHome();
  /// The user's Fit: forgets their zoom and pan and fits the home rect again.
  void fit();
  void zoomBy(double factor);
  /// While the playing robot is followed (the user has not panned since the last fit): centres
  /// the view on `world` (metres) when it has left the part of the world shown.
  void keepInView(const QPointF& world);
  /// The part of the world inside plotRect() (metres).
  QRectF shownWorld() const;

 protected:
  void wheelEvent(QWheelEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void drawBackground(QPainter* painter, const QRectF& rect) override;
  void drawForeground(QPainter* painter, const QRectF& rect) override;

 private:
  /// Tick positions (metres) along x (horizontal) or y inside plotRect().
  QList<double> ticks(bool horizontal) const;

  Axes axes_;
  QRectF home_;
  bool user_zoomed_ = false;
  bool user_panned_ = false;
};

}  // namespace apfm::plotter
