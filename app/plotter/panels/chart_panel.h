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
  /// Background, title, legend, axes and grid of every chart from the theme and the figure
  /// style (fonts, grid, legend place); subclasses call it from restyle() and then colour their
  /// series.
  void styleCharts();
  /// Sets a chart's title, or none when the style draws no titles (only when it changes: even
  /// the same title lays the whole chart out again).
  void setChartTitle(QChart* chart, const QString& title) const;
  /// An angle axis over [-180, 180] degrees, ticks every 60 degrees (30 crowd a narrow figure).
  static QValueAxis* makeAngleAxis(const QString& title);
  /// An angle axis over the style's range (auto: [-180, 180]), ticks every 60 degrees or at
  /// round values for narrower ranges.
  static void setAngleRange(QValueAxis* axis, const FigureStyle::Range& range);
  /// Sets [0, top rounded up] with ticks at round values; does nothing when already so.
  static void setNiceRange(QValueAxis* axis, double top);
  /// The style's range where it fixes one, the ends it leaves open as setNiceRange would
  /// ([0, top rounded up]).
  static void setStyledRange(QValueAxis* axis, const FigureStyle::Range& range, double top);
  /// A light marker's image of `size_pt` for this panel's screen.
  QImage markerFor(int shape, const QColor& color, double size_pt) const;

 private:
  void styleAxis(QAbstractAxis* axis) const;
  static void setTicks(QValueAxis* axis, double min, double max);

  QStackedWidget* stack_;
  QList<QChartView*> views_;
};
