#pragma once

#include <QHash>
#include <QList>

#include "panels/marker_images.h"
#include "panels/panel.h"

class QAbstractAxis;
class QAbstractSeries;
class QChart;
class QChartView;
class QScatterSeries;
class QStackedWidget;
class QValueAxis;

namespace apfm::plotter {

class ChartInteraction;
class ChartLegend;
class MarkerPathItem;
class OffThreadSeriesItem;

/// The base of the Qt Charts panels: one or more charts (e.g. cartesian and polar) in a stack,
/// styled from the theme in one place, with the settings that keep a frame switch cheap (no
/// animation, series updated with QXYSeries::replace, light markers). Every cartesian chart reads
/// values off under the mouse and zooms and pans (ChartInteraction).
class ChartPanel : public Panel {
  Q_OBJECT

 public:
  ChartPanel(RunModel* model, const QString& title, QWidget* parent = nullptr);

  /// The chart on display (what an export of this panel draws).
  QChart* currentChart() const;
  QChartView* currentView() const;
  /// The mouse handling of the chart on display (null for a polar chart).
  ChartInteraction* currentInteraction() const;
  /// Whether the user zoomed or panned the chart on display.
  bool isZoomed() const;
  /// The mouse handling of `view` (one of this panel's), or null.
  ChartInteraction* interactionOf(QChartView* view) const;
  /// The legend of `chart` (one of this panel's), drawn in the style's place (Qt's own legend
  /// stays hidden: it lists none of the series drawn off the GUI thread).
  ChartLegend* legendOf(QChart* chart) const;

  /// Markers as paths and the legend's samples as lines (no light-marker images) while on.
  void setVectorOutput(bool on) override;

 protected:
  /// Takes ownership of `chart` and returns its position in the stack.
  int addChart(QChart* chart);
  /// Adds a page holding several chart views (made with makeChartView); returns its position.
  int addPage(QWidget* page);
  /// A chart view that is not a page of the stack (e.g. one of several shown at once): styled and
  /// given mouse handling like the others; the caller puts it in a layout.
  QChartView* makeChartView(QChart* chart, QWidget* parent);
  /// After a double click restored the axes: fits the panel's own axes again (showRun, then
  /// showFrame, by default).
  virtual void fitAxes();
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
  /// Sets [low, high] widened to round values, ticked at about `count` round steps (a short
  /// chart's axis takes fewer than the default).
  static void setNiceSpan(QValueAxis* axis, double low, double high, double count);
  /// Sets exactly [low, high], ticked at the round values setNiceSpan would tick it at: one
  /// change of range (each lays the axis's labels out again), not setNiceSpan's then this one.
  static void setExactSpan(QValueAxis* axis, double low, double high, double count);
  /// The style's range where it fixes one, the ends it leaves open as setNiceRange would
  /// ([0, top rounded up]).
  static void setStyledRange(QValueAxis* axis, const FigureStyle::Range& range, double top);
  /// Draws the points of `series` (a scatter series of one of this panel's charts) as `shape`
  /// markers `size_px` across: on screen Qt Charts' light markers (one image, cheap to replace at
  /// every frame), in a vector figure one path per series (MarkerPathItem).
  void setMarkers(QScatterSeries* series, MarkerShape shape, const QColor& fill,
                  const QColor& outline, int size_px, bool filled = true);
  /// Draws `series` (a line or area series, not added to any chart) on `chart` (one of this
  /// panel's) against its value axes `x_axis` and `y_axis`, in Qt Charts' place
  /// (OffThreadSeriesItem): for series that a noisy or dense scan makes heavy. The series stays
  /// out of the chart (its chart() is null) and is listed in the chart's legend and read-out;
  /// series added later are drawn above earlier ones.
  void drawOffThread(QChart* chart, QAbstractSeries* series, QValueAxis* x_axis,
                     QValueAxis* y_axis);
  /// Stops drawing `series` (given to drawOffThread with `chart`) and deletes it.
  void dropOffThread(QChart* chart, QAbstractSeries* series);
  /// Forgets the markers of `series` before it is removed from its chart and deleted.
  void dropMarkers(QScatterSeries* series);
  /// The legends' rows again after series were added, renamed, shown or hidden.
  void updateLegends();

 private:
  void styleAxis(QAbstractAxis* axis) const;
  /// [min, max] ticked at round values: `interval` when given (> 0), else about `count` of them.
  static void setTicks(QValueAxis* axis, double min, double max, double count = 5.0,
                       double interval = 0.0);

  QStackedWidget* stack_;
  QList<QChartView*> views_;
  QList<ChartInteraction*> interactions_;  ///< parallel to views_; null for polar charts
  QList<ChartLegend*> legends_;            ///< parallel to views_
  QHash<QChart*, MarkerPathItem*> marker_paths_;
  QHash<QChart*, OffThreadSeriesItem*> off_thread_items_;
  /// Each marker series' light marker, put back when a vector figure is done.
  QHash<QScatterSeries*, QImage> light_markers_;
  bool vector_output_ = false;
};

}  // namespace apfm::plotter
