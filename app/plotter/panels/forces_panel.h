#pragma once

#include "panels/chart_panel.h"

class QAction;
class QLineSeries;
class QScatterSeries;
class QValueAxis;

/// The three fields of the current frame (the paper's Fig. 7/9/11): repulsive as circles,
/// attractive as a dashed line, total as triangles, and the safe direction marked with its value.
/// Each field can be hidden; the magnitude axis is either fixed over the whole run (still while
/// scrubbing) or fitted to the frame.
class ForcesPanel : public ChartPanel {
  Q_OBJECT

 public:
  explicit ForcesPanel(RunModel* model, QWidget* parent = nullptr);

  bool fixedAxis() const { return fixed_axis_; }
  void setFixedAxis(bool fixed);
  void setSeriesVisible(int which, bool visible);  ///< 0 repulsive, 1 attractive, 2 total

  QScatterSeries* repulsiveSeries() const { return repulsive_; }
  QLineSeries* attractiveSeries() const { return attractive_; }
  QScatterSeries* totalSeries() const { return total_; }
  QScatterSeries* safeMarkerSeries() const { return safe_point_; }
  /// A second total drawn over the recorded one (what-if: the frame re-solved with other
  /// parameters), as (angle_deg, magnitude); an empty list hides it.
  void setComparisonTotal(const QList<QPointF>& points);
  QLineSeries* comparisonSeries() const { return comparison_; }

 protected:
  void showFrame() override;
  void showRun() override;
  void restyle() override;

 private:
  void updateAxis();

  QValueAxis* angle_axis_ = nullptr;
  QValueAxis* magnitude_axis_ = nullptr;
  QScatterSeries* repulsive_ = nullptr;
  QLineSeries* attractive_ = nullptr;
  QScatterSeries* total_ = nullptr;
  QLineSeries* safe_line_ = nullptr;
  QScatterSeries* safe_point_ = nullptr;
  QLineSeries* comparison_ = nullptr;
  QAction* fixed_action_ = nullptr;
  QList<QAction*> series_actions_;
  bool fixed_axis_ = true;
};
