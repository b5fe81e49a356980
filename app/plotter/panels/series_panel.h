#pragma once

#include <QElapsedTimer>
#include <QList>
#include <array>
#include <vector>

#include "panels/chart_panel.h"
#include "run_facts.h"

class QAction;
class QLineSeries;
class QTimer;

namespace apfm::plotter {

/// A run over time: per frame the safe direction, the nearest range, the number of obstacles,
/// the peak repulsive value, the clearance (when the run has a room) and how fast the safe
/// direction turns, each a small chart over the frames that can be shown or hidden. Every run
/// of a comparison is a line in its colour (its frame matched to each frame of the main run);
/// a cursor marks the current frame, and a click or drag on a chart moves the timeline there
/// (the right button pans, the wheel zooms, as on every chart).
///
/// Hidden behind another tab of a shown window, the panel holds its lines back and refills them
/// when it is shown or drawn (renderImage); a panel never shown (an export's, a test's) keeps
/// them current at once. While frames are appended (a robot followed), a shown panel adds the new
/// points to its lines rather than rebuilding them, and moves its axes at most once a display
/// frame.
class SeriesPanel : public ChartPanel {
  Q_OBJECT

 public:
  /// Debug: the main run's method values (an exec planner's "debug"), one line a name.
  enum Metric {
    SafeAngle,
    MinRange,
    Obstacles,
    RepulsivePeak,
    Clearance,
    SafeRate,
    Debug,
    kMetrics
  };

  explicit SeriesPanel(RunModel* model, QWidget* parent = nullptr);

  void setMetricVisible(int metric, bool visible);
  bool isMetricVisible(int metric) const;
  QChartView* metricView(int metric) const;
  /// The line of run `run` (0 the main run) in chart `metric`; null past the runs.
  QLineSeries* runSeries(int metric, int run) const;
  QLineSeries* cursorSeries(int metric) const;
  /// The main run's facts, as series.csv writes them.
  const RunFacts& facts() const { return factsOf(0); }
  /// Tall enough for every chart shown at its least height (a figure never scrolls).
  QSize figureSize(const QSize& asked) const override;
  /// Whether the x axis is time in seconds (every run has times: recordings with times, bags,
  /// live runs) rather than frames.
  bool xInSeconds() const { return x_in_seconds_; }
  /// Where frame `index` of the main run sits on the x axis: its time (seconds) or the index.
  double xOfFrame(int index) const;
  /// The main run's frame nearest `x` (x axis units), clamped to the run.
  int frameAt(double x) const;
  /// Above 0: the charts show only the frames of the run's last `seconds` (by their times; a run
  /// without times is shown whole), as for a robot's newest minutes while following it; 0, the
  /// default, the whole run.
  void setRecentSpanS(double seconds);
  double recentSpanS() const { return recent_span_s_; }
  /// The first frame the charts show: 0, or the first of the recent span.
  int firstShownFrame() const;
  /// Whether the lines lag the model (held back while hidden, or waiting for the display frame).
  bool linesStale() const { return lines_stale_; }
  /// Brings the lines and axes up to the model now (also before the panel is drawn).
  void updateLines();

 protected:
  void showFrame() override;
  void showRun() override;
  void showAppended() override;
  void showComparison() override;
  void restyle() override;
  void showEvent(QShowEvent* event) override;
  void catchUp() override { updateLines(); }
  void cameOnScreen() override;

 private:
  struct MetricChart {
    QChartView* view = nullptr;
    QValueAxis* x_axis = nullptr;
    QValueAxis* y_axis = nullptr;
    QLineSeries* cursor = nullptr;
    QList<QLineSeries*> runs;
    QAction* toggle = nullptr;
    bool has_values = true;  ///< some run has a value of the metric
    bool raw = false;        ///< the main run's line holds every point (no envelope)
    bool stale = false;      ///< hidden by its toggle: not updated as frames came
  };

  /// Run `run`'s facts (0 the main run, the model's).
  const RunFacts& factsOf(std::size_t run) const;
  /// The lines of every chart from facts_ and their axes.
  void fillLines();
  /// Off screen in a shown window (hidden, or a tab behind another): the lines wait until the
  /// panel comes on screen.
  bool heldBack() const;
  /// The lines rebuilt, now or (held back) when shown.
  void refill();
  /// The frames appended since the lines were filled, added to them; false where only a refill
  /// gives the same lines (compared runs, a zoom, an envelope, a frame changed since).
  bool appendLines();
  /// Chart `metric`'s y axis over [low, high] (the values shown) and its x axis over the run.
  void setChartAxes(int metric, double low, double high);
  /// Each chart's cursor at the current frame (showFrame, unless held back).
  void placeCursors();
  /// Whether some run has values of `metric`: its toggle enabled and its chart shown, or not.
  void noteValues(int metric, bool has_values);
  /// The lines of chart `metric` and its axes.
  void fillChart(int metric);
  /// `count` lines in chart `c` (drawn off the GUI thread), the last ones added or removed.
  void setLineCount(MetricChart& c, qsizetype count);
  /// The Debug chart: a line per debug name of the main run (shown when the run has any).
  void fillDebugChart();
  void fitAxes() override;
  /// The legends: the runs' names in a comparison, none for one run.
  void showLegends();
  /// Names the frame axis under the lowest chart shown only.
  void updateFrameTitles();
  /// Chooses seconds or frames for the x axis from the runs shown.
  void chooseXUnit();
  /// The x range the charts show when not zoomed (x axis units): the whole run. The one place
  /// that decides it, so a live view of the last minutes is one change here.
  std::pair<double, double> xRange() const;

  std::array<MetricChart, kMetrics> charts_;
  int chart_height_ = 85;       ///< a chart's least height (pixels): its title and values
  int frame_axis_height_ = 30;  ///< what the lowest chart adds: the frame axis
  int legend_height_ = 0;       ///< what a comparison's legend rows add to each chart
  bool x_in_seconds_ = false;   ///< see xInSeconds()
  double recent_span_s_ = 0.0;
  bool lines_stale_ = false;  ///< see linesStale()
  bool full_refill_ = false;  ///< the next update rebuilds every line
  int filled_first_ = 0;      ///< the lines hold frames [filled_first_, filled_count_)
  int filled_count_ = 0;
  QTimer* update_timer_ = nullptr;  ///< coalesces appended batches into one update a frame
  QElapsedTimer since_update_;
};

}  // namespace apfm::plotter
