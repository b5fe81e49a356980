#include "panels/forces_panel.h"

#include <QAction>
#include <QChart>
#include <QFontMetricsF>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QScatterSeries>
#include <QToolBar>
#include <QValueAxis>
#include <algorithm>
#include <cmath>
#include <optional>

#include "apfm/sim/navigation_status.h"
#include "fixed_text.h"
#include "panels/chart_legend.h"
#include "run_model.h"

namespace apfm::plotter {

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
  for (QAbstractSeries* series :
       {static_cast<QAbstractSeries*>(safe_line_), static_cast<QAbstractSeries*>(safe_point_),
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
  addChart(chart);
  // Three lines of up to thousands of points each, at every frame switch: drawn off the GUI
  // thread (the safe direction and the markers stay Qt's, above them).
  for (QLineSeries* field : {attractive_, repulsive_, total_}) {
    drawOffThread(chart, field, angle_axis_, magnitude_axis_);
  }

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
  for (const Overlay& overlay : std::as_const(overlays_)) {
    QLineSeries* fields[] = {overlay.repulsive, overlay.attractive, overlay.total};
    fields[which]->setVisible(visible);
  }
  // In a comparison the dash alone tells the field, for every run alike (the overlays carry no
  // markers).
  marks_[which]->setVisible(visible && overlays_.isEmpty());
  // Showing a series shows its Qt legend entry again: the markers stay out of it.
  for (QLegendMarker* marker : currentChart()->legend()->markers(marks_[which])) {
    marker->setVisible(false);
  }
  if (series_actions_[which]->isChecked() != visible) series_actions_[which]->setChecked(visible);
  updateLegends();
}

void ForcesPanel::addSeries(QAbstractSeries* series) {
  currentChart()->addSeries(series);
  series->attachAxis(angle_axis_);
  series->attachAxis(magnitude_axis_);
}

QLineSeries* ForcesPanel::comparedTotalSeries(int position) const {
  return position >= 0 && position < overlays_.size() ? overlays_[position].total : nullptr;
}

QLineSeries* ForcesPanel::comparedFieldSeries(int position, int which) const {
  if (position < 0 || position >= overlays_.size() || which < 0 || which > 2) return nullptr;
  const Overlay& overlay = overlays_[position];
  return which == 0 ? overlay.repulsive : which == 1 ? overlay.attractive : overlay.total;
}

QScatterSeries* ForcesPanel::comparedSafeMarker(int position) const {
  return position >= 0 && position < overlays_.size() ? overlays_[position].safe_point : nullptr;
}

void ForcesPanel::showComparison() {
  const auto& compared = model()->comparisons();
  const auto count = static_cast<qsizetype>(compared.size());
  while (overlays_.size() > count) {
    const Overlay overlay = overlays_.takeLast();
    dropMarkers(overlay.safe_point);
    for (QAbstractSeries* series : {static_cast<QAbstractSeries*>(overlay.total),
                                    static_cast<QAbstractSeries*>(overlay.repulsive),
                                    static_cast<QAbstractSeries*>(overlay.attractive),
                                    static_cast<QAbstractSeries*>(overlay.safe_line),
                                    static_cast<QAbstractSeries*>(overlay.safe_point)}) {
      currentChart()->removeSeries(series);
      delete series;
    }
  }
  while (overlays_.size() < count) {
    Overlay overlay{new QLineSeries, new QLineSeries, new QLineSeries, new QLineSeries,
                    new QScatterSeries};
    overlay.safe_point->setMarkerSize(11.0);
    overlay.safe_point->setPointLabelsVisible(true);
    overlay.safe_point->setPointLabelsClipping(false);
    for (QAbstractSeries* series : {static_cast<QAbstractSeries*>(overlay.total),
                                    static_cast<QAbstractSeries*>(overlay.repulsive),
                                    static_cast<QAbstractSeries*>(overlay.attractive),
                                    static_cast<QAbstractSeries*>(overlay.safe_line),
                                    static_cast<QAbstractSeries*>(overlay.safe_point)}) {
      addSeries(series);
    }
    QAbstractSeries* fields[] = {overlay.repulsive, overlay.attractive, overlay.total};
    for (int which = 0; which < 3; ++which) {
      fields[which]->setVisible(!series_actions_.value(which) ||
                                series_actions_[which]->isChecked());
    }
    currentChart()->legend()->markers(overlay.safe_line).value(0)->setVisible(false);
    currentChart()->legend()->markers(overlay.safe_point).value(0)->setVisible(false);
    overlays_.append(overlay);
  }
  for (qsizetype i = 0; i < count; ++i) {
    const ComparedRun& run = compared[static_cast<std::size_t>(i)];
    overlays_[i].total->setName(tr("total, %1").arg(run.name));
    overlays_[i].repulsive->setName(tr("repulsive, %1").arg(run.name));
    overlays_[i].attractive->setName(tr("attractive, %1").arg(run.name));
    styleOverlay(overlays_[i], run.colour);
  }
  // In a comparison the main run's lines are named by the run too.
  const bool compared_runs = count > 0;
  repulsive_->setName(compared_runs ? tr("repulsive, %1").arg(model()->runName(0))
                                    : tr("repulsive"));
  attractive_->setName(compared_runs ? tr("attractive, %1").arg(model()->runName(0))
                                     : tr("attractive"));
  total_->setName(compared_runs ? tr("total, %1").arg(model()->runName(0)) : tr("total"));
  restyle();
  updateLegends();
}

QPen ForcesPanel::runPen(const FigureStyle::Line& line, const QColor& colour) const {
  QPen pen = figureStyle().pen(line, colour, logicalDpiX());
  pen.setColor(colour);
  return pen;
}

QPen ForcesPanel::fieldPen(int which, const QColor& colour) const {
  // The style's width and dash, the run's colour: in a comparison the dash tells the field and
  // the colour the run, whatever palette the style has. A style that draws two fields alike (the
  // screen's repulsive and total, both solid) has them told apart by colour; here colour is the
  // run's, so the later of the two takes the first dash the others do not use.
  const FigureStyle& style = figureStyle();
  const FigureStyle::Line* lines[] = {&style.repulsive, &style.attractive, &style.total};
  // The total keeps its dash, then the repulsive, then the attractive.
  Qt::PenStyle dashes[3] = {Qt::NoPen, Qt::NoPen, style.total.dash};
  for (int field : {0, 1}) {
    // dashes[field] is still NoPen here: only the fields before it count.
    const auto unused = [&](Qt::PenStyle dash) { return dash != dashes[2] && dash != dashes[0]; };
    Qt::PenStyle dash = lines[field]->dash;
    if (!unused(dash)) {
      for (Qt::PenStyle spare : {Qt::DashLine, Qt::DotLine, Qt::DashDotLine, Qt::DashDotDotLine}) {
        if (unused(spare)) {
          dash = spare;
          break;
        }
      }
    }
    dashes[field] = dash;
  }
  FigureStyle::Line shown = *lines[which];
  shown.dash = dashes[which];
  return runPen(shown, colour);
}

void ForcesPanel::styleMainRun() {
  // In a comparison the main run's repulsive and total take its run colour, so that no field
  // colour of the style reads as another run.
  if (overlays_.isEmpty()) return;
  const QColor colour = model()->runColour(0);
  const FigureStyle& style = figureStyle();
  repulsive_->setPen(fieldPen(0, colour));
  attractive_->setPen(fieldPen(1, colour));
  total_->setPen(fieldPen(2, colour));
  for (int i : {0, 1, 2}) {
    marks_[i]->setColor(colour);
    marks_[i]->setBorderColor(colour);
  }
  safe_line_->setPen(runPen(style.safe, colour));
  safe_point_->setColor(colour);
  safe_point_->setBorderColor(colour);
  setMarkers(safe_point_, MarkerShape::Diamond, colour, colour, safeMarkerSize());
  safe_point_->setPointLabelsColor(colour);
}

void ForcesPanel::styleOverlay(const Overlay& overlay, const QColor& colour) {
  const FigureStyle& style = figureStyle();
  overlay.total->setPen(fieldPen(2, colour));
  overlay.repulsive->setPen(fieldPen(0, colour));
  overlay.attractive->setPen(fieldPen(1, colour));
  overlay.safe_line->setPen(runPen(style.safe, colour));
  overlay.safe_point->setColor(colour);
  overlay.safe_point->setBorderColor(colour);
  setMarkers(overlay.safe_point, MarkerShape::Diamond, colour, colour, safeMarkerSize());
  overlay.safe_point->setPointLabelsColor(colour);
  // The labels in the main run's font (the style's legend size, bold).
  overlay.safe_point->setPointLabelsFont(safe_point_->pointLabelsFont());
}

void ForcesPanel::placeSafeMarker(QLineSeries* line, QScatterSeries* point,
                                  const QList<QPointF>& total, std::optional<double> safe_deg,
                                  double height, const QString& label) {
  if (!safe_deg) {
    line->clear();
    point->clear();
    return;
  }
  double at = 0.0;
  for (const QPointF& p : total) {
    if (std::abs(p.x() - *safe_deg) < 1e-9) at = p.y();
  }
  line->replace({QPointF(*safe_deg, at), QPointF(*safe_deg, height)});
  point->replace({QPointF(*safe_deg, height)});
  if (point->pointLabelsFormat() != label) point->setPointLabelsFormat(label);
}

void ForcesPanel::showRun() { updateAxis(); }

int ForcesPanel::safeMarkerSize() const {
  return std::max(4, static_cast<int>(std::lround(px(figureStyle().marker_pt * 2.0))));
}

void ForcesPanel::updateAxis() {
  if (isZoomed()) return;
  double top =
      fixed_axis_ ? model()->extents().max_magnitude : model()->currentSeries().max_magnitude;
  for (const ComparedRun& run : model()->comparisons()) {
    top = std::max(top, fixed_axis_ ? run.max_magnitude : run.series.max_magnitude);
  }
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
  // The labelled markers ride near the top of their dotted lines, clear of the data points, one
  // step lower for each compared run so that their labels do not overlap; the lines run down to
  // the total's value there.
  const double top = magnitude_axis_->max();
  // A label stands above its marker: each marker sits a label's height and a marker below the
  // last, the first that far below the plot's top, so that no label leaves the plot or covers
  // another.
  const double plot_px = currentChart()->plotArea().height();
  const double label_px =
      QFontMetricsF(safe_point_->pointLabelsFont()).height() + safeMarkerSize() + 4.0;
  const double step = plot_px > 0.0 ? std::clamp(label_px / plot_px, 0.05, 0.3) : 0.12;
  const auto height_of = [&](qsizetype run) {
    return top * std::max(0.15, 1.0 - step * static_cast<double>(run + 1));
  };
  const auto label = [](const QString& prefix, std::optional<double> safe) {
    return safe ? QStringLiteral("%1 %2°").arg(prefix, fixedText(*safe, 1)) : QString();
  };
  // The paper: once the goal is reached, the direction computed at the last frame is not taken.
  const auto& meta = model()->run().meta;
  const bool ignored = model()->currentIndex() == model()->frameCount() - 1 && meta &&
                       apfm::sim::isReachedStatus(meta->status);
  const QString main_label =
      label(overlays_.isEmpty() ? tr("safe") : model()->runName(0), s.safe_angle_deg);
  // Whether a run's marker is at its reached goal, whose direction is not taken: said in the
  // legend, as a label that long would run over the axis.
  QStringList ignored_runs;
  if (ignored && s.safe_angle_deg) ignored_runs << model()->runName(0);
  placeSafeMarker(safe_line_, safe_point_, s.total, s.safe_angle_deg, height_of(0), main_label);
  const auto& compared = model()->comparisons();
  for (qsizetype i = 0; i < overlays_.size() && i < static_cast<qsizetype>(compared.size()); ++i) {
    const ComparedRun& run = compared[static_cast<std::size_t>(i)];
    overlays_[i].total->replace(run.series.total);
    overlays_[i].repulsive->replace(run.series.repulsive);
    overlays_[i].attractive->replace(run.series.attractive);
    const double height = height_of(i + 1);
    const QString run_label = label(run.name, run.series.safe_angle_deg);
    // Each run's own end: its last frame's direction is not taken once it reached its goal.
    const bool run_ended = run.matched == static_cast<int>(run.run.frames.size()) - 1 &&
                           run.run.meta && apfm::sim::isReachedStatus(run.run.meta->status);
    if (run_ended && run.series.safe_angle_deg) ignored_runs << run.name;
    placeSafeMarker(overlays_[i].safe_line, overlays_[i].safe_point, run.series.total,
                    run.series.safe_angle_deg, height, run_label);
  }
  // Short enough for a legend beside the plot (the slides style's) to keep whole.
  const QString safe_name =
      ignored_runs.isEmpty() ? tr("safe direction") : tr("safe: not taken (goal reached)");
  if (safe_point_->name() != safe_name) {
    safe_point_->setName(safe_name);
    updateLegends();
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
    const int size = std::max(2, static_cast<int>(std::lround(px(style.marker_pt))));
    setMarkers(marks_[i], shapes[i], color, color, size, false);
    const bool marked = style.marker_every > 0 && overlays_.isEmpty();
    marks_[i]->setVisible(fields[i]->isVisible() && overlays_.isEmpty());
    if (ChartLegend* legend = legendOf(currentChart())) {
      legend->setLineMarker(fields[i],
                            marked ? std::optional<MarkerShape>(shapes[i]) : std::nullopt);
    }
  }
  const QColor safe = style.color(style.safe.color, t.safe);
  safe_line_->setPen(style.pen(style.safe, t.safe, dpi));
  safe_point_->setColor(safe);
  safe_point_->setBorderColor(safe);
  setMarkers(safe_point_, MarkerShape::Diamond, safe, safe, safeMarkerSize());
  safe_point_->setPointLabelsColor(safe);
  QFont label_font(style.font_family);
  label_font.setPointSizeF(style.legend_pt);
  label_font.setBold(true);
  safe_point_->setPointLabelsFont(label_font);
  setChartTitle(currentChart(), tr("Potential fields"));
  const auto& compared = model()->comparisons();
  for (qsizetype i = 0; i < overlays_.size() && i < static_cast<qsizetype>(compared.size()); ++i) {
    styleOverlay(overlays_[i], compared[static_cast<std::size_t>(i)].colour);
  }
  styleMainRun();
}

}  // namespace apfm::plotter
