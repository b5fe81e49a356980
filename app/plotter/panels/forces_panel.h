#pragma once

#include <optional>

#include "panels/chart_panel.h"

class QAbstractSeries;
class QAction;
class QLineSeries;
class QScatterSeries;
class QValueAxis;

namespace apfm::plotter {

/// The three fields of the current frame (the paper's Fig. 7/9/11), each one line (one path in a
/// vector figure) in the figure style's colour and dash, with a marker every Nth point when the
/// style asks (circles, diamonds, triangles), and the safe direction marked with its value.
/// Each field can be hidden; the magnitude axis is either fixed over the whole run (still while
/// scrubbing) or fitted to the frame. Every compared run (and the what-if's re-solve) overlays
/// its three fields as lines in its colour, with its own safe-direction marker: then the colour
/// tells the run and the dash the field (total solid, repulsive dashed, attractive dotted unless
/// the style says otherwise), the main run's lines too, and the legend names each run's lines
/// ("total, gaussian"). This one mechanism draws the
/// window's comparison, `--export` of several FILEs and the comparison report's figures.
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
  /// The series of compared run `position` (RunModel::comparisons order), null past the end.
  QLineSeries* comparedTotalSeries(int position) const;
  QScatterSeries* comparedSafeMarker(int position) const;
  /// Field `which` (0 repulsive, 1 attractive, 2 total) of compared run `position`, or null.
  QLineSeries* comparedFieldSeries(int position, int which) const;

 protected:
  void showFrame() override;
  void showRun() override;
  void showComparison() override;
  void restyle() override;

 private:
  /// What one compared run adds to the chart.
  struct Overlay {
    QLineSeries* total = nullptr;
    QLineSeries* repulsive = nullptr;
    QLineSeries* attractive = nullptr;
    QLineSeries* safe_line = nullptr;
    QScatterSeries* safe_point = nullptr;
  };

  void updateAxis();
  /// The safe-direction diamonds, twice the style's marker size.
  int safeMarkerSize() const;
  void addSeries(QAbstractSeries* series);
  void styleOverlay(const Overlay& overlay, const QColor& colour);
  void styleMainRun();
  QPen runPen(const FigureStyle::Line& line, const QColor& colour) const;
  /// Field `which`'s pen in a comparison: the style's width, the run's colour and a dash that
  /// differs from the other two fields' (the style's where it already does).
  QPen fieldPen(int which, const QColor& colour) const;
  /// The dotted line from the total's value at `safe_deg` up to the labelled marker at `height`.
  void placeSafeMarker(QLineSeries* line, QScatterSeries* point, const QList<QPointF>& total,
                       std::optional<double> safe_deg, double height, const QString& label);

  QValueAxis* angle_axis_ = nullptr;
  QValueAxis* magnitude_axis_ = nullptr;
  QLineSeries* repulsive_ = nullptr;
  QLineSeries* attractive_ = nullptr;
  QLineSeries* total_ = nullptr;
  QScatterSeries* marks_[3] = {nullptr, nullptr, nullptr};
  QLineSeries* safe_line_ = nullptr;
  QScatterSeries* safe_point_ = nullptr;
  QList<Overlay> overlays_;
  QAction* fixed_action_ = nullptr;
  QList<QAction*> series_actions_;
  bool fixed_axis_ = true;
};

}  // namespace apfm::plotter
