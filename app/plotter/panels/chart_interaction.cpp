#include "panels/chart_interaction.h"

#include <QChart>
#include <QChartView>
#include <QLabel>
#include <QMouseEvent>
#include <QRegularExpression>
#include <QValueAxis>
#include <QWheelEvent>
#include <QXYSeries>
#include <cmath>

#include "panels/off_thread_series_item.h"

namespace apfm::plotter {

namespace {

/// The point of `series` nearest `x`, when one lies within `tolerance` of it.
std::optional<QPointF> nearestPoint(const QXYSeries& series, double x, double tolerance) {
  const QList<QPointF> points = series.points();
  std::optional<QPointF> best;
  for (const QPointF& p : points) {
    if (!std::isfinite(p.y())) continue;
    if (!best || std::abs(p.x() - x) < std::abs(best->x() - x)) best = p;
  }
  if (!best || std::abs(best->x() - x) > tolerance) return std::nullopt;
  return best;
}

/// Half the typical spacing of a series' points: closer than that, a point is "at" the mouse.
double halfSpacing(const QXYSeries& series) {
  const qsizetype n = series.count();
  if (n < 2) return 0.0;
  return 0.5 * std::abs(series.at(n - 1).x() - series.at(0).x()) / static_cast<double>(n - 1);
}

QString number(double value) { return QString::number(value, 'g', 4); }

/// An axis title split into its name and unit: "range (m)" is ("range", "m"), "angle (deg)"
/// ("angle", "°"), "turn (deg/s)" ("turn", "°/s"), "magnitude" ("magnitude", "").
struct Quantity {
  QString name;
  QString unit;
  bool whole = false;  ///< a count along the axis (frames): never "frame 12.37"

  explicit Quantity(const QString& title) {
    static const QRegularExpression with_unit(QStringLiteral("^(.*\\S)\\s*\\(([^()]+)\\)\\s*$"));
    const auto m = with_unit.match(title);
    name = m.hasMatch() ? m.captured(1) : title.trimmed();
    unit = m.hasMatch() ? m.captured(2).trimmed() : QString();
    if (unit == QLatin1String("deg") || unit.startsWith(QLatin1String("deg/"))) {
      unit.replace(0, 3, QStringLiteral("°"));
    }
    whole = unit.isEmpty() && (name.compare(QLatin1String("frame"), Qt::CaseInsensitive) == 0 ||
                               name.compare(QLatin1String("step"), Qt::CaseInsensitive) == 0);
  }

