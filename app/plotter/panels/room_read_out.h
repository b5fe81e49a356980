#pragma once

#include <QObject>
#include <QPointer>
#include <QString>

class QLabel;
class QWidget;

namespace apfm::plotter {

class RoomView;

/// The room view's hover read-out, as the charts have (ChartInteraction): the world position
/// under the mouse in metres ("x: 1.23 m", "y: -0.4 m") in a small label beside it, inside the
/// plot only.
class RoomReadOut : public QObject {
  Q_OBJECT

 public:
  /// Attaches to `view`, which owns it.
  explicit RoomReadOut(RoomView* view);

  /// The read-out shown now (empty when the mouse is not over the plot).
  QString hoverText() const;

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void show(const QPoint& pos);

  RoomView* view_;
  QWidget* viewport_;  // as ChartInteraction: the view deletes its viewport first
  QPointer<QLabel> label_;
};

}  // namespace apfm::plotter
