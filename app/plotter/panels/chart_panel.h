#pragma once

#include <QList>

#include "panels/panel.h"

class QAbstractAxis;
class QChart;
class QChartView;
class QStackedWidget;
class QValueAxis;

/// The base of the Qt Charts panels: one or more charts (e.g. cartesian and polar) in a stack,
/// styled from the theme in one place, with the settings that keep a frame switch cheap (no
/// animation, series updated with QXYSeries::replace, light markers).
class ChartPanel : public Panel {
  Q_OBJECT

 public:
  ChartPanel(RunModel* model, const QString& title, QWidget* parent = nullptr);

  /// The chart on display (what an export of this panel draws).
  QChart* currentChart() const;
  QChartView* currentView() const;

 protected:
  /// Takes ownership of `chart` and returns its position in the stack.
  int addChart(QChart* chart);
  void setCurrentChart(int position);
  int currentChartPosition() const;
  /// Background, title, legend, axes and grid of every chart from the theme; subclasses call it
  /// from restyle() and then colour their series.
  void styleCharts();
  /// An angle axis over [-180, 180] degrees, ticks every 30 degrees.
  static QValueAxis* makeAngleAxis(const QString& title);
  /// Sets [0, top rounded up] with ticks at round values; does nothing when already so.
  static void setNiceRange(QValueAxis* axis, double top);

 private:
  void styleAxis(QAbstractAxis* axis) const;

  QStackedWidget* stack_;
  QList<QChartView*> views_;
};
