#include "panels/forces_panel.h"

#include <QAction>
#include <QChart>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QScatterSeries>
#include <QToolBar>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

#include "panels/marker_images.h"
#include "run_model.h"

ForcesPanel::ForcesPanel(RunModel* model, QWidget* parent)
    : ChartPanel(model, tr("Forces"), parent) {
  auto* chart = new QChart;
  chart->setTitle(tr("Potential fields"));
  angle_axis_ = makeAngleAxis(tr("angle (deg)"));
  magnitude_axis_ = new QValueAxis;
  magnitude_axis_->setTitleText(tr("magnitude"));
  magnitude_axis_->setLabelFormat(QStringLiteral("%.0f"));
  chart->addAxis(angle_axis_, Qt::AlignBottom);
  chart->addAxis(magnitude_axis_, Qt::AlignLeft);

  repulsive_ = new QLineSeries;
  repulsive_->setName(tr("repulsive"));
  attractive_ = new QLineSeries;
  attractive_->setName(tr("attractive"));
  total_ = new QLineSeries;
  total_->setName(tr("total"));
  for (QScatterSeries*& marks : marks_) marks = new QScatterSeries;
  safe_line_ = new QLineSeries;
  safe_point_ = new QScatterSeries;
  safe_point_->setName(tr("safe direction"));
  safe_point_->setMarkerSize(12.0);
  safe_point_->setPointLabelsVisible(true);
  safe_point_->setPointLabelsClipping(false);
  comparison_ = new QLineSeries;
  comparison_->setName(tr("total, re-solved"));
  for (QAbstractSeries* series :
       {static_cast<QAbstractSeries*>(attractive_), static_cast<QAbstractSeries*>(repulsive_),
        static_cast<QAbstractSeries*>(total_), static_cast<QAbstractSeries*>(safe_line_),
        static_cast<QAbstractSeries*>(safe_point_), static_cast<QAbstractSeries*>(comparison_),
        static_cast<QAbstractSeries*>(marks_[0]), static_cast<QAbstractSeries*>(marks_[1]),
        static_cast<QAbstractSeries*>(marks_[2])}) {
    chart->addSeries(series);
    series->attachAxis(angle_axis_);
    series->attachAxis(magnitude_axis_);
  }
  for (QAbstractSeries* unnamed :
       {static_cast<QAbstractSeries*>(safe_line_), static_cast<QAbstractSeries*>(marks_[0]),
        static_cast<QAbstractSeries*>(marks_[1]), static_cast<QAbstractSeries*>(marks_[2])}) {
    chart->legend()->markers(unnamed).value(0)->setVisible(false);
  }
  comparison_->setVisible(false);
  addChart(chart);

  const QStringList names{tr("Repulsive"), tr("Attractive"), tr("Total")};
  for (int i = 0; i < names.size(); ++i) {
    QAction* action = toolBar()->addAction(names[i]);
    action->setCheckable(true);
    action->setChecked(true);
    action->setToolTip(tr("Show or hide the %1 field").arg(names[i].toLower()));
    connect(action, &QAction::toggled, this, [this, i](bool on) { setSeriesVisible(i, on); });
    series_actions_.append(action);
  }
  toolBar()->addSeparator();
  fixed_action_ = toolBar()->addAction(tr("Fixed axis"));
  fixed_action_->setCheckable(true);
  fixed_action_->setChecked(fixed_axis_);
  fixed_action_->setToolTip(
      tr("Keep the magnitude axis fixed over the whole run (on) or fit it to each frame (off)"));
  connect(fixed_action_, &QAction::toggled, this, &ForcesPanel::setFixedAxis);
  restyle();
}

void ForcesPanel::setFixedAxis(bool fixed) {
  fixed_axis_ = fixed;
  if (fixed_action_->isChecked() != fixed) fixed_action_->setChecked(fixed);
  showFrame();
}

void ForcesPanel::setSeriesVisible(int which, bool visible) {
  QAbstractSeries* series[] = {repulsive_, attractive_, total_};
  if (which < 0 || which > 2) return;
  series[which]->setVisible(visible);
  marks_[which]->setVisible(visible);
  if (series_actions_[which]->isChecked() != visible) series_actions_[which]->setChecked(visible);
}

void ForcesPanel::setComparisonTotal(const QList<QPointF>& points) {
  comparison_->replace(points);
  comparison_->setVisible(!points.isEmpty());
}

