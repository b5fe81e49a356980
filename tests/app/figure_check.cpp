#include "figure_check.h"

#include <QAreaSeries>
#include <QChart>
#include <QChartView>
#include <QFontMetricsF>
#include <QGraphicsScene>
#include <QGraphicsSimpleTextItem>
#include <QGraphicsTextItem>
#include <QGraphicsView>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QScatterSeries>
#include <QTextDocument>
#include <QValueAxis>
#include <cmath>

#include "panels/chart_legend.h"
#include "panels/off_thread_series_item.h"
#include "panels/panel.h"
#include "panels/room_panel.h"
#include "panels/room_view.h"

namespace apfm::plotter::figure_check {

namespace {

QString describe(const QRectF& r) {
  return QStringLiteral("(%1, %2, %3 x %4)")
      .arg(r.x(), 0, 'f', 1)
      .arg(r.y(), 0, 'f', 1)
      .arg(r.width(), 0, 'f', 1)
      .arg(r.height(), 0, 'f', 1);
}

/// Whether two boxes share more than a sliver (anti-aliasing touches are no overlap).
bool overlap(const QRectF& a, const QRectF& b) {
  const QRectF both = a.intersected(b);
  return both.width() > 1.0 && both.height() > 1.0;
}

/// Whether `step` is 1, 2, 2.5, 3, 5 or 6 times a power of ten (30 and 60 degrees are round).
bool roundStep(double step) {
  if (!(step > 0.0) || !std::isfinite(step)) return false;
  const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  for (double m : {1.0, 2.0, 2.5, 3.0, 5.0, 6.0, 10.0}) {
    if (std::abs(mantissa - m) < 1e-6 * m) return true;
  }
  return false;
}

bool shown(const QGraphicsItem* item) {
  for (const QGraphicsItem* i = item; i; i = i->parentItem()) {
    if (!i->isVisible() || i->opacity() <= 0.0) return false;
  }
  return true;
}

}  // namespace

QList<Text> viewTexts(const QGraphicsView& view) {
  QList<Text> out;
  const QTransform to_view = view.viewportTransform();
  for (const QGraphicsItem* item : view.scene()->items()) {
    if (!shown(item)) continue;
    QString text;
    QFont font;
    QRectF box;
    // The ink of a line of text: its glyphs' tight box on the first line's baseline (a line's
    // full height, leading and descent included, makes neighbouring tick labels touch).
    double left = 0.0;
    double top = 0.0;
    if (const auto* rich = dynamic_cast<const QGraphicsTextItem*>(item)) {
      text = rich->toPlainText();
      font = rich->font();
      left = top = rich->document()->documentMargin();
      box = rich->boundingRect().adjusted(left, top, -left, -top);
    } else if (const auto* simple = dynamic_cast<const QGraphicsSimpleTextItem*>(item)) {
      text = simple->text();
      font = simple->font();
      box = simple->boundingRect();
    } else {
      continue;
    }
    if (!text.contains(QLatin1Char('\n'))) {
      const QFontMetricsF metrics(font);
      box = metrics.tightBoundingRect(text).translated(left, top + metrics.ascent());
    }
    if (text.trimmed().isEmpty()) continue;
    out.append({text, font, item->deviceTransform(to_view).mapRect(box)});
  }
  return out;
}

QStringList checkTexts(const QList<Text>& texts, const QRectF& figure, const QString& family) {
  QStringList problems;
  const QRectF inside = figure.adjusted(-1.0, -1.0, 1.0, 1.0);
  for (qsizetype i = 0; i < texts.size(); ++i) {
    const Text& t = texts[i];
    if (!inside.contains(t.rect)) {
      problems << QStringLiteral("'%1' %2 outside the figure %3")
                      .arg(t.text, describe(t.rect), describe(figure));
    }
    if (t.text.contains(QChar(0x2026)) || t.text.contains(QLatin1String("..."))) {
      problems << QStringLiteral("'%1' is elided").arg(t.text);
    }
    if (!family.isEmpty() && t.font.family() != family) {
      problems
          << QStringLiteral("'%1' in %2, not the style's %3").arg(t.text, t.font.family(), family);
    }
    for (qsizetype j = i + 1; j < texts.size(); ++j) {
      if (overlap(t.rect, texts[j].rect)) {
        problems << QStringLiteral("'%1' %2 overlaps '%3' %4")
                        .arg(t.text, describe(t.rect), texts[j].text, describe(texts[j].rect));
      }
    }
  }
  return problems;
}

QStringList checkValueAxis(const QValueAxis& axis, const QString& where) {
  QStringList problems;
  if (!axis.isVisible() || !axis.labelsVisible()) return problems;
  const double min = axis.min();
  const double max = axis.max();
  QList<double> ticks;
  double step = 0.0;
  if (axis.tickType() == QValueAxis::TicksDynamic) {
    step = axis.tickInterval();
    const double anchor = axis.tickAnchor();
    if (step > 0.0 && (max - min) / step < 1000.0) {
      for (double t = anchor + std::ceil((min - anchor) / step - 1e-9) * step;
           t <= max + 1e-9 * step; t += step) {
        ticks.append(t);
      }
    }
  } else if (axis.tickCount() > 1) {
    step = (max - min) / (axis.tickCount() - 1);
    for (int i = 0; i < axis.tickCount(); ++i) ticks.append(min + i * step);
  }
  const QString name = QStringLiteral("%1 axis '%2'").arg(where, axis.titleText());
  if (ticks.size() < 3) {
    problems << QStringLiteral("%1 has %2 ticks over [%3, %4]")
                    .arg(name)
                    .arg(ticks.size())
                    .arg(min)
                    .arg(max);
  }
  if (!roundStep(step)) {
    problems << QStringLiteral("%1 ticks every %2, not a round step").arg(name).arg(step);
  } else {
    for (double t : ticks) {
      const double k = t / step;
      if (std::abs(k - std::round(k)) > 1e-6) {
        problems
            << QStringLiteral("%1 ticks at %2, not a multiple of %3").arg(name).arg(t).arg(step);
        break;
      }
    }
  }
  return problems;
}

QStringList checkChartView(QChartView& view, const QString& family) {
  QStringList problems;
  QChart* chart = view.chart();
  QList<Text> texts = viewTexts(view);
  // The wrapping legend paints its labels itself: its box is one text that nothing may cover.
  for (const QGraphicsItem* child : chart->childItems()) {
    const auto* legend = dynamic_cast<const ChartLegend*>(child);
    if (!legend || !shown(legend) || legend->boundingRect().height() <= 0.0) continue;
    QStringList labels;
    for (const QStringList& row : legend->rows()) labels << row;
    texts.append(
        {labels.join(QLatin1Char(' ')), QFont(family),
         legend->deviceTransform(view.viewportTransform()).mapRect(legend->boundingRect())});
  }
  // Point labels (the safe directions' values) are painted by their series: placed as Qt
  // places them, centred above the point with the baseline half a marker and 2 pixels up.
  for (QAbstractSeries* series : chart->series()) {
    auto* scatter = qobject_cast<QScatterSeries*>(series);
    if (!scatter || !scatter->isVisible() || scatter->opacity() <= 0.0 ||
        !scatter->pointLabelsVisible()) {
      continue;
    }
    const QFontMetricsF metrics(scatter->pointLabelsFont());
    for (const QPointF& point : scatter->points()) {
      QString text = scatter->pointLabelsFormat();
      text.replace(QLatin1String("@xPoint"), QString::number(point.x()));
      text.replace(QLatin1String("@yPoint"), QString::number(point.y()));
      if (text.isEmpty()) continue;
      const QPointF at = view.mapFromScene(chart->mapToScene(chart->mapToPosition(point, scatter)));
      const double width = metrics.horizontalAdvance(text);
      const double baseline =
          at.y() - (scatter->markerSize() / 2.0 + scatter->pen().widthF() + 2.0);
      texts.append({text, scatter->pointLabelsFont(),
                    QRectF(at.x() - width / 2.0, baseline - metrics.ascent(), width,
                           metrics.ascent() + metrics.descent())});
    }
  }
  const QRectF figure = QRectF(view.viewport()->rect());
  problems << checkTexts(texts, figure, family);
  for (const QAbstractAxis* axis : chart->axes()) {
    if (const auto* value = qobject_cast<const QValueAxis*>(axis)) {
      problems << checkValueAxis(*value, chart->title());
    }
  }
  // Qt's own legend draws each entry from its series (MarkerShapeFromSeries): what can go wrong
  // is an entry for a series that names nothing.
  if (chart->legend()->isVisible()) {
    for (QLegendMarker* marker : chart->legend()->markers()) {
      if (marker->isVisible() && marker->series()->isVisible() && marker->label().isEmpty()) {
        problems << QStringLiteral("a legend entry with no name");
      }
    }
  }
  // The wrapping legend's entries: a line drawn with markers (an unnamed scatter series of its
  // colour on its points) shows them on its stretch of line, and a plain line none.
  const ChartLegend* wrapped = nullptr;
  for (const QGraphicsItem* child : chart->childItems()) {
    if (const auto* legend = dynamic_cast<const ChartLegend*>(child); legend && shown(legend)) {
      wrapped = legend;
    }
  }
  // Every series drawn with a name has its entry in whichever legend is shown (issue #28: Qt's
  // legend beside the plot knew nothing of the series drawn off the GUI thread). Drawn: the
  // chart's own visible series (a vector figure's markers are painted by their path item, at
  // opacity 0) and those the off-thread item paints.
  QList<const QAbstractSeries*> entries;
  if (chart->legend()->isVisible()) {
    for (QLegendMarker* marker : chart->legend()->markers()) {
      if (marker->isVisible()) entries << marker->series();
    }
  }
  if (wrapped) {
    for (const QStringList& row : wrapped->rows()) {
      for (const QString& label : row) {
        for (QAbstractSeries* listed : OffThreadSeriesItem::listedSeries(chart)) {
          if (listed->name() == label) entries << listed;
        }
      }
    }
  }
  if (!entries.isEmpty()) {
    for (QAbstractSeries* series : OffThreadSeriesItem::drawnSeries(chart) + chart->series()) {
      if (series->isVisible() && !series->name().isEmpty() && !entries.contains(series)) {
        problems << QStringLiteral("'%1' is drawn but not in the legend").arg(series->name());
      }
    }
  }
  if (wrapped) {
    for (QAbstractSeries* listed : OffThreadSeriesItem::listedSeries(chart)) {
      const auto* line = qobject_cast<const QLineSeries*>(listed);
      if (!line || qobject_cast<const QScatterSeries*>(listed) || !line->isVisible() ||
          line->name().isEmpty()) {
        continue;
      }
      bool marked = false;
      for (QAbstractSeries* series : chart->series()) {
        const auto* marks = qobject_cast<const QScatterSeries*>(series);
        if (!marks || !marks->isVisible() || !marks->name().isEmpty() || marks->count() == 0 ||
            marks->color().rgb() != line->pen().color().rgb()) {
          continue;
        }
        marked = marked || line->points().contains(marks->at(0));
      }
      if (marked != wrapped->lineMarker(line).has_value()) {
        problems << QStringLiteral("legend entry '%1' %2 markers, its line %3")
                        .arg(line->name(),
                             marked ? QStringLiteral("without") : QStringLiteral("with"),
                             marked ? QStringLiteral("has them") : QStringLiteral("none"));
      }
    }
  }
  for (QString& p : problems) p.prepend(QStringLiteral("[%1] ").arg(chart->title()));
  return problems;
}

QStringList checkChartPanel(Panel& panel, const QString& family) {
  QStringList problems;
  for (QChartView* view : panel.findChildren<QChartView*>()) {
    if (view->isVisibleTo(&panel)) problems << checkChartView(*view, family);
  }
  return problems;
}

QStringList checkRoom(RoomPanel& room, const QString& family) {
  QStringList problems;
  RoomView* view = room.view();
  const QRectF plot = view->plotRect();
  const QRectF world = view->viewportTransform().inverted().mapRect(plot);
  const auto holds = [&](const QRectF& r, const QString& what) {
    if (r.isNull()) return;
    // By coordinates: QRectF::contains refuses a rect of no height (a straight path).
    const double e = 1e-6;
    if (r.left() < world.left() - e || r.right() > world.right() + e || r.top() < world.top() - e ||
        r.bottom() > world.bottom() + e) {
      problems << QStringLiteral("the room view %1 does not hold the %2 %3")
                      .arg(describe(world), what, describe(r));
    }
  };
  holds(room.robotRect(), QStringLiteral("robot"));
  holds(room.pathRect(), QStringLiteral("path"));
  holds(room.returnsRect(), QStringLiteral("scan's returns"));
  QList<Text> texts = viewTexts(*view);
  problems << checkTexts(texts, QRectF(view->viewport()->rect()), family);
  return problems;
}

}  // namespace apfm::plotter::figure_check
