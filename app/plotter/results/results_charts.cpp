#include "results/results_charts.h"

#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QBoxPlotSeries>
#include <QBoxSet>
#include <QFontMetricsF>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QSet>
#include <QValueAxis>
#include <algorithm>
#include <cmath>
#include <functional>

#include "apfm/eval/statistics.h"
#include "apfm/eval/summary.h"
#include "panels/nice_ticks.h"
#include "theme.h"

namespace apfm::plotter {
namespace {

// Of the category's width, what the bars of all methods take together.
constexpr double kBarWidth = 0.8;

// Quartiles by linear interpolation between order statistics (type 7, as spreadsheets do).
double quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const double pos = q * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

QStringList methodNames(const eval::Summary& summary) {
  QStringList methods;
  for (const auto& m : summary.methods()) methods << QString::fromStdString(m.method);
  return methods;
}

std::vector<std::string> difficulties(const eval::Summary& summary) {
  std::vector<std::string> levels;
  for (const auto& g : summary.byDifficulty()) {
    if (std::find(levels.begin(), levels.end(), g.difficulty) == levels.end()) {
      levels.push_back(g.difficulty);
    }
  }
  return levels;
}

/// Ticks at multiples of a round step that cover [lo, hi], at least three of them, labelled
/// with as many decimals as the step needs.
void setRoundTicks(QValueAxis* axis, double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    lo = 0.0;
    hi = 1.0;
  }
  if (hi - lo < 1e-9 * std::max(1.0, std::abs(hi))) {
    const double pad = std::max(0.1 * std::abs(hi), 0.1);
    lo -= pad;
    hi += pad;
  }
  const double step = niceTickInterval(hi - lo, 5.0);
  const double min = std::floor(lo / step + 1e-9) * step;
  double max = std::ceil(hi / step - 1e-9) * step;
  if (max - min < (2.0 - 1e-9) * step) max = min + 2.0 * step;  // three ticks at least
  axis->setRange(min, max);
  axis->setTickType(QValueAxis::TicksDynamic);
  axis->setTickAnchor(min);
  axis->setTickInterval(step);
  int decimals = 0;
  while (decimals < 9) {
    const double scaled = step * std::pow(10.0, decimals);
    if (std::abs(scaled - std::round(scaled)) < 1e-6 * std::max(1.0, scaled)) break;
    ++decimals;
  }
  axis->setLabelFormat(QStringLiteral("%.%1f").arg(decimals));
}

/// The fonts, colours, grid, legend and title of `style` on `chart` and its axes.
void applyStyle(QChart* chart, const QString& title, const FigureStyle& style) {
  const Theme theme = style.chartTheme(Theme::light());
  chart->setAnimationOptions(QChart::NoAnimation);
  chart->setBackgroundBrush(theme.plot_background);
  chart->setPlotAreaBackgroundBrush(theme.plot_area);
  chart->setPlotAreaBackgroundVisible(true);
  chart->setTitleBrush(theme.text);
  QFont title_font(style.font_family);
  title_font.setPointSizeF(style.title_pt);
  title_font.setBold(true);
  chart->setTitleFont(title_font);
  chart->setTitle(style.titles ? title : QString());
  QLegend* legend = chart->legend();
  QFont legend_font(style.font_family);
  legend_font.setPointSizeF(style.legend_pt);
  legend->setFont(legend_font);
  legend->setLabelColor(theme.text);
  // A column beside the plot: Qt's one row above or below cuts the methods' names short in a
  // narrow figure (a paper's column), and the bars' colours need every name whole.
  legend->setAlignment(style.legend == FigureStyle::LegendPlace::Left ? Qt::AlignLeft
                                                                      : Qt::AlignRight);
  if (style.legend == FigureStyle::LegendPlace::None) legend->hide();
  for (QAbstractAxis* axis : chart->axes()) {
    QFont labels(style.font_family);
    labels.setPointSizeF(style.tick_pt);
    axis->setLabelsFont(labels);
    axis->setLabelsColor(theme.text);
    QFont axis_title(style.font_family);
    axis_title.setPointSizeF(style.label_pt);
    axis->setTitleFont(axis_title);
    axis->setTitleBrush(theme.text);
    QPen grid(theme.grid, 1.0);
    grid.setCosmetic(true);
    axis->setGridLinePen(grid);
    axis->setGridLineVisible(style.grid && qobject_cast<QValueAxis*>(axis) != nullptr);
    axis->setLinePenColor(theme.axis);
  }
}

/// The category labels upright while each fits its category's width, turned a quarter (reading
/// upwards) once they do not: Qt elides them ("lapl…") otherwise.
void turnLabelsThatDoNotFit(QChart* chart, QBarCategoryAxis* axis) {
  auto fit = [chart, axis] {
    const QFontMetricsF metrics(axis->labelsFont());
    double widest = 0.0;
    for (const QString& label : axis->categories()) {
      widest = std::max(widest, metrics.horizontalAdvance(label));
    }
    const double room = chart->plotArea().width() / std::max<qsizetype>(1, axis->count());
    const int angle = widest + 2.0 * metrics.height() <= room ? 0 : -90;  // Qt wants a margin
    if (axis->labelsAngle() != angle) axis->setLabelsAngle(angle);
  };
  QObject::connect(chart, &QChart::plotAreaChanged, axis, fit);
}

/// A 95% interval drawn over bar `set` of `sets` in category `category`: a vertical line with a
/// cap at each end, a series of its own that the legend does not list.
struct Interval {
  int category = 0;
  int set = 0;
  double low = 0.0;
  double high = 0.0;
};

void addIntervals(QChart* chart, QAbstractAxis* x, QAbstractAxis* y,
                  const std::vector<Interval>& intervals, int sets, const FigureStyle& style) {
  const double bar = kBarWidth / std::max(1, sets);
  const QColor ink = style.chartTheme(Theme::light()).text;
  for (const Interval& in : intervals) {
    if (!std::isfinite(in.low) || !std::isfinite(in.high)) continue;
    const double centre = in.category - kBarWidth / 2.0 + (in.set + 0.5) * bar;
    const double cap = 0.25 * bar;
    auto* line = new QLineSeries;
    line->append({{centre - cap, in.high},
                  {centre + cap, in.high},
                  {centre, in.high},
                  {centre, in.low},
                  {centre - cap, in.low},
                  {centre + cap, in.low}});
    QPen pen(ink, 1.0);
    pen.setCosmetic(true);
    line->setPen(pen);
    chart->addSeries(line);
    line->attachAxis(x);
    line->attachAxis(y);
    for (QLegendMarker* marker : chart->legend()->markers(line)) marker->setVisible(false);
  }
}

/// Bars of one value per method (the sets, coloured by method) and category, with intervals.
/// `value(method, category)` gives the bar and its interval.
QChart* makeBarChart(const QStringList& methods, const QStringList& categories,
                     const std::function<eval::MeanInterval(int, int)>& value, double top,
                     const QString& title, const QString& axis_title, const FigureStyle& style) {
  auto* chart = new QChart;
  auto* series = new QBarSeries;
  series->setBarWidth(kBarWidth);
  std::vector<Interval> intervals;
  double high = top;
  for (int m = 0; m < methods.size(); ++m) {
    auto* set = new QBarSet(methods[m]);
    set->setColor(Theme::runColour(m));
    set->setBorderColor(Theme::runColour(m));
    for (int c = 0; c < categories.size(); ++c) {
      const eval::MeanInterval v = value(m, c);
      *set << (std::isfinite(v.mean) ? v.mean : 0.0);
      intervals.push_back({c, m, v.low, v.high});
      if (std::isfinite(v.high)) high = std::max(high, v.high);
    }
    series->append(set);
  }
  chart->addSeries(series);
  auto* x = new QBarCategoryAxis;
  x->append(categories);
  auto* y = new QValueAxis;
  y->setTitleText(axis_title);
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  series->attachAxis(x);
  series->attachAxis(y);
  setRoundTicks(y, 0.0, high);
  addIntervals(chart, x, y, intervals, static_cast<int>(methods.size()), style);
  applyStyle(chart, title, style);
  turnLabelsThatDoNotFit(chart, x);
  return chart;
}

QChart* makeScoreChart(const std::vector<eval::RunMetrics>& rows, const FigureStyle& style) {
  const eval::Summary summary(rows);
  const QStringList methods = methodNames(summary);
  const std::vector<std::string> levels = difficulties(summary);
  QStringList categories;
  for (const auto& level : levels) categories << QString::fromStdString(level);
  if (levels.empty()) {
    QSet<QString> worlds;
    for (const auto& r : rows) worlds.insert(QString::fromStdString(r.room));
    categories << (worlds.size() == 1 ? QObject::tr("1 world")
                                      : QObject::tr("%1 worlds").arg(worlds.size()));
  }
  auto value = [&](int m, int c) {
    std::vector<double> scores;
    for (const auto& r : rows) {
      if (r.method == methods[m].toStdString() && r.score &&
          (levels.empty() || r.difficulty == levels[static_cast<std::size_t>(c)])) {
        scores.push_back(*r.score);
      }
    }
    return eval::meanInterval(scores);
  };
  return makeBarChart(methods, categories, value, 0.0, QObject::tr("Mean score (95% CI)"),
                      QObject::tr("mean score"), style);
}

QChart* makeOutcomeChart(const std::vector<eval::RunMetrics>& rows, const FigureStyle& style) {
  const eval::Summary summary(rows);
  const bool timed = std::any_of(rows.begin(), rows.end(),
                                 [](const eval::RunMetrics& r) { return r.score.has_value(); });
  const QStringList categories = {QObject::tr("success"), QObject::tr("collision"),
                                  timed ? QObject::tr("timeout") : QObject::tr("stuck")};
  auto value = [&](int m, int c) {
    const eval::GroupSummary& g = summary.methods()[static_cast<std::size_t>(m)];
    const eval::Proportion& p = c == 0   ? g.success
                                : c == 1 ? g.collision
                                : timed  ? g.timeout
                                         : g.stuck;
    return eval::MeanInterval{100.0 * p.rate, 100.0 * p.low, 100.0 * p.high};
  };
  QChart* chart = makeBarChart(methodNames(summary), categories, value, 100.0,
                               QObject::tr("Outcomes (95% CI)"), QObject::tr("runs (%)"), style);
  return chart;
}

QChart* makeSuccessChart(const std::vector<eval::RunMetrics>& rows, const FigureStyle& style) {
  const eval::Summary summary(rows);
  const std::vector<std::string> levels = difficulties(summary);
  QStringList categories;
  for (const auto& level : levels) categories << QString::fromStdString(level);
  auto value = [&](int m, int c) {
    for (const auto& g : summary.byDifficulty()) {
      if (g.method == summary.methods()[static_cast<std::size_t>(m)].method &&
          g.difficulty == levels[static_cast<std::size_t>(c)]) {
        return eval::MeanInterval{100.0 * g.success.rate, 100.0 * g.success.low,
                                  100.0 * g.success.high};
      }
    }
    return eval::MeanInterval{NAN, NAN, NAN};
  };
  return makeBarChart(methodNames(summary), categories, value, 100.0,
                      QObject::tr("Success by difficulty (95% CI)"), QObject::tr("success (%)"),
                      style);
}

QChart* makeDistributionChart(const std::vector<eval::RunMetrics>& rows, const QString& title,
                              const QString& axis_title, double eval::RunMetrics::*figure,
                              bool reached_only, const FigureStyle& style) {
  auto* chart = new QChart;
  const eval::Summary summary(rows);  // for the order of the methods
  auto* series = new QBoxPlotSeries;
  QStringList methods;
  double lo = INFINITY, hi = -INFINITY;
  int index = 0;
  for (const auto& m : summary.methods()) {
    std::vector<double> values;
    for (const auto& r : rows) {
      const double v = r.*figure;
      if (r.method == m.method && (!reached_only || r.status == "reached") && std::isfinite(v)) {
        values.push_back(v);
      }
    }
    std::sort(values.begin(), values.end());
    methods << QString::fromStdString(m.method);
    auto* box = new QBoxSet(QString::fromStdString(m.method));
    QColor fill = Theme::runColour(index++);
    box->setPen(QPen(fill.darker(150), 1.0));
    fill.setAlphaF(0.6);
    box->setBrush(fill);
    if (!values.empty()) {
      box->setValue(QBoxSet::LowerExtreme, values.front());
      box->setValue(QBoxSet::LowerQuartile, quantile(values, 0.25));
      box->setValue(QBoxSet::Median, quantile(values, 0.5));
      box->setValue(QBoxSet::UpperQuartile, quantile(values, 0.75));
      box->setValue(QBoxSet::UpperExtreme, values.back());
      lo = std::min(lo, values.front());
      hi = std::max(hi, values.back());
    }
    series->append(box);
  }
  chart->addSeries(series);
  auto* x = new QBarCategoryAxis;
  x->append(methods);
  auto* y = new QValueAxis;
  y->setTitleText(axis_title);
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  series->attachAxis(x);
  series->attachAxis(y);
  setRoundTicks(y, std::isfinite(lo) ? lo : 0.0, std::isfinite(hi) ? hi : 1.0);
  applyStyle(chart, title, style);
  turnLabelsThatDoNotFit(chart, x);
  chart->legend()->hide();  // the axis names the methods
  return chart;
}

}  // namespace

