#pragma once

#include <QObject>
#include <QPoint>
#include <QPointF>
#include <QPointer>
#include <QString>
#include <optional>

class QChartView;
class QLabel;
class QValueAxis;
class QWidget;

namespace apfm::plotter {

/// What the mouse does on one chart view: the values of every shown series at the x under the
/// mouse in a small label, the wheel zooms (both axes; Shift the x axis only, Ctrl the y axis
/// only) about the mouse, a drag pans, a double click fits again. A chart that takes clicks for
/// itself (the Series panel moves the timeline) sets clickMoves: a left click or drag then reports
/// its x and the right button pans.
class ChartInteraction : public QObject {
  Q_OBJECT

 public:
  explicit ChartInteraction(QChartView* view);

  QChartView* view() const { return view_; }
  /// Whether the user zoomed or panned since the last fit; the panel leaves its axes alone then.
  bool isZoomed() const { return zoomed_; }
  /// The read-out shown now (empty when the mouse is not over the plot area).
  QString hoverText() const;
  void setClickMoves(bool on) { click_moves_ = on; }
  /// Back to the ranges before the first zoom; emits fitted.
  void fit();

 signals:
  /// A double click (or fit()) restored the axes; the panel fits its own axes again.
  void fitted();
  /// With clickMoves: the x value (in the chart's x axis units) clicked or dragged to.
  void clickedAt(double x);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void showReadOut(const QPoint& pos);
  void zoomAt(const QPoint& pos, double factor, bool x_axis, bool y_axis);
  void rememberHome();
  QValueAxis* axis(Qt::Orientation orientation) const;

  QChartView* view_;
  // The viewport as it was when the filter went on: the view deletes its viewport (and the label
  // in it) before this object, and the viewport's destructor still sends events through the
  // filter, so neither the view's accessors nor a plain label pointer may be used then.
  QWidget* viewport_;
  QPointer<QLabel> label_;
  bool zoomed_ = false;
  bool click_moves_ = false;
  std::optional<QPoint> pan_from_;
  bool moving_cursor_ = false;
  double home_x_min_ = 0.0, home_x_max_ = 0.0, home_y_min_ = 0.0, home_y_max_ = 0.0;
};

}  // namespace apfm::plotter
