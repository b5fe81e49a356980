#pragma once

#include "panels/chart_panel.h"

class QAction;
class QLineSeries;
class QScatterSeries;
class QValueAxis;

/// The three fields of the current frame (the paper's Fig. 7/9/11), each one line (one path in a
/// vector figure) in the figure style's colour and dash, with a marker every Nth point when the
/// style asks (circles, diamonds, triangles), and the safe direction marked with its value.
/// Each field can be hidden; the magnitude axis is either fixed over the whole run (still while
/// scrubbing) or fitted to the frame.
class ForcesPanel : public ChartPanel {
  Q_OBJECT

 public:
  explicit ForcesPanel(RunModel* model, QWidget* parent = nullptr);

  bool fixedAxis() const { return fixed_axis_; }
  void setFixedAxis(bool fixed);
  void setSeriesVisible(int which, bool visible);  ///< 0 repulsive, 1 attractive, 2 total

  QLineSeries* repulsiveSeries() const { return repulsive_; }
  QLineSeries* attractiveSeries() const { return attractive_; }
  QLineSeries* totalSeries() const { return total_; }
  /// The markers of field `which` (0 repulsive, 1 attractive, 2 total): every Nth point.
  QScatterSeries* markerSeries(int which) const { return marks_[which]; }
  QScatterSeries* safeMarkerSeries() const { return safe_point_; }
  /// A second total drawn over the recorded one (what-if: the frame re-solved with other
  /// parameters), as (angle_deg, magnitude); an empty list hides it.
  void setComparisonTotal(const QList<QPointF>& points);
  QLineSeries* comparisonSeries() const { return comparison_; }
  /// Totals of other runs at this frame drawn over this one (a comparison figure), each
  /// (name, (angle_deg, magnitude) points), in the palette's order of colours and dashes; the
  /// run's own repulsive and attractive fields are hidden meanwhile and its total is named
  /// `own_name`. An empty list draws the panel as usual again.
  void setOverlayTotals(const QString& own_name,
                        const QList<QPair<QString, QList<QPointF>>>& totals);

 protected:
  void showFrame() override;
  void showRun() override;
  void restyle() override;

 private:
  void updateAxis();

  QValueAxis* angle_axis_ = nullptr;
  QValueAxis* magnitude_axis_ = nullptr;
  QLineSeries* repulsive_ = nullptr;
  QLineSeries* attractive_ = nullptr;
  QLineSeries* total_ = nullptr;
  QScatterSeries* marks_[3] = {nullptr, nullptr, nullptr};
  QLineSeries* safe_line_ = nullptr;
  QScatterSeries* safe_point_ = nullptr;
  QLineSeries* comparison_ = nullptr;
  QList<QLineSeries*> overlays_;
  QAction* fixed_action_ = nullptr;
  QList<QAction*> series_actions_;
  bool fixed_axis_ = true;
};
