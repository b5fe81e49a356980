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

  repulsive_ = new QScatterSeries;
  repulsive_->setName(tr("repulsive"));
  repulsive_->setMarkerSize(7.0);
  attractive_ = new QLineSeries;
  attractive_->setName(tr("attractive"));
  total_ = new QScatterSeries;
  total_->setName(tr("total"));
  total_->setMarkerSize(7.0);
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
        static_cast<QAbstractSeries*>(safe_point_), static_cast<QAbstractSeries*>(comparison_)}) {
    chart->addSeries(series);
    series->attachAxis(angle_axis_);
    series->attachAxis(magnitude_axis_);
  }
  chart->legend()->markers(safe_line_).value(0)->setVisible(false);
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
  if (series_actions_[which]->isChecked() != visible) series_actions_[which]->setChecked(visible);
}

void ForcesPanel::setComparisonTotal(const QList<QPointF>& points) {
  comparison_->replace(points);
  comparison_->setVisible(!points.isEmpty());
}

void ForcesPanel::showRun() { updateAxis(); }

void ForcesPanel::updateAxis() {
  const double top =
      fixed_axis_ ? model()->extents().max_magnitude : model()->currentSeries().max_magnitude;
  setNiceRange(magnitude_axis_, top * 1.05);
}

void ForcesPanel::showFrame() {
  const FrameSeries& s = model()->currentSeries();
  updateAxis();
  repulsive_->replace(s.repulsive);
  attractive_->replace(s.attractive);
  total_->replace(s.total);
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
    const QString label = tr("safe %1°").arg(safe, 0, 'f', 1);
    if (safe_point_->pointLabelsFormat() != label) safe_point_->setPointLabelsFormat(label);
  } else {
    safe_line_->clear();
    safe_point_->clear();
  }
}

void ForcesPanel::restyle() {
  styleCharts();
  const Theme& t = theme();
  repulsive_->setColor(t.repulsive);
  repulsive_->setBorderColor(t.repulsive);
  repulsive_->setLightMarker(markerImage(MarkerShape::Circle, t.repulsive, t.repulsive, 7, false));
  total_->setColor(t.total);
  total_->setBorderColor(t.total);
  total_->setLightMarker(markerImage(MarkerShape::Triangle, t.total, t.total, 7, false));
  attractive_->setPen(QPen(t.attractive, 1.8, Qt::DashLine));
  safe_line_->setPen(QPen(t.safe, 1.2, Qt::DotLine));
  comparison_->setPen(QPen(t.safe, 1.6));
  safe_point_->setColor(t.safe);
  safe_point_->setBorderColor(t.safe);
  safe_point_->setLightMarker(markerImage(MarkerShape::Diamond, t.safe, t.safe, 12));
  safe_point_->setPointLabelsColor(t.safe);
  QFont label_font = safe_point_->pointLabelsFont();
  label_font.setBold(true);
  safe_point_->setPointLabelsFont(label_font);
}