  /// `value` with the unit: "2.31 m", "-45°", "frame 12".
  QString format(double value) const {
    const QString text = whole ? QString::number(std::llround(value)) : number(value);
    if (unit.isEmpty()) return text;
    return unit.startsWith(QStringLiteral("°")) || unit == QLatin1String("%")
               ? text + unit
               : text + QLatin1Char(' ') + unit;
  }
};

}  // namespace

ChartInteraction::ChartInteraction(QChartView* view)
    : QObject(view),
      view_(view),
      viewport_(view->viewport()),
      label_(new QLabel(view->viewport())) {
  label_->setAttribute(Qt::WA_TransparentForMouseEvents);
  label_->setStyleSheet(
      QStringLiteral("QLabel { background: rgba(255, 255, 255, 225); color: black; border: 1px "
                     "solid #888; padding: 2px 4px; }"));
  label_->hide();
  view_->setMouseTracking(true);
  view_->viewport()->setMouseTracking(true);
  view_->viewport()->installEventFilter(this);
}

QString ChartInteraction::hoverText() const {
  return label_ && label_->isVisible() ? label_->text() : QString();
}

QValueAxis* ChartInteraction::axis(Qt::Orientation orientation) const {
  const QList<QAbstractAxis*> axes = view_->chart()->axes(orientation);
  return axes.isEmpty() ? nullptr : qobject_cast<QValueAxis*>(axes.front());
}

void ChartInteraction::rememberHome() {
  if (zoomed_) return;
  QValueAxis* x = axis(Qt::Horizontal);
  QValueAxis* y = axis(Qt::Vertical);
  if (!x || !y) return;
  home_x_min_ = x->min();
  home_x_max_ = x->max();
  home_y_min_ = y->min();
  home_y_max_ = y->max();
  zoomed_ = true;
}

void ChartInteraction::fit() {
  if (zoomed_) {
    if (QValueAxis* x = axis(Qt::Horizontal)) x->setRange(home_x_min_, home_x_max_);
    if (QValueAxis* y = axis(Qt::Vertical)) y->setRange(home_y_min_, home_y_max_);
  }
  zoomed_ = false;
  emit fitted();
}

void ChartInteraction::zoomAt(const QPoint& pos, double factor, bool x_axis, bool y_axis) {
  QChart* chart = view_->chart();
  const QPointF at = chart->mapToValue(view_->mapToScene(pos));
  rememberHome();
  if (QValueAxis* x = axis(Qt::Horizontal); x && x_axis) {
    x->setRange(at.x() + (x->min() - at.x()) / factor, at.x() + (x->max() - at.x()) / factor);
  }
  if (QValueAxis* y = axis(Qt::Vertical); y && y_axis) {
    y->setRange(at.y() + (y->min() - at.y()) / factor, at.y() + (y->max() - at.y()) / factor);
  }
}

void ChartInteraction::showReadOut(const QPoint& pos) {
  QChart* chart = view_->chart();
  const QPointF scene = view_->mapToScene(pos);
  QValueAxis* x_axis = axis(Qt::Horizontal);
  if (!x_axis || !chart->plotArea().contains(scene)) {
    label_->hide();
    return;
  }
  const double x = chart->mapToValue(scene).x();
  const double span_tolerance = 0.015 * (x_axis->max() - x_axis->min());
  const Quantity across(x_axis->titleText());
  QValueAxis* y_axis = axis(Qt::Vertical);
  const Quantity up(y_axis ? y_axis->titleText() : QString());
  QStringList lines{QStringLiteral("%1: %2").arg(across.name, across.format(x))};
  for (QAbstractSeries* abstract : OffThreadSeriesItem::listedSeries(chart)) {
    auto* series = qobject_cast<QXYSeries*>(abstract);
    if (!series || !series->isVisible() || series->name().isEmpty()) continue;
    const auto p = nearestPoint(*series, x, std::max(span_tolerance, halfSpacing(*series)));
    if (p) lines.append(QStringLiteral("%1: %2").arg(series->name(), up.format(p->y())));
  }
  label_->setText(lines.join(QLatin1Char('\n')));
  label_->adjustSize();
  // Beside the mouse, flipped inside the view near its right and bottom edges.
  QPoint place = pos + QPoint(14, 14);
  if (place.x() + label_->width() > view_->viewport()->width()) {
    place.setX(pos.x() - 14 - label_->width());
  }
  if (place.y() + label_->height() > view_->viewport()->height()) {
    place.setY(pos.y() - 14 - label_->height());
  }
  label_->move(place);
  label_->show();
  label_->raise();
}

bool ChartInteraction::eventFilter(QObject* watched, QEvent* event) {
  if (watched != viewport_ || !label_) return false;
  switch (event->type()) {
    case QEvent::MouseMove: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      const QPoint pos = mouse->position().toPoint();
      if (moving_cursor_) {
        emit clickedAt(view_->chart()->mapToValue(view_->mapToScene(pos)).x());
      } else if (pan_from_) {
        rememberHome();
        const QPoint delta = pos - *pan_from_;
        view_->chart()->scroll(-delta.x(), delta.y());
        pan_from_ = pos;
      }
      showReadOut(pos);
      return true;
    }
    case QEvent::MouseButtonPress: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      const QPoint pos = mouse->position().toPoint();
      if (click_moves_ && mouse->button() == Qt::LeftButton) {
        moving_cursor_ = true;
        emit clickedAt(view_->chart()->mapToValue(view_->mapToScene(pos)).x());
      } else if (mouse->button() == (click_moves_ ? Qt::RightButton : Qt::LeftButton)) {
        pan_from_ = pos;
      }
      return true;
    }
    case QEvent::MouseButtonRelease:
      pan_from_.reset();
      moving_cursor_ = false;
      return true;
    case QEvent::MouseButtonDblClick:
      fit();
      return true;
    case QEvent::Wheel: {
      auto* wheel = static_cast<QWheelEvent*>(event);
      // Some platforms turn Shift+wheel into a horizontal wheel.
      const int steps =
          wheel->angleDelta().y() != 0 ? wheel->angleDelta().y() : wheel->angleDelta().x();
      if (steps == 0) return true;
      const double factor = std::pow(1.2, steps / 120.0);
      const bool only_x = wheel->modifiers() & Qt::ShiftModifier;
      const bool only_y = wheel->modifiers() & Qt::ControlModifier;
      zoomAt(wheel->position().toPoint(), factor, !only_y, !only_x);
      showReadOut(wheel->position().toPoint());
      return true;
    }
    case QEvent::Leave:
      label_->hide();
      return false;
    default:
      return false;
  }
}

}  // namespace apfm::plotter
