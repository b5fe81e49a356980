#include "panels/chart_panel.h"

#include <QChart>
#include <QChartView>
#include <QLegend>
#include <QRegularExpression>
#include <QScatterSeries>
#include <QStackedWidget>
#include <QVBoxLayout>
#include <QValueAxis>
#include <QVariant>
#include <algorithm>
#include <cmath>

#include "axis_span.h"
#include "panels/chart_context_menu.h"
#include "panels/chart_interaction.h"
#include "panels/chart_legend.h"
#include "panels/marker_images.h"
#include "panels/marker_path_item.h"
#include "panels/nice_ticks.h"
#include "panels/off_thread_series_item.h"

namespace apfm::plotter {
namespace {

Qt::Edge legendSide(FigureStyle::LegendPlace place) {
  switch (place) {
    case FigureStyle::LegendPlace::Top:
      return Qt::TopEdge;
    case FigureStyle::LegendPlace::Left:
      return Qt::LeftEdge;
    case FigureStyle::LegendPlace::Right:
      return Qt::RightEdge;
    default:
      return Qt::BottomEdge;
  }
}

}  // namespace

ChartPanel::ChartPanel(RunModel* model, const QString& title, QWidget* parent)
    : Panel(model, title, parent), stack_(new QStackedWidget(this)) {
  contentLayout()->addWidget(stack_);
}

QChartView* ChartPanel::makeChartView(QChart* chart, QWidget* parent) {
  chart->setAnimationOptions(QChart::NoAnimation);
  chart->setBackgroundRoundness(0);
  // The view paints the same colour behind the chart (styleCharts), so the chart's own
  // background item would fill every pixel a second time, antialiased, at every frame.
  chart->setBackgroundVisible(false);
  chart->setMargins(QMargins(6, 6, 6, 6));
  chart->legend()->setAlignment(Qt::AlignBottom);
  auto* view = new QChartView(chart, parent);
  view->setRenderHint(QPainter::Antialiasing);
  // Whole-viewport updates skip the per-item region bookkeeping that costs more than the redraw
  // itself when every series changes at once.
  view->setViewportUpdateMode(QGraphicsView::FullViewportUpdate);
  view->setFrameShape(QFrame::NoFrame);
  views_.append(view);
  ChartInteraction* interaction = nullptr;
  if (chart->chartType() != QChart::ChartTypePolar) {
    interaction = new ChartInteraction(view);
    connect(interaction, &ChartInteraction::fitted, this, &ChartPanel::fitAxes);
  }
  interactions_.append(interaction);
  new ChartContextMenu(view);  // after the interaction: it sees the right button's release first
  auto* legend = new ChartLegend(chart, Qt::BottomEdge);
  legends_.append(legend);
  connect(chart, &QGraphicsWidget::geometryChanged, this, [legend] { legend->relayout(); });
  return view;
}

int ChartPanel::addPage(QWidget* page) { return stack_->addWidget(page); }

int ChartPanel::addChart(QChart* chart) { return stack_->addWidget(makeChartView(chart, stack_)); }

ChartInteraction* ChartPanel::interactionOf(QChartView* view) const {
  return interactions_.value(views_.indexOf(view));
}

ChartInteraction* ChartPanel::currentInteraction() const { return interactionOf(currentView()); }

bool ChartPanel::isZoomed() const {
  const ChartInteraction* interaction = currentInteraction();
  return interaction && interaction->isZoomed();
}

void ChartPanel::fitAxes() {
  showRun();
  showFrame();
}

void ChartPanel::setCurrentChart(int position) { stack_->setCurrentIndex(position); }

int ChartPanel::currentChartPosition() const { return stack_->currentIndex(); }

QChart* ChartPanel::currentChart() const {
  QChartView* view = currentView();
  return view ? view->chart() : nullptr;
}

QChartView* ChartPanel::currentView() const {
  return qobject_cast<QChartView*>(stack_->currentWidget());
}

QValueAxis* ChartPanel::makeAngleAxis(const QString& title) {
  auto* axis = new QValueAxis;
  axis->setRange(-180.0, 180.0);
  axis->setTickType(QValueAxis::TicksDynamic);
  axis->setTickAnchor(0.0);
  axis->setTickInterval(60.0);
  axis->setLabelFormat(QStringLiteral("%d"));
  axis->setTitleText(title);
  return axis;
}

void ChartPanel::setTicks(QValueAxis* axis, double min, double max, double count,
                          double given_interval) {
  const double interval =
      given_interval > 0.0 ? given_interval : niceTickInterval(max - min, count);
  const double anchor = std::ceil(min / interval - 1e-9) * interval;
  // The axis lays out its labels at every change: a range 1000 times wider set before its
  // coarser interval made a label per old tick (1,250 for an hour-long bag, tens of MB at the
  // peak of the load). Coarser ticks first, the wider range last.
  const bool coarser =
      axis->tickType() == QValueAxis::TicksDynamic && axis->tickInterval() < interval;
  if (!coarser && (axis->max() != max || axis->min() != min)) axis->setRange(min, max);
  axis->setTickType(QValueAxis::TicksDynamic);
  if (axis->tickAnchor() != anchor) axis->setTickAnchor(anchor);
  if (axis->tickInterval() != interval) axis->setTickInterval(interval);
  if (coarser && (axis->max() != max || axis->min() != min)) axis->setRange(min, max);
  // A plain "%.Nf" axis shows as many decimals as its ticks need: the magnitude axis of an
  // empty or faint frame ticks at 0.2, which "%.0f" wrote as 0, 0, 0, 1, 1, 1.
  static const QRegularExpression plain(QStringLiteral("^%\\.(\\d)f$"));
  QVariant base = axis->property("apfmBaseDecimals");
  if (!base.isValid()) {
    const QRegularExpressionMatch match = plain.match(axis->labelFormat());
    if (!match.hasMatch()) return;
    base = match.captured(1).toInt();
    axis->setProperty("apfmBaseDecimals", base);
  }
  int needed = 0;
  while (needed < 6 && std::abs(interval * std::pow(10.0, needed) -
                                std::round(interval * std::pow(10.0, needed))) > 1e-6) {
    ++needed;
  }
  const QString format = QStringLiteral("%.%1f").arg(std::max(base.toInt(), needed));
  if (axis->labelFormat() != format) axis->setLabelFormat(format);
}

void ChartPanel::setNiceRange(QValueAxis* axis, double top) {
  // Ticks at round values (0, 10, 20, ...) read better than Qt's even division of the range.
  const double interval = niceTickInterval(top);
  const double nice_top = top > 0.0 ? std::ceil(top / interval - 1e-9) * interval : 1.0;
  setTicks(axis, 0.0, nice_top);
}

void ChartPanel::setNiceSpan(QValueAxis* axis, double low, double high, double count) {
  if (!(high > low)) {
    const double centre = std::isfinite(low) ? low : 0.0;
    low = centre - 1.0;
    high = centre + 1.0;
  }
  const double interval = niceTickInterval(high - low, count);
  // The step found for the span itself: the widened span may round to a coarser one, which
  // leaves two ticks.
  setTicks(axis, std::floor(low / interval + 1e-9) * interval,
           std::ceil(high / interval - 1e-9) * interval, count, interval);
}

void ChartPanel::setExactSpan(QValueAxis* axis, double low, double high, double count) {
  if (!(high > low)) {
    setNiceSpan(axis, low, high, count);
    return;
  }
  // The ticks are the interval's multiples either way: anchored at the span's first one.
  setTicks(axis, low, high, count, niceTickInterval(high - low, count));
}

void ChartPanel::setStyledRange(QValueAxis* axis, const FigureStyle::Range& range, double top) {
  if (range.isAuto()) {
    setNiceRange(axis, top);
    return;
  }
  const double min = range.min.value_or(0.0);
  double max = range.max.value_or(0.0);
  if (!range.max) {
    const double span = std::max(top - min, 1e-9);
    const double interval = niceTickInterval(span);
    max = min + std::ceil(span / interval - 1e-9) * interval;
  }
  if (!usableSpan(min, max)) max = min + std::max(1.0, 1e-6 * std::abs(min));
  setTicks(axis, min, max);
}

void ChartPanel::setAngleRange(QValueAxis* axis, const FigureStyle::Range& range) {
  double min = range.min.value_or(-180.0);
  double max = range.max.value_or(180.0);
  // One end given beyond the other's default (or too close to it): the default turn instead.
  if (!usableSpan(min, max)) {
    min = -180.0;
    max = 180.0;
  }
  // At most 24 ticks of 60 degrees; a wider span gets round steps like any axis.
  if (max - min > 150.0 && max - min <= 24 * 60.0) {
    // Whole turns in 60-degree steps: 30 crowd the labels of a column-wide figure.
    if (axis->max() != max || axis->min() != min) axis->setRange(min, max);
    axis->setTickType(QValueAxis::TicksDynamic);
    axis->setTickAnchor(0.0);
    axis->setTickInterval(60.0);
  } else {
    setTicks(axis, min, max);
  }
}

ChartLegend* ChartPanel::legendOf(QChart* chart) const {
  for (qsizetype i = 0; i < views_.size(); ++i) {
    if (views_[i]->chart() == chart) return legends_[i];
  }
  return nullptr;
}

void ChartPanel::setMarkers(QScatterSeries* series, MarkerShape shape, const QColor& fill,
                            const QColor& outline, int size_px, bool filled) {
  QChart* chart = series->chart();
  if (!chart) return;
  MarkerPathItem*& paths = marker_paths_[chart];
  if (!paths) paths = new MarkerPathItem(chart);
  paths->setLook(series, {shape, fill, outline, static_cast<double>(size_px), filled});
  if (ChartLegend* legend = legendOf(chart)) legend->setMarkerShape(series, shape);
  // Qt's own shape for the legend of a vector figure, where the light marker is off.
  series->setMarkerShape(shape == MarkerShape::Circle ? QScatterSeries::MarkerShapeCircle
                         : shape == MarkerShape::Triangle
                             ? QScatterSeries::MarkerShapeTriangle
                             : QScatterSeries::MarkerShapeRotatedRectangle);
  series->setMarkerSize(size_px);
  const QImage image = markerImage(shape, fill, outline, size_px, filled);
  light_markers_.insert(series, image);
  if (!vector_output_) series->setLightMarker(image);
}

void ChartPanel::drawOffThread(QChart* chart, QAbstractSeries* series, QValueAxis* x_axis,
                               QValueAxis* y_axis) {
  OffThreadSeriesItem*& item = off_thread_items_[chart];
  if (!item) item = new OffThreadSeriesItem(chart);
  item->add(series, x_axis, y_axis);
}

void ChartPanel::dropOffThread(QChart* chart, QAbstractSeries* series) {
  if (OffThreadSeriesItem* item = off_thread_items_.value(chart)) item->remove(series);
}

void ChartPanel::dropMarkers(QScatterSeries* series) {
  if (MarkerPathItem* paths = marker_paths_.value(series->chart())) paths->remove(series);
  light_markers_.remove(series);
}

void ChartPanel::setVectorOutput(bool on) {
  if (on == vector_output_) return;
  vector_output_ = on;
  for (MarkerPathItem* paths : std::as_const(marker_paths_)) {
    for (QScatterSeries* series : paths->series()) {
      if (on) {
        paths->setShown(series, series->isVisible());
        // Not drawn by Qt at all (an item of opacity 0 is skipped), its labels neither: the
        // path item draws both. The light marker goes too, or the legend embeds it.
        series->setOpacity(0.0);
        series->setLightMarker(QImage());
      } else {
        series->setOpacity(1.0);
        series->setLightMarker(light_markers_.value(series));
      }
    }
    paths->setVisible(on);
  }
}

void ChartPanel::updateLegends() {
  for (ChartLegend* legend : std::as_const(legends_)) legend->relayout();
}

void ChartPanel::setChartTitle(QChart* chart, const QString& title) const {
  const QString shown = figureStyle().titles ? title : QString();
  if (chart->title() != shown) chart->setTitle(shown);
}

void ChartPanel::styleCharts() {
  const Theme& t = theme();
  const FigureStyle& style = figureStyle();
  for (QChartView* view : views_) {
    QChart* chart = view->chart();
    chart->setBackgroundBrush(t.plot_background);
    chart->setPlotAreaBackgroundBrush(t.plot_area);
    chart->setPlotAreaBackgroundVisible(true);
    chart->setTitleBrush(t.text);
    QFont title_font(style.font_family);
    title_font.setPointSizeF(style.title_pt);
    title_font.setBold(true);
    chart->setTitleFont(title_font);
    QLegend* legend = chart->legend();
    legend->setLabelColor(t.text);
    QFont legend_font(style.font_family);
    legend_font.setPointSizeF(style.legend_pt);
    legend->setFont(legend_font);
    // A line series' legend entry is a stretch of its own pen, dash included: the fields are told
    // apart by dash in grayscale.
    legend->setMarkerShape(QLegend::MarkerShapeFromSeries);
    // The legend is ours (ChartLegend) in every place: Qt's one row cuts labels short in a
    // narrow figure, and Qt's legend, at any place, leaves out the series drawn off the GUI
    // thread (the forces' fields, the scan).
    legend->setVisible(false);
    // Where a panel shows Qt's legend after all (the Series panel's debug values, all the
    // chart's own series), in the style's place.
    switch (style.legend) {
      case FigureStyle::LegendPlace::Top:
        legend->setAlignment(Qt::AlignTop);
        break;
      case FigureStyle::LegendPlace::Left:
        legend->setAlignment(Qt::AlignLeft);
        break;
      case FigureStyle::LegendPlace::Right:
        legend->setAlignment(Qt::AlignRight);
        break;
      default:
        legend->setAlignment(Qt::AlignBottom);
    }
    ChartLegend* drawn = legends_[views_.indexOf(view)];
    drawn->setVisible(style.legend != FigureStyle::LegendPlace::None);
    drawn->setSide(legendSide(style.legend));
    drawn->setFont(legend_font);
    drawn->setTextColor(t.text);
    view->setBackgroundBrush(t.plot_background);
    for (QAbstractAxis* axis : chart->axes()) styleAxis(axis);
  }
}

void ChartPanel::styleAxis(QAbstractAxis* axis) const {
  const Theme& t = theme();
  const FigureStyle& style = figureStyle();
  axis->setLabelsColor(t.text);
  axis->setTitleBrush(t.text);
  QFont labels(style.font_family);
  labels.setPointSizeF(style.tick_pt);
  axis->setLabelsFont(labels);
  QFont title(style.font_family);
  title.setPointSizeF(style.label_pt);
  axis->setTitleFont(title);
  QPen grid(t.grid, px(style.grid_width_pt));
  grid.setCosmetic(true);
  axis->setGridLinePen(grid);
  axis->setMinorGridLinePen(grid);
  axis->setGridLineVisible(style.grid);
  axis->setLinePenColor(t.axis);
  axis->setShadesVisible(false);
}

}  // namespace apfm::plotter
