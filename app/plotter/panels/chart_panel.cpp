#include "panels/chart_panel.h"

#include <QChart>
#include <QChartView>
#include <QLegend>
#include <QStackedWidget>
#include <QVBoxLayout>
#include <QValueAxis>
#include <cmath>

#include "panels/chart_interaction.h"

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
  axis->setTickInterval(30.0);
  axis->setLabelFormat(QStringLiteral("%d"));
  axis->setTitleText(title);
  return axis;
}

void ChartPanel::setNiceRange(QValueAxis* axis, double top) {
  // Ticks at round values (0, 10, 20, ...) read better than Qt's even division of the range.
  double interval = 1.0;
  if (top > 0.0) {
    const double rough = top / 5.0;
    const double power = std::pow(10.0, std::floor(std::log10(rough)));
    for (double step : {1.0, 2.0, 2.5, 5.0, 10.0}) {
      interval = step * power;
      if (interval >= rough) break;
    }
  }
  const double nice_top = top > 0.0 ? std::ceil(top / interval - 1e-9) * interval : 1.0;
  if (axis->max() != nice_top || axis->min() != 0.0) axis->setRange(0.0, nice_top);
  axis->setTickType(QValueAxis::TicksDynamic);
  axis->setTickAnchor(0.0);
  if (axis->tickInterval() != interval) axis->setTickInterval(interval);
}

void ChartPanel::styleCharts() {
  const Theme& t = theme();
  for (QChartView* view : views_) {
    QChart* chart = view->chart();
    chart->setBackgroundBrush(t.plot_background);
    chart->setPlotAreaBackgroundBrush(t.plot_area);
    chart->setPlotAreaBackgroundVisible(true);
    chart->setTitleBrush(t.text);
    QFont title_font = chart->titleFont();
    title_font.setPointSizeF(10.5);
    title_font.setBold(true);
    chart->setTitleFont(title_font);
    chart->legend()->setLabelColor(t.text);
    view->setBackgroundBrush(t.plot_background);
    for (QAbstractAxis* axis : chart->axes()) styleAxis(axis);
  }
}

void ChartPanel::styleAxis(QAbstractAxis* axis) const {
  const Theme& t = theme();
  axis->setLabelsColor(t.text);
  axis->setTitleBrush(t.text);
  axis->setGridLineColor(t.grid);
  axis->setMinorGridLineColor(t.grid);
  axis->setLinePenColor(t.axis);
  axis->setShadesVisible(false);
}
