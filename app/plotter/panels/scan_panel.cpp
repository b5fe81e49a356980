#include "panels/scan_panel.h"

#include <QAction>
#include <QAreaSeries>
#include <QCategoryAxis>
#include <QChart>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPolarChart>
#include <QScatterSeries>
#include <QToolBar>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

#include "panels/marker_images.h"
#include "run_model.h"

namespace apfm::plotter {

namespace {

/// Where an angle of the robot frame sits on a polar chart, whose angles run clockwise from the
/// top: ahead stays up and positive (left) angles go to the left.
double polarPosition(double angle_deg) {
  const double p = std::fmod(360.0 - angle_deg, 360.0);
  return p < 0.0 ? p + 360.0 : p;
}

/// Readings as drawn: "no return" (NaN, inf, <= 0) is drawn at the range, as the method counts it.
double drawnRange(double range_m, double range_max_m) {
  return (std::isfinite(range_m) && range_m > 0.0) ? range_m : range_max_m;
}

/// A scan as a chart draws it: every beam at `position(angle_deg)`, and the beams closer than
/// the threshold, which the obstacle points mark. With `gaps` a beam with no return is a break
/// in the line rather than a reading at the range: a flat line at 3.5 m reads as a wall there.
struct DrawnScan {
  QList<QPointF> ranges;
  QList<QPointF> blocked;
};

template <typename Position>
DrawnScan drawnScan(const QList<QPointF>& ranges_m, double range_max_m, double threshold_m,
                    Position position, bool gaps = false) {
  DrawnScan out;
  out.ranges.reserve(ranges_m.size());
  for (const QPointF& beam : ranges_m) {
    const bool returned = std::isfinite(beam.y()) && beam.y() > 0.0;
    const QPointF p(position(beam.x()),
                    gaps && !returned ? NAN : drawnRange(beam.y(), range_max_m));
    out.ranges.append(p);
    if (p.y() < threshold_m) out.blocked.append(p);
  }
  return out;
}

/// Whether two scans read the same (a beam with no return equals one with none).
bool sameScan(const QList<QPointF>& a, const QList<QPointF>& b) {
  if (a.size() != b.size() || a.isEmpty()) return false;
  for (qsizetype i = 0; i < a.size(); ++i) {
    const bool a_none = !std::isfinite(a[i].y());
    if (a[i].x() != b[i].x() || a_none != !std::isfinite(b[i].y()) ||
        (!a_none && a[i].y() != b[i].y())) {
      return false;
    }
  }
  return true;
}

}  // namespace

ScanPanel::ScanPanel(RunModel* model, QWidget* parent)
    : ChartPanel(model, tr("LiDAR scan"), parent) {
  buildCartesian();
  buildPolar();
  polar_action_ = toolBar()->addAction(tr("Polar view"));
  polar_action_->setCheckable(true);
  polar_action_->setToolTip(
      tr("Show the scan around the robot (ahead is up) instead of range "
         "against angle"));
  connect(polar_action_, &QAction::toggled, this, &ScanPanel::setPolar);
  restyle();
}

void ScanPanel::buildCartesian() {
  auto* chart = new QChart;
  chart->setTitle(tr("LiDAR scan"));
  angle_axis_ = makeAngleAxis(tr("angle (deg)"));
  range_axis_ = new QValueAxis;
  range_axis_->setTitleText(tr("range (m)"));
  range_axis_->setLabelFormat(QStringLiteral("%.1f"));
  chart->addAxis(angle_axis_, Qt::AlignBottom);
  chart->addAxis(range_axis_, Qt::AlignLeft);

  // An area series does not own its bounding lines: the panel does.
  shade_upper_ = new QLineSeries(this);
  shade_lower_ = new QLineSeries(this);
  shade_ = new QAreaSeries(shade_upper_, shade_lower_);
  shade_->setName(tr("obstacles"));
  range_ = new QLineSeries;
  range_->setName(tr("scan"));
  threshold_ = new QLineSeries;
  obstacle_points_ = new QScatterSeries;
  obstacle_points_->setName(tr("obstacle beams"));
  obstacle_points_->setMarkerSize(6.0);
  for (QAbstractSeries* series : {static_cast<QAbstractSeries*>(threshold_),
                                  static_cast<QAbstractSeries*>(obstacle_points_)}) {
    chart->addSeries(series);
    series->attachAxis(angle_axis_);
    series->attachAxis(range_axis_);
  }
  cartesian_position_ = addChart(chart);
  // A noisy scan is hundreds of full-height spikes over wide obstacle spans: drawn off the GUI
  // thread. The threshold and the obstacle points stay Qt's, above them.
  cartesian_chart_ = chart;
  drawOffThread(chart, shade_, angle_axis_, range_axis_);
  drawOffThread(chart, range_, angle_axis_, range_axis_);
}

void ScanPanel::buildPolar() {
  auto* chart = new QPolarChart;
  polar_chart_ = chart;
  polar_angle_axis_ = new QCategoryAxis;
  polar_angle_axis_->setRange(0.0, 360.0);
  polar_angle_axis_->setLabelsPosition(QCategoryAxis::AxisLabelsPositionOnValue);
  for (int p = 30; p <= 360; p += 30) {
    const int robot_deg = p == 360 ? 0 : (p <= 180 ? -p : 360 - p);
    polar_angle_axis_->append(QStringLiteral("%1°").arg(robot_deg), p);
  }
  polar_range_axis_ = new QValueAxis;
  polar_range_axis_->setLabelFormat(QStringLiteral("%.1f m"));
  chart->addAxis(polar_angle_axis_, QPolarChart::PolarOrientationAngular);
  chart->addAxis(polar_range_axis_, QPolarChart::PolarOrientationRadial);

  polar_range_ = new QLineSeries;
  polar_range_->setName(tr("scan"));
  polar_threshold_ = new QLineSeries;
  polar_points_ = new QScatterSeries;
  polar_points_->setName(tr("obstacle beams"));
  polar_points_->setMarkerSize(6.0);
  for (QAbstractSeries* series : {static_cast<QAbstractSeries*>(polar_range_),
                                  static_cast<QAbstractSeries*>(polar_threshold_),
                                  static_cast<QAbstractSeries*>(polar_points_)}) {
    chart->addSeries(series);
    series->attachAxis(polar_angle_axis_);
    series->attachAxis(polar_range_axis_);
  }
  polar_position_ = addChart(chart);
}

bool ScanPanel::isPolar() const { return currentChartPosition() == polar_position_; }

void ScanPanel::setPolar(bool polar) {
  if (polar_action_->isChecked() != polar) polar_action_->setChecked(polar);
  setCurrentChart(polar ? polar_position_ : cartesian_position_);
  showFrame();
}

double ScanPanel::rangeAxisMax() const {
  // The sensor's range, not the readings seen so far: a live run's first frames (or an empty
  // room) would otherwise fit the axis to a few centimetres and keep it there.
  return std::max({model()->rangeMaxM(), model()->thresholdM() * 1.2, 0.5});
}

void ScanPanel::updateRangeAxis() {
  if (isZoomed()) return;
  const double top = rangeAxisMax();
  if (top == fitted_top_m_) return;
  fitted_top_m_ = top;
  setStyledRange(range_axis_, figureStyle().scan_range, top);
  polar_range_axis_->setRange(0.0, range_axis_->max());
}

void ScanPanel::showAppended() { updateRangeAxis(); }

QLineSeries* ScanPanel::comparedScanSeries(int position) const { return others_.value(position); }

void ScanPanel::showComparison() {
  QChart* chart = cartesian_chart_;
  const auto& compared = model()->comparisons();
  bool same = others_.size() == static_cast<qsizetype>(compared.size());
  for (qsizetype i = 0; same && i < others_.size(); ++i) {
    same = (others_[i] == nullptr) == compared[static_cast<std::size_t>(i)].by_index;
  }
  if (same) {
    // The same runs (a what-if frame re-solved, a rename): only names and colours.
    for (qsizetype i = 0; i < others_.size(); ++i) styleComparedScan(i, identical_.value(i));
    updateLegends();
    return;
  }
  for (QLineSeries* series : others_) {
    if (!series) continue;
    chart->removeSeries(series);
    delete series;
  }
  others_.clear();
  identical_.clear();
  for (const ComparedRun& run : model()->comparisons()) {
    identical_.append(false);
    if (run.by_index) {
      others_.append(nullptr);
      continue;
    }
    auto* series = new QLineSeries;
    chart->addSeries(series);
    series->attachAxis(angle_axis_);
    series->attachAxis(range_axis_);
    others_.append(series);
    styleComparedScan(others_.size() - 1, false);
  }
  updateLegends();
}

void ScanPanel::styleComparedScan(qsizetype i, bool identical) {
  QLineSeries* series = others_.value(i);
  const auto& compared = model()->comparisons();
  if (!series || i >= static_cast<qsizetype>(compared.size())) return;
  identical_[i] = identical;
  const ComparedRun& run = compared[static_cast<std::size_t>(i)];
  const QString name = identical
                           ? tr("scan, %1: same scan as %2").arg(run.name, model()->runName(0))
                           : tr("scan, %1").arg(run.name);
  // Dashed over the main run's line, both colours show where the two are one.
  QPen pen(run.colour, 1.4, identical ? Qt::DashLine : Qt::SolidLine);
  pen.setCapStyle(Qt::FlatCap);
  if (series->pen() != pen) series->setPen(pen);
  if (series->name() != name) {
    series->setName(name);
    updateLegends();
  }
}

void ScanPanel::showRun() {
  fitted_top_m_ = -1.0;
  setAngleRange(angle_axis_, figureStyle().scan_angle);
  updateRangeAxis();
  nameThreshold();
}

void ScanPanel::nameThreshold() {
  // Followed at every frame: a threshold changed mid-run (the Parameters dock) renames it.
  const QString label = tr("threshold %1 m").arg(model()->thresholdM(), 0, 'f', 2);
  if (threshold_->name() == label) return;
  threshold_->setName(label);
  polar_threshold_->setName(label);
  updateLegends();
}

void ScanPanel::showFrame() {
  // The range can change with the frame (a live run's first scan brings the sensor's range).
  updateRangeAxis();
  nameThreshold();
  if (isPolar()) {
    showPolar();
  } else {
    showCartesian();
  }
}

void ScanPanel::showCartesian() {
  const FrameSeries& s = model()->currentSeries();
  const double threshold = model()->thresholdM();
  // The line is drawn off the GUI thread, which breaks it at a value that is not finite.
  const DrawnScan scan = drawnScan(
      s.ranges_m, model()->rangeMaxM(), threshold, [](double angle_deg) { return angle_deg; },
      true);
  range_->replace(scan.ranges);
  obstacle_points_->replace(scan.blocked);
  const auto& compared = model()->comparisons();
  for (qsizetype i = 0; i < others_.size() && i < static_cast<qsizetype>(compared.size()); ++i) {
    if (!others_[i]) continue;
    const ComparedRun& run = compared[static_cast<std::size_t>(i)];
    const double other_max =
        run.matched < 0 ? model()->rangeMaxM()
                        : effectiveRangeMax(run.run.frames[static_cast<std::size_t>(run.matched)],
                                            run.params, run.params_from_run);
    others_[i]->replace(drawnScan(run.series.ranges_m, other_max, threshold, [](double angle_deg) {
                          return angle_deg;
                        }).ranges);
    styleComparedScan(i, run.matched >= 0 && sameScan(run.series.ranges_m, s.ranges_m));
  }

  const double top = range_axis_->max();
  const double bottom = range_axis_->min();
  QList<QPointF> upper{QPointF(-180.0, bottom)};
  for (const QPointF& interval : s.obstacle_intervals_deg) {
    upper.append({QPointF(interval.x(), bottom), QPointF(interval.x(), top),
                  QPointF(interval.y(), top), QPointF(interval.y(), bottom)});
  }
  upper.append(QPointF(180.0, bottom));
  shade_upper_->replace(upper);
  shade_lower_->replace({QPointF(-180.0, bottom), QPointF(180.0, bottom)});
  threshold_->replace({QPointF(-180.0, threshold), QPointF(180.0, threshold)});
  // An empty run (nothing open, a live run not yet stepped) is no file without scans.
  const QString title = s.ranges_m.isEmpty() && !model()->isEmpty()
                            ? tr("LiDAR scan — this file has no scans")
                            : tr("LiDAR scan");
  setChartTitle(currentChart(), title);
}

void ScanPanel::showPolar() {
  const FrameSeries& s = model()->currentSeries();
  const double threshold = model()->thresholdM();
  DrawnScan scan = drawnScan(s.ranges_m, model()->rangeMaxM(), threshold, polarPosition);
  std::sort(scan.ranges.begin(), scan.ranges.end(),
            [](const QPointF& a, const QPointF& b) { return a.x() < b.x(); });
  polar_range_->replace(scan.ranges);
  polar_points_->replace(scan.blocked);
  QList<QPointF> circle;
  for (int p = 0; p <= 360; p += 5) circle.append(QPointF(p, threshold));
  polar_threshold_->replace(circle);
}

void ScanPanel::restyle() {
  styleCharts();
  const Theme& t = theme();
  const FigureStyle& style = figureStyle();
  const double dpi = logicalDpiX();
  const QPen scan_pen = style.pen(style.scan, t.scan, dpi);
  range_->setPen(scan_pen);
  polar_range_->setPen(scan_pen);
  const QPen dashed = style.pen(style.threshold, t.threshold, dpi);
  threshold_->setPen(dashed);
  polar_threshold_->setPen(dashed);
  QColor fill = style.obstacles;
  fill.setAlpha(60);
  shade_->setBrush(style.color(fill, t.obstacle_fill));
  shade_->setPen(Qt::NoPen);
  const QColor points_color = style.color(style.obstacles, t.obstacle_points);
  const int size = std::max(3, static_cast<int>(std::lround(px(style.marker_pt))));
  for (QScatterSeries* points : {obstacle_points_, polar_points_}) {
    points->setColor(points_color);
    points->setBorderColor(points_color);
    setMarkers(points, MarkerShape::Circle, points_color, points_color, size);
  }
  setChartTitle(polar_chart_, tr("LiDAR scan (polar, ahead up)"));
}

}  // namespace apfm::plotter
