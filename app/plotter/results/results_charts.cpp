#include "results/results_charts.h"

#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QBoxPlotSeries>
#include <QBoxSet>
#include <QValueAxis>
#include <algorithm>
#include <cmath>
#include <map>

namespace apfm::plotter {
namespace {

// Quartiles by linear interpolation between order statistics (type 7, as spreadsheets do).
double quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const double pos = q * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace

QChart* makeSuccessChart(const eval::Summary& summary) {
  auto* chart = new QChart;
  chart->setTitle(QObject::tr("Success rate per method and difficulty"));
  chart->setAnimationOptions(QChart::NoAnimation);
  QStringList methods;
  for (const auto& m : summary.methods()) methods << QString::fromStdString(m.method);
  // One bar set per difficulty, and "all" when no run has one.
  std::vector<std::string> levels;
  for (const auto& g : summary.byDifficulty()) {
    if (std::find(levels.begin(), levels.end(), g.difficulty) == levels.end())
      levels.push_back(g.difficulty);
  }
  auto* series = new QBarSeries;
  auto addSet = [&](const QString& label, auto rateOf) {
    auto* set = new QBarSet(label);
    for (const auto& m : summary.methods()) *set << rateOf(m.method);
    series->append(set);
  };
  if (levels.empty()) {
    addSet(QObject::tr("all"), [&](const std::string& method) {
      for (const auto& m : summary.methods()) {
        if (m.method == method) return 100.0 * m.success.rate;
      }
      return 0.0;
    });
  }
  for (const auto& level : levels) {
    addSet(QString::fromStdString(level), [&](const std::string& method) {
      for (const auto& g : summary.byDifficulty()) {
        if (g.method == method && g.difficulty == level) return 100.0 * g.success.rate;
      }
      return 0.0;
    });
  }
  chart->addSeries(series);
  auto* x = new QBarCategoryAxis;
  x->append(methods);
  auto* y = new QValueAxis;
  y->setRange(0, 100);
  y->setTitleText(QObject::tr("success (%)"));
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  series->attachAxis(x);
  series->attachAxis(y);
  return chart;
}

QChart* makeDistributionChart(const std::vector<eval::RunMetrics>& rows, const QString& title,
                              const QString& axis_title, double eval::RunMetrics::*figure,
                              bool reached_only) {
  auto* chart = new QChart;
  chart->setTitle(title);
  chart->setAnimationOptions(QChart::NoAnimation);
  chart->legend()->hide();
  const eval::Summary summary(rows);  // for the order of the methods
  auto* series = new QBoxPlotSeries;
  QStringList methods;
  double lo = INFINITY, hi = -INFINITY;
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
  if (std::isfinite(lo)) y->setRange(lo - 0.05 * (hi - lo + 1e-9), hi + 0.05 * (hi - lo + 1e-9));
  y->setTitleText(axis_title);
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  series->attachAxis(x);
  series->attachAxis(y);
  return chart;
}

}  // namespace apfm::plotter