QStringList resultsChartNames(const std::vector<eval::RunMetrics>& rows) {
  QStringList names;
  if (std::any_of(rows.begin(), rows.end(),
                  [](const eval::RunMetrics& r) { return r.score.has_value(); })) {
    names << QStringLiteral("score");
  }
  names << QStringLiteral("outcomes");
  if (std::any_of(rows.begin(), rows.end(),
                  [](const eval::RunMetrics& r) { return !r.difficulty.empty(); })) {
    names << QStringLiteral("success");
  }
  names << QStringLiteral("path_efficiency") << QStringLiteral("min_clearance");
  return names;
}

QChart* makeResultsChart(const QString& name, const std::vector<eval::RunMetrics>& rows,
                         const FigureStyle& style) {
  if (name == QLatin1String("score")) return makeScoreChart(rows, style);
  if (name == QLatin1String("outcomes")) return makeOutcomeChart(rows, style);
  if (name == QLatin1String("success")) return makeSuccessChart(rows, style);
  if (name == QLatin1String("path_efficiency")) {
    return makeDistributionChart(rows, QObject::tr("Path efficiency (reached)"),
                                 QObject::tr("path efficiency"), &eval::RunMetrics::path_efficiency,
                                 true, style);
  }
  return makeDistributionChart(rows, QObject::tr("Minimum clearance"), QObject::tr("clearance (m)"),
                               &eval::RunMetrics::min_clearance_m, false, style);
}

}  // namespace apfm::plotter
