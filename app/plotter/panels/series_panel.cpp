#include "panels/series_panel.h"

#include <QAction>
#include <QChart>
#include <QChartView>
#include <QFontMetricsF>
#include <QLegend>
#include <QLineSeries>
#include <QScrollArea>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>
#include <cmath>
#include <utility>

#include "frame_matching.h"
#include "panels/chart_interaction.h"
#include "panels/chart_legend.h"
#include "panels/line_envelope.h"
#include "panels/nice_ticks.h"
#include "run_model.h"

namespace apfm::plotter {

namespace {

// More buckets than a chart's pixels: at any window width a line looks as with every frame.
constexpr int kLineBuckets = 2048;
// The ticks a value axis has at most: a chart's least height holds their labels (restyle).
constexpr int kMostValueTicks = 4;
// A display frame (ms): a shown panel takes the batches appended in one at most this often (each
// range change lays an axis's labels out again).
constexpr qint64 kFrameMs = 16;

struct MetricInfo {
  const char* button;
  const char* axis;
  bool shown;
};

// The toolbar's names and the charts' axis titles, in Metric order.
constexpr MetricInfo kInfo[] = {
    {QT_TRANSLATE_NOOP("SeriesPanel", "Safe direction"),
     QT_TRANSLATE_NOOP("SeriesPanel", "safe direction (deg)"), true},
    {QT_TRANSLATE_NOOP("SeriesPanel", "Nearest range"),
     QT_TRANSLATE_NOOP("SeriesPanel", "nearest range (m)"), true},
    {QT_TRANSLATE_NOOP("SeriesPanel", "Obstacles"),
     QT_TRANSLATE_NOOP("SeriesPanel", "obstacles (count)"), false},
    {QT_TRANSLATE_NOOP("SeriesPanel", "Peak repulsive"),
     QT_TRANSLATE_NOOP("SeriesPanel", "peak repulsive (magnitude)"), false},
    {QT_TRANSLATE_NOOP("SeriesPanel", "Clearance"),
     QT_TRANSLATE_NOOP("SeriesPanel", "clearance (m)"), true},
    {QT_TRANSLATE_NOOP("SeriesPanel", "Turn rate"),
     QT_TRANSLATE_NOOP("SeriesPanel", "turn rate (deg/s)"), false},
    {QT_TRANSLATE_NOOP("SeriesPanel", "Debug"),
     QT_TRANSLATE_NOOP("SeriesPanel", "method's debug values"), false},
};

std::optional<double> valueOf(const FrameFacts& f, int metric) {
  switch (metric) {
    case SeriesPanel::SafeAngle:
      return f.safe_angle_deg;
    case SeriesPanel::MinRange:
      return f.min_range_m;
    case SeriesPanel::Obstacles:
      return f.obstacles;
    case SeriesPanel::RepulsivePeak:
      return f.repulsive_peak;
    case SeriesPanel::Clearance:
      return f.clearance_m;
    default:
      return f.safe_rate;
  }
}

/// Whether every frame of `run` has a time, in order: its series can be drawn against seconds.
bool hasTimes(const apfm::Run& run) {
  if (run.frames.empty()) return false;
  double last = -INFINITY;
  for (const apfm::Frame& f : run.frames) {
    if (!f.time_s || !std::isfinite(*f.time_s) || *f.time_s < last) return false;
    last = *f.time_s;
  }
  return true;
}

/// [min, max] of the values with a little room, never empty.
std::pair<double, double> paddedRange(double low, double high) {
  if (!(low <= high)) return {0.0, 1.0};
  if (high - low < 1e-9) return {low - 1.0, high + 1.0};
  const double pad = 0.06 * (high - low);
  return {low - pad, high + pad};
}

}  // namespace

SeriesPanel::SeriesPanel(RunModel* model, QWidget* parent)
    : ChartPanel(model, tr("Series"), parent) {
  auto* column = new QWidget(this);
  auto* layout = new QVBoxLayout(column);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  for (int m = 0; m < kMetrics; ++m) {
    MetricChart& c = charts_[static_cast<std::size_t>(m)];
    auto* chart = new QChart;
    chart->legend()->hide();
    chart->setMargins(QMargins(4, 0, 4, 0));
    // The charts are short: the metric's name is the title, the axes carry only numbers.
    chart->setTitle(tr(kInfo[m].axis));
    c.x_axis = new QValueAxis;
    // Whole frames: "%.0f" gains decimals only for steps that need them (ChartPanel::setTicks).
    c.x_axis->setLabelFormat(QStringLiteral("%.0f"));
    c.x_axis->setTitleText(tr("frame"));  // or seconds: chooseXUnit
    c.x_axis->setTitleVisible(false);
    c.y_axis = new QValueAxis;
    c.y_axis->setTitleText(tr(kInfo[m].axis));
    c.y_axis->setTitleVisible(false);
    c.y_axis->setLabelFormat(QStringLiteral("%.3g"));
    chart->addAxis(c.x_axis, Qt::AlignBottom);
    chart->addAxis(c.y_axis, Qt::AlignLeft);
    c.cursor = new QLineSeries;
    chart->addSeries(c.cursor);
    c.cursor->attachAxis(c.x_axis);
    c.cursor->attachAxis(c.y_axis);
    c.view = makeChartView(chart, column);
    ChartInteraction* interaction = interactionOf(c.view);
    interaction->setClickMoves(true);
    connect(interaction, &ChartInteraction::clickedAt, this,
            [this](double x) { this->model()->setCurrentIndex(frameAt(x)); });
    // Zoomed into a run longer than the line's envelope: the frames in view in more detail.
    connect(c.x_axis, &QValueAxis::rangeChanged, this, [this, m, interaction] {
      if (interaction->isZoomed() && this->model()->frameCount() > 2 * kLineBuckets) fillChart(m);
    });
    layout->addWidget(c.view);

    c.toggle = toolBar()->addAction(tr(kInfo[m].button));
    c.toggle->setCheckable(true);
    c.toggle->setChecked(kInfo[m].shown);
    c.toggle->setToolTip(tr("Show or hide the %1 over time").arg(tr(kInfo[m].button).toLower()));
    c.view->setVisible(kInfo[m].shown);
    connect(c.toggle, &QAction::toggled, this, [this, m](bool on) { setMetricVisible(m, on); });
  }
  // Each chart keeps the height its title and ticks need; more charts than the dock holds
  // scroll rather than squeeze each to one tick.
  auto* scroll = new QScrollArea(this);
  scroll->setWidget(column);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  setCurrentChart(addPage(scroll));
  update_timer_ = new QTimer(this);
  update_timer_->setSingleShot(true);
  connect(update_timer_, &QTimer::timeout, this, &SeriesPanel::updateLines);
  restyle();
  showRun();
  showComparison();
}

void SeriesPanel::setMetricVisible(int metric, bool visible) {
  if (metric < 0 || metric >= kMetrics) return;
  MetricChart& c = charts_[static_cast<std::size_t>(metric)];
  // Shown again after frames came while it was hidden: its line catches up first.
  if (visible && c.stale) {
    fillChart(metric);
    showFrame();
  }
  // A quantity no run has (the clearance without a room) gets no chart at all.
  c.view->setVisible(visible && c.has_values);
  if (c.toggle->isChecked() != visible) c.toggle->setChecked(visible);
  updateFrameTitles();
}

void SeriesPanel::updateFrameTitles() {
  // The frame axis is named once, under the lowest chart shown.
  int lowest = -1;
  for (int m = 0; m < kMetrics; ++m) {
    if (charts_[static_cast<std::size_t>(m)].view->isVisibleTo(this)) lowest = m;
  }
  // The charts share the frame axis, stacked: its numbers under the lowest chart only, as
  // stacked plots do, which leaves the others their height for the values.
  for (int m = 0; m < kMetrics; ++m) {
    QValueAxis* x = charts_[static_cast<std::size_t>(m)].x_axis;
    if (x->isTitleVisible() != (m == lowest)) x->setTitleVisible(m == lowest);
    if (x->labelsVisible() != (m == lowest)) x->setLabelsVisible(m == lowest);
    charts_[static_cast<std::size_t>(m)].view->setMinimumHeight(
        chart_height_ + legend_height_ + (m == lowest ? frame_axis_height_ : 0));
  }
}

QSize SeriesPanel::figureSize(const QSize& asked) const {
  int needed = 0;
  for (const MetricChart& c : charts_) {
    if (c.view->isVisibleTo(this)) needed += c.view->minimumHeight();
  }
  return QSize(asked.width(), std::max(asked.height(), needed));
}

bool SeriesPanel::isMetricVisible(int metric) const {
  return metric >= 0 && metric < kMetrics &&
         charts_[static_cast<std::size_t>(metric)].toggle->isChecked();
}

QChartView* SeriesPanel::metricView(int metric) const {
  return metric >= 0 && metric < kMetrics ? charts_[static_cast<std::size_t>(metric)].view
                                          : nullptr;
}

QLineSeries* SeriesPanel::runSeries(int metric, int run) const {
  if (metric < 0 || metric >= kMetrics) return nullptr;
  return charts_[static_cast<std::size_t>(metric)].runs.value(run);
}

QLineSeries* SeriesPanel::cursorSeries(int metric) const {
  return metric >= 0 && metric < kMetrics ? charts_[static_cast<std::size_t>(metric)].cursor
                                          : nullptr;
}

const RunFacts& SeriesPanel::factsOf(std::size_t run) const {
  // The model measured every run as it came (the main run's facts, each compared run's).
  return run == 0 ? model()->facts() : model()->comparisons()[run - 1].facts;
}

void SeriesPanel::chooseXUnit() {
  const RunModel& m = *model();
  // Seconds only when every run has times: a run without them has no place on a time axis.
  bool seconds = !m.isEmpty() && hasTimes(m.run());
  for (const ComparedRun& other : m.comparisons()) seconds = seconds && hasTimes(other.run);
  x_in_seconds_ = seconds;
  const QString title = seconds ? tr("time (s)") : tr("frame");
  for (MetricChart& c : charts_) {
    if (c.x_axis->titleText() != title) c.x_axis->setTitleText(title);
  }
}

double SeriesPanel::xOfFrame(int index) const {
  if (!x_in_seconds_) return index;
  const auto& frames = model()->run().frames;
  if (frames.empty()) return 0.0;
  const auto at =
      static_cast<std::size_t>(std::clamp(index, 0, static_cast<int>(frames.size()) - 1));
  return frames[at].time_s.value_or(0.0);
}

int SeriesPanel::frameAt(double x) const {
  const int count = model()->frameCount();
  if (count <= 0) return 0;
  if (!x_in_seconds_) return std::clamp(static_cast<int>(std::lround(x)), 0, count - 1);
  // The times are in order (hasTimes): the frame whose time is nearest x.
  const auto& frames = model()->run().frames;
  const auto after =
      std::lower_bound(frames.begin(), frames.end(), x,
                       [](const apfm::Frame& f, double t) { return f.time_s.value_or(0.0) < t; });
  int index = static_cast<int>(after - frames.begin());
  if (index >= count) return count - 1;
  if (index > 0 && x - *frames[static_cast<std::size_t>(index) - 1].time_s <
                       *frames[static_cast<std::size_t>(index)].time_s - x) {
    --index;
  }
  return index;
}

std::pair<double, double> SeriesPanel::xRange() const {
  const int last = std::max(0, model()->frameCount() - 1);
  // The whole run, or the recent span's frames while a robot is followed.
  const double low = xOfFrame(std::min(firstShownFrame(), last));
  const double high = xOfFrame(last);
  // A run of one frame (or of one instant) still gets an axis of some width.
  return {low, high > low ? high : low + 1.0};
}

void SeriesPanel::fillLines() {
  chooseXUnit();
  for (int metric = 0; metric < kMetrics; ++metric) fillChart(metric);
  updateFrameTitles();
  const int count = model()->frameCount();
  filled_first_ = std::min(firstShownFrame(), std::max(0, count - 1));
  filled_count_ = count;
}

bool SeriesPanel::heldBack() const { return !isOnScreen() && window()->isVisible(); }

void SeriesPanel::refill() {
  lines_stale_ = true;
  full_refill_ = true;
  if (!heldBack()) updateLines();
}

void SeriesPanel::updateLines() {
  update_timer_->stop();
  if (!lines_stale_) return;
  lines_stale_ = false;
  if (std::exchange(full_refill_, false) || !appendLines()) fillLines();
  since_update_.start();
  placeCursors();
}

void SeriesPanel::showEvent(QShowEvent* event) {
  ChartPanel::showEvent(event);
  cameOnScreen();
}

void SeriesPanel::cameOnScreen() {
  // What came while another tab was on top, and the frame shown meanwhile.
  updateLines();
  placeCursors();
}

bool SeriesPanel::appendLines() {
  const RunModel& m = *model();
  const int count = m.frameCount();
  if (m.runCount() != 1 || filled_count_ <= 0 || count < filled_count_) return false;
  const bool was_seconds = x_in_seconds_;
  chooseXUnit();
  if (x_in_seconds_ != was_seconds) return false;
  const RunFacts& facts = factsOf(0);
  const std::vector<FrameFacts>& frames = facts.frames;
  if (static_cast<int>(frames.size()) != count) return false;
  const int first = std::min(firstShownFrame(), count - 1);
  if (first < filled_first_) return false;
  // A method's debug values are a line per name, in the order the frames give them.
  if (!charts_[Debug].runs.isEmpty()) return false;
  for (int i = filled_count_; i < count; ++i) {
    if (!frames[static_cast<std::size_t>(i)].debug.empty()) return false;
  }
  for (int metric = 0; metric < Debug; ++metric) {
    const MetricChart& c = charts_[static_cast<std::size_t>(metric)];
    if (c.runs.size() != 1 || interactionOf(c.view)->isZoomed()) return false;
  }
  const auto pointAt = [&](int i, int metric) -> std::optional<QPointF> {
    const FrameFacts& f = frames[static_cast<std::size_t>(i)];
    const auto value = valueOf(f, metric);
    if (!value || !std::isfinite(*value)) return std::nullopt;
    // As fillChart places them: at the frame's time on a time axis, else at its index.
    return QPointF(x_in_seconds_ ? f.time_s.value_or(0.0) : static_cast<double>(i), *value);
  };
  for (int metric = 0; metric < Debug; ++metric) {
    MetricChart& c = charts_[static_cast<std::size_t>(metric)];
    double low = INFINITY;
    double high = -INFINITY;
    for (int i = first; i < count; ++i) {
      if (const auto p = pointAt(i, metric)) {
        low = std::min(low, p->y());
        high = std::max(high, p->y());
      }
    }
    const bool has_values = low <= high && (metric != Clearance || facts.has_room);
    if (!c.toggle->isChecked()) {
      // Not on screen: its line catches up when its toggle shows it (setMetricVisible).
      c.stale = true;
      noteValues(metric, has_values);
      continue;
    }
    if (!c.raw || c.stale) {
      fillChart(metric);
      continue;
    }
    // The line must still hold the frames' values (a frame solved again since: filled anew).
    QLineSeries* line = c.runs.front();
    qsizetype drop = 0;
    bool same = true;
    {
      // Let go before the line changes: a copy still shared would make it copy its points.
      const QList<QPointF> held = line->points();
      qsizetype at = 0;
      for (int i = filled_first_; i < filled_count_ && same; ++i) {
        const auto p = pointAt(i, metric);
        if (!p) continue;
        same = at < held.size() && held[at].x() == p->x() && held[at].y() == p->y();
        ++at;
        if (i < first) ++drop;
      }
      same = same && at == held.size();
    }
    QList<QPointF> added;
    for (int i = filled_count_; i < count; ++i) {
      if (const auto p = pointAt(i, metric)) added.append(*p);
    }
    // Past the envelope's size the line is the envelope over the new span: filled anew.
    if (!same || line->count() - drop + added.size() > 2 * kLineBuckets) {
      fillChart(metric);
      continue;
    }
    if (drop > 0) line->removePoints(0, static_cast<int>(drop));
    if (!added.isEmpty()) line->append(added);
    setChartAxes(metric, low, high);
    noteValues(metric, has_values);
  }
  MetricChart& debug = charts_[Debug];
  if (debug.toggle->isChecked()) {
    const auto [x_min, x_max] = xRange();
    if (debug.x_axis->min() != x_min || debug.x_axis->max() != x_max) {
      debug.x_axis->setRange(x_min, x_max);
    }
  } else {
    debug.stale = true;
  }
  filled_first_ = first;
  filled_count_ = count;
  return true;
}

void SeriesPanel::setLineCount(MetricChart& c, qsizetype count) {
  QChart* chart = c.view->chart();
  while (c.runs.size() > count) dropOffThread(chart, c.runs.takeLast());
  while (c.runs.size() < count) {
    // Drawn off the GUI thread: Qt Charts strokes a line in the chart whole (its hover
    // outline) at every change of its points or axes, which a live run does many times a second.
    auto* line = new QLineSeries;
    drawOffThread(chart, line, c.x_axis, c.y_axis);
    c.runs.append(line);
  }
}

void SeriesPanel::fillDebugChart() {
  const RunFacts& facts = factsOf(0);
  MetricChart& c = charts_[Debug];
  c.stale = false;
  QChart* chart = c.view->chart();
  // The names in the order the frames first give them.
  std::vector<std::string> names;
  for (const FrameFacts& f : facts.frames) {
    for (const auto& [name, v] : f.debug) {
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
  }
  const auto wanted = static_cast<qsizetype>(names.size());
  setLineCount(c, wanted);
  double low = INFINITY, high = -INFINITY;
  const int count = static_cast<int>(facts.frames.size());
  const auto [x_min, x_max] = xRange();
  const int first = std::min(firstShownFrame(), std::max(0, count - 1));
  for (qsizetype n = 0; n < wanted; ++n) {
    QList<QPointF> points;
    for (int i = first; i < count; ++i) {
      for (const auto& [name, v] : facts.frames[static_cast<std::size_t>(i)].debug) {
        if (name != names[static_cast<std::size_t>(n)] || !std::isfinite(v)) continue;
        points.append(QPointF(xOfFrame(i), v));
        low = std::min(low, v);
        high = std::max(high, v);
      }
    }
    c.runs[n]->setName(QString::fromStdString(names[static_cast<std::size_t>(n)]));
    c.runs[n]->setPen(QPen(Theme::runColour(static_cast<int>(n)), 1.5));
    c.runs[n]->replace(lineEnvelope(points, x_min, x_max, kLineBuckets));
  }
  chart->legend()->setVisible(wanted > 0);
  const auto [y_min, y_max] = paddedRange(low, high);
  c.y_axis->setRange(y_min, y_max);
  c.x_axis->setRange(x_min, x_max);
  // A run that reports values shows them; one that does not keeps the chart as the user set it.
  if (wanted > 0 && !c.toggle->isChecked()) setMetricVisible(Debug, true);
}

void SeriesPanel::fillChart(int metric) {
  if (metric == Debug) {
    fillDebugChart();
    return;
  }
  const RunModel& m = *model();
  const int count = m.frameCount();
  const auto [x_min, x_max] = xRange();
  const auto run_count = static_cast<std::size_t>(m.runCount());
  bool any_room = false;
  for (std::size_t r = 0; r < run_count; ++r) any_room = any_room || factsOf(r).has_room;
  MetricChart& c = charts_[static_cast<std::size_t>(metric)];
  c.stale = false;
  QChart* chart = c.view->chart();
  const bool zoomed = interactionOf(c.view)->isZoomed();
  const auto runs = static_cast<qsizetype>(run_count);
  setLineCount(c, runs);
  double low = INFINITY;
  double high = -INFINITY;
  // The frames shown: all, or the recent span's (a robot followed).
  const int first = std::min(firstShownFrame(), std::max(0, count - 1));
  for (qsizetype r = 0; r < runs; ++r) {
    const RunFacts& facts = factsOf(static_cast<std::size_t>(r));
    const apfm::Run* other =
        r == 0 ? nullptr : &m.comparisons()[static_cast<std::size_t>(r - 1)].run;
    const bool by_index = r == 0 || m.comparisons()[static_cast<std::size_t>(r - 1)].by_index;
    QList<QPointF> points;
    points.reserve(count);
    const auto add = [&](double x, const FrameFacts& f) {
      const auto value = valueOf(f, metric);
      if (!value || !std::isfinite(*value)) return;
      points.append(QPointF(x, *value));
      low = std::min(low, *value);
      high = std::max(high, *value);
    };
    if (x_in_seconds_) {
      // On a time axis every run is drawn at its own times, over the main run's span.
      for (const FrameFacts& f : facts.frames) {
        if (f.time_s && *f.time_s >= x_min && *f.time_s <= x_max) add(*f.time_s, f);
      }
    } else {
      for (int i = first; i < count; ++i) {
        const int at = other ? matchFrame(m.run(), i, *other, by_index) : i;
        if (at < 0 || at >= static_cast<int>(facts.frames.size())) continue;
        add(i, facts.frames[static_cast<std::size_t>(at)]);
      }
    }
    if (r == 0) c.raw = points.size() <= 2 * static_cast<qsizetype>(kLineBuckets);
    c.runs[r]->setName(m.runName(static_cast<int>(r)));
    c.runs[r]->setPen(QPen(m.runColour(static_cast<int>(r)), r == 0 ? 1.8 : 1.5));
    // What the plot's width can show of a long run, over the frames in view when zoomed.
    c.runs[r]->replace(zoomed ? lineEnvelope(points, c.x_axis->min(), c.x_axis->max(), kLineBuckets)
                              : lineEnvelope(points, x_min, x_max, kLineBuckets));
  }
  if (metric == SafeRate) {
    c.y_axis->setTitleText(model()->facts().rate_per_second ? tr("turn rate (deg/s)")
                                                            : tr("turn rate (deg/frame)"));
  }
  if (!zoomed) setChartAxes(metric, low, high);
  noteValues(metric, low <= high && (metric != Clearance || any_room));
  // Setting even the same title lays the chart out again.
  if (chart->title() != c.y_axis->titleText()) chart->setTitle(c.y_axis->titleText());
}

void SeriesPanel::setChartAxes(int metric, double low, double high) {
  MetricChart& c = charts_[static_cast<std::size_t>(metric)];
  const auto [x_min, x_max] = xRange();
  const auto [y_min, y_max] = paddedRange(low, high);
  // Three or four round ticks: a chart of the least height has room for no more labels (Qt
  // Charts elides every label of a value axis with more ticks than its height holds).
  double interval = niceTickInterval(y_max - y_min, 2.5);
  for (int widen = 0; widen < 4; ++widen) {
    const double ticks =
        std::ceil(y_max / interval - 1e-9) - std::floor(y_min / interval + 1e-9) + 1.0;
    if (ticks <= kMostValueTicks) break;
    interval = niceTickInterval(y_max - y_min, 2.5 / (widen + 2.0));
  }
  setNiceSpan(c.y_axis, y_min, y_max, (y_max - y_min) / interval);
  // The run starts and ends at its first and last frame: no empty stretch either side (the
  // ticks stay at their round values).
  setExactSpan(c.x_axis, x_min, x_max, 5.0);
}

void SeriesPanel::noteValues(int metric, bool has_values) {
  MetricChart& c = charts_[static_cast<std::size_t>(metric)];
  if (has_values != c.has_values) {
    c.has_values = has_values;
    c.toggle->setEnabled(has_values);
    c.toggle->setToolTip(
        has_values ? tr("Show or hide the %1 over time").arg(tr(kInfo[metric].button).toLower())
                   : tr("No run here has the %1 (a room, scans or times)")
                         .arg(tr(kInfo[metric].button).toLower()));
    setMetricVisible(metric, c.toggle->isChecked());
  }
}

void SeriesPanel::showRun() { refill(); }

void SeriesPanel::setRecentSpanS(double seconds) {
  const double span = seconds > 0.0 ? seconds : 0.0;
  if (span == recent_span_s_) return;
  recent_span_s_ = span;
  refill();
  showFrame();
}

int SeriesPanel::firstShownFrame() const {
  const std::vector<FrameFacts>& frames = factsOf(0).frames;
  if (recent_span_s_ <= 0.0 || frames.empty() || !frames.back().time_s) return 0;
  const double from = *frames.back().time_s - recent_span_s_;
  // Times grow frame by frame (a robot's stamps): the first at or after `from`.
  const auto at = std::partition_point(frames.begin(), frames.end(), [from](const FrameFacts& f) {
    return !f.time_s || *f.time_s < from;
  });
  return static_cast<int>(at - frames.begin());
}

// The model has measured the new frames already.
void SeriesPanel::showAppended() {
  lines_stale_ = true;
  if (heldBack()) return;
  // Never shown (an export's panel, a test's): current at once.
  if (!isVisible()) {
    updateLines();
    return;
  }
  // On screen: however many batches come, one update a display frame.
  if (update_timer_->isActive()) return;
  const qint64 since = since_update_.isValid() ? since_update_.elapsed() : kFrameMs;
  update_timer_->start(static_cast<int>(std::max<qint64>(0, kFrameMs - since)));
}

void SeriesPanel::showComparison() {
  refill();
  showLegends();
}

void SeriesPanel::showLegends() {
  // The charts are the main run's unless runs are compared: then each names the runs in the
  // style's place (ChartLegend: Qt's own legend would list the unnamed cursor too). Beside the
  // plot the column takes width, not height.
  const bool compared = model()->runCount() > 1;
  const bool rows = figureStyle().legend == FigureStyle::LegendPlace::Top ||
                    figureStyle().legend == FigureStyle::LegendPlace::Bottom;
  const bool shown = figureStyle().legend != FigureStyle::LegendPlace::None;
  for (MetricChart& c : charts_) {
    QChart* chart = c.view->chart();
    chart->legend()->setVisible(false);
    if (ChartLegend* legend = legendOf(chart)) {
      legend->setVisible(compared && shown);
      legend->relayout();
    }
  }
  // The rows the legend will wrap onto at this width (as ChartLegend lays them out: a sample
  // of 2.2 lines, its label, 1.6 lines between entries), each 1.25 lines, and its margins.
  int height = 0;
  if (compared && rows) {
    QFont font(figureStyle().font_family);
    font.setPointSizeF(figureStyle().legend_pt);
    const QFontMetricsF metrics(font);
    const double room = std::max(200, width() - 12);
    int lines = 1;
    double x = 0.0;
    for (int r = 0; r < model()->runCount(); ++r) {
      const double entry = metrics.height() * 2.55 + metrics.horizontalAdvance(model()->runName(r));
      if (x > 0.0 && x + metrics.height() * 1.6 + entry > room) {
        ++lines;
        x = 0.0;
      } else if (x > 0.0) {
        x += metrics.height() * 1.6;
      }
      x += entry;
    }
    height = static_cast<int>(std::ceil(metrics.height() * 1.25 * lines + 2.0 + 12.0));
  }
  if (height != legend_height_) {
    legend_height_ = height;
    updateFrameTitles();
  }
}

void SeriesPanel::fitAxes() { refill(); }

void SeriesPanel::showFrame() {
  // Hidden: the cursor is placed when the panel is shown or drawn (updateLines).
  if (!heldBack()) placeCursors();
}

void SeriesPanel::placeCursors() {
  const int index = model()->currentIndex();
  for (MetricChart& c : charts_) {
    if (index < 0) {
      c.cursor->clear();
      continue;
    }
    const double x = xOfFrame(index);
    c.cursor->replace({QPointF(x, c.y_axis->min()), QPointF(x, c.y_axis->max())});
  }
}

void SeriesPanel::restyle() {
  styleCharts();
  showLegends();
  const FigureStyle& style = figureStyle();
  // The heights Qt Charts' layout needs not to elide a label. It keeps a margin around each
  // line of text (its text items') and pads each tick label, gives a value axis's label
  // 1/ticks of the chart's height, and a horizontal axis at most 40 % of the plot's and axes'
  // height (CartesianChartLayout), eliding what does not fit.
  const auto text_height = [this](double pt, bool bold) {
    QFont font(figureStyle().font_family);
    font.setPointSizeF(pt);
    font.setBold(bold);
    return QFontMetricsF(font).height() + 8.0;
  };
  const double per_tick = text_height(style.tick_pt, false) + 8.0;
  const double title = text_height(style.title_pt, true);
  const double x_axis =
      text_height(style.tick_pt, false) + text_height(style.label_pt, false) + 9.0;
  // The title, then a plot as tall as three steps between the four tick labels.
  chart_height_ = static_cast<int>(std::ceil(title + (kMostValueTicks - 1) * per_tick + 4.0));
  // The lowest chart also holds the shared x axis's numbers and title (updateFrameTitles).
  const double lowest =
      title + std::max((kMostValueTicks - 1) * per_tick + x_axis, x_axis / 0.4) + 4.0;
  frame_axis_height_ = static_cast<int>(std::ceil(lowest)) - chart_height_;
  updateFrameTitles();
  for (MetricChart& c : charts_) {
    c.cursor->setPen(QPen(theme().safe, 1.2, Qt::DashLine));
    if (&c == &charts_[Debug]) continue;  // a line per name, coloured as it is filled
    for (qsizetype r = 0; r < c.runs.size(); ++r) {
      c.runs[r]->setPen(QPen(model()->runColour(static_cast<int>(r)), r == 0 ? 1.8 : 1.5));
    }
  }
}

}  // namespace apfm::plotter
