#pragma once

#include "panels/chart_panel.h"

class QAction;
class QAreaSeries;
class QCategoryAxis;
class QChart;
class QLineSeries;
class QScatterSeries;
class QValueAxis;

namespace apfm::plotter {

/// The LiDAR scan of the current frame (the paper's Fig. 6/8/10): range against angle as one
/// line, the obstacle threshold as a dashed line, every obstacle's beams shaded by one area (one
/// path however many obstacles) and their readings marked.
/// A polar view shows the same scan around the robot (ahead up, left to the left). Compared runs
/// whose scans differ from the main run's (another recording) overlay their scan in their
/// colour; re-solves of the same scans add nothing here.
class ScanPanel : public ChartPanel {
  Q_OBJECT

 public:
  explicit ScanPanel(RunModel* model, QWidget* parent = nullptr);

  bool isPolar() const;
  void setPolar(bool polar);

  // For tests and the exporter: the series as drawn.
  QLineSeries* rangeSeries() const { return range_; }
  QValueAxis* rangeAxis() const { return range_axis_; }
  /// The overlaid scan of compared run `position` (null when it shares the main run's scans).
  QLineSeries* comparedScanSeries(int position) const;
  QLineSeries* thresholdSeries() const { return threshold_; }
  QScatterSeries* obstaclePointSeries() const { return obstacle_points_; }

 protected:
  void showFrame() override;
  void showRun() override;
  void showAppended() override;
  void showComparison() override;
  void restyle() override;

 private:
  void buildCartesian();
  void buildPolar();
  void showCartesian();
  void showPolar();
  double rangeAxisMax() const;
  /// Fits the range axis to rangeAxisMax() when that changed (and the user has not zoomed).
  /// Names the threshold line after the value drawn now.
  void nameThreshold();
  /// Compared scan `i`'s name and pen: dashed and named "same scan as" the main run's when its
  /// matched scan is the current one's, which it would otherwise hide.
  void styleComparedScan(qsizetype i, bool identical);
  void updateRangeAxis();

  QAction* polar_action_ = nullptr;
  double fitted_top_m_ = -1.0;
  int cartesian_position_ = 0;
  int polar_position_ = 0;

  QValueAxis* angle_axis_ = nullptr;
  QValueAxis* range_axis_ = nullptr;
  QChart* cartesian_chart_ = nullptr;
  QLineSeries* range_ = nullptr;
  QLineSeries* threshold_ = nullptr;
  QLineSeries* shade_upper_ = nullptr;
  QLineSeries* shade_lower_ = nullptr;
  QAreaSeries* shade_ = nullptr;
  QScatterSeries* obstacle_points_ = nullptr;

  QChart* polar_chart_ = nullptr;
  QCategoryAxis* polar_angle_axis_ = nullptr;
  QValueAxis* polar_range_axis_ = nullptr;
  QLineSeries* polar_range_ = nullptr;
  QLineSeries* polar_threshold_ = nullptr;
  QScatterSeries* polar_points_ = nullptr;
  /// Per compared run (RunModel::comparisons order): its cartesian scan, null when by index.
  QList<QLineSeries*> others_;
  QList<bool> identical_;  ///< parallel to others_: the scan shown is the main run's
};

}  // namespace apfm::plotter