void ForcesPanel::setOverlayTotals(const QString& own_name,
                                   const QList<QPair<QString, QList<QPointF>>>& totals) {
  QChart* chart = currentChart();
  while (overlays_.size() > totals.size()) {
    QLineSeries* gone = overlays_.takeLast();
    chart->removeSeries(gone);
    delete gone;
  }
  while (overlays_.size() < totals.size()) {
    auto* series = new QLineSeries;
    chart->addSeries(series);
    series->attachAxis(angle_axis_);
    series->attachAxis(magnitude_axis_);
    overlays_.append(series);
  }
  const bool overlaid = !totals.isEmpty();
  for (int i : {0, 1}) setSeriesVisible(i, !overlaid);
  safe_line_->setVisible(!overlaid);
  safe_point_->setVisible(!overlaid);
  total_->setName(overlaid ? own_name : tr("total"));
  marks_[2]->setVisible(!overlaid);
  // The other runs take the palette's other lines: each its colour and its dash.
  const FigureStyle& style = figureStyle();
  const Theme& t = theme();
  const QPair<const FigureStyle::Line*, QColor> looks[] = {
      {&style.repulsive, t.repulsive}, {&style.attractive, t.attractive},
      {&style.safe, t.safe},           {&style.heading, t.heading},
      {&style.scan, t.scan},           {&style.threshold, t.threshold}};
  double top = model()->extents().max_magnitude;
  for (qsizetype i = 0; i < totals.size(); ++i) {
    const auto& look = looks[i % std::size(looks)];
    FigureStyle::Line line = *look.first;
    line.width_pt = style.total.width_pt;
    overlays_[i]->setPen(style.pen(line, look.second, logicalDpiX()));
    overlays_[i]->setName(totals[i].first);
    overlays_[i]->replace(totals[i].second);
    for (const QPointF& p : totals[i].second) {
      if (std::isfinite(p.y())) top = std::max(top, p.y());
    }
  }
  if (overlaid) setStyledRange(magnitude_axis_, style.forces_magnitude, top * 1.05);
  // Showing a series again shows its legend entry again: the unnamed ones stay out of it.
  for (QAbstractSeries* unnamed :
       {static_cast<QAbstractSeries*>(safe_line_), static_cast<QAbstractSeries*>(marks_[0]),
        static_cast<QAbstractSeries*>(marks_[1]), static_cast<QAbstractSeries*>(marks_[2])}) {
    for (QLegendMarker* marker : chart->legend()->markers(unnamed)) marker->setVisible(false);
  }
}

void ForcesPanel::showRun() { updateAxis(); }

void ForcesPanel::updateAxis() {
  const double top =
      fixed_axis_ ? model()->extents().max_magnitude : model()->currentSeries().max_magnitude;
  setAngleRange(angle_axis_, figureStyle().forces_angle);
  setStyledRange(magnitude_axis_, figureStyle().forces_magnitude, top * 1.05);
}

namespace {

QList<QPointF> everyNth(const QList<QPointF>& points, int every) {
  QList<QPointF> out;
  if (every <= 0) return out;
  out.reserve(points.size() / every + 1);
  for (qsizetype i = 0; i < points.size(); i += every) out.append(points[i]);
  return out;
}

}  // namespace

void ForcesPanel::showFrame() {
  const FrameSeries& s = model()->currentSeries();
  updateAxis();
  repulsive_->replace(s.repulsive);
  attractive_->replace(s.attractive);
  total_->replace(s.total);
  const int every = figureStyle().marker_every;
  const QList<QPointF>* fields[] = {&s.repulsive, &s.attractive, &s.total};
  for (int i = 0; i < 3; ++i) marks_[i]->replace(everyNth(*fields[i], every));
  if (s.safe_angle_deg) {
    const double safe = *s.safe_angle_deg;
    double at = 0.0;
    for (const QPointF& p : s.total) {
      if (std::abs(p.x() - safe) < 1e-9) at = p.y();
    }
    // The labelled marker rides at the top of the dotted line, clear of the data points, and the
    // line runs down to the total's minimum.
    const double top = magnitude_axis_->max() * 0.9;
    safe_line_->replace({QPointF(safe, at), QPointF(safe, top)});
    safe_point_->replace({QPointF(safe, top)});
    // The paper: once the goal is reached, the direction computed at the last frame is not taken.
    const bool ignored = model()->currentIndex() == model()->frameCount() - 1 &&
                         model()->run().meta && model()->run().meta->status == "reached";
    const QString label = ignored ? tr("safe %1° (ignored: goal reached)").arg(safe, 0, 'f', 1)
                                  : tr("safe %1°").arg(safe, 0, 'f', 1);
    if (safe_point_->pointLabelsFormat() != label) safe_point_->setPointLabelsFormat(label);
  } else {
    safe_line_->clear();
    safe_point_->clear();
  }
}

void ForcesPanel::restyle() {
  styleCharts();
  const Theme& t = theme();
  const FigureStyle& style = figureStyle();
  const double dpi = logicalDpiX();
  const FigureStyle::Line* lines[] = {&style.repulsive, &style.attractive, &style.total};
  const QColor theme_colors[] = {t.repulsive, t.attractive, t.total};
  QLineSeries* fields[] = {repulsive_, attractive_, total_};
  const MarkerShape shapes[] = {MarkerShape::Circle, MarkerShape::Diamond, MarkerShape::Triangle};
  for (int i = 0; i < 3; ++i) {
    fields[i]->setPen(style.pen(*lines[i], theme_colors[i], dpi));
    const QColor color = style.color(lines[i]->color, theme_colors[i]);
    marks_[i]->setColor(color);
    marks_[i]->setBorderColor(color);
    marks_[i]->setMarkerSize(px(style.marker_pt));
    marks_[i]->setLightMarker(markerFor(static_cast<int>(shapes[i]), color, style.marker_pt));
  }
  const QColor safe = style.color(style.safe.color, t.safe);
  safe_line_->setPen(style.pen(style.safe, t.safe, dpi));
  comparison_->setPen(QPen(safe, px(style.total.width_pt)));
  safe_point_->setColor(safe);
  safe_point_->setBorderColor(safe);
  const int diamond = std::max(4, static_cast<int>(std::lround(px(style.marker_pt * 2.0))));
  safe_point_->setMarkerSize(diamond);
  safe_point_->setLightMarker(markerImage(MarkerShape::Diamond, safe, safe, diamond));
  safe_point_->setPointLabelsColor(safe);
  QFont label_font(style.font_family);
  label_font.setPointSizeF(style.legend_pt);
  label_font.setBold(true);
  safe_point_->setPointLabelsFont(label_font);
  setChartTitle(currentChart(), tr("Potential fields"));
}
