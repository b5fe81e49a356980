#pragma once

#include <QFont>
#include <QList>
#include <QRectF>
#include <QString>
#include <QStringList>

class QChart;
class QChartView;
class QGraphicsView;
class QValueAxis;

namespace apfm::plotter {

class Panel;
class RoomPanel;

/// What a reader sees of a figure, checked from the scene that draws it (item geometry, fonts,
/// pens) rather than from pixels: each check returns the problems it found, one line each,
/// empty when the figure reads. The tests run them over every panel, export and report page.
namespace figure_check {

/// A text as drawn: its string, its font and its box in the view's pixels (the glyphs' box,
/// without a text item's document margin).
struct Text {
  QString text;
  QFont font;
  QRectF rect;
};

/// Every visible, non-empty text item of `view`'s scene (Qt Charts' titles, tick labels and
/// legend labels are QGraphicsTextItems; the room's labels QGraphicsSimpleTextItems).
QList<Text> viewTexts(const QGraphicsView& view);

/// Texts inside `figure`, overlapping no other text, none elided ("…"), all in `family`.
QStringList checkTexts(const QList<Text>& texts, const QRectF& figure, const QString& family);

/// A shown value axis ticks at least three times within its range, at round values (a step of
/// 1, 2, 2.5, 3, 5 or 6 times a power of ten, ticks at its multiples).
QStringList checkValueAxis(const QValueAxis& axis, const QString& where);

/// A chart on display: its texts (checkTexts within the view, the wrapping legend's box counted
/// as a text), its value axes (checkValueAxis), Qt's legend entries drawn with the colour and
/// dash of the series they name, and, when a legend is shown, an entry in it for every visible
/// series with a name (those drawn off the GUI thread too).
QStringList checkChartView(QChartView& view, const QString& family);

/// Every chart view among `panel`'s children that is shown (the Series panel has several).
QStringList checkChartPanel(Panel& panel, const QString& family);

/// The room view holds the robot (when drawn), the path so far and the current scan's returns,
/// and its texts read (checkTexts over the scene's labels within the view).
QStringList checkRoom(RoomPanel& room, const QString& family);

}  // namespace figure_check
}  // namespace apfm::plotter
