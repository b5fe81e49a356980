#pragma once

#include <QByteArray>
#include <QColor>
#include <QImage>
#include <QSize>
#include <QString>
#include <QStringList>
#include <functional>

class QPainter;
class QWidget;

namespace apfm::plotter {

/// Writes one figure to a file in one of the export formats, whole or not at all: the figure is
/// encoded in memory and written through apfm::AtomicFileWriter, the one checked-write path, so a
/// failed write (a full disk) throws before anything replaces the old file:
/// the panels' exports (PlotRenderer) and the results charts share it. Sizes are logical pixels;
/// a vector figure's page or view box is that size at `dpi`, so one figure pixel is one device
/// pixel. Every failure throws apfm::Error "<path>: <why>".
class FigureWriter {
 public:
  /// Paints the figure onto a canvas of the figure's size, origin top left.
  using PaintFn = std::function<void(QPainter&)>;

  /// The formats a figure can be written in: png, svg, pdf.
  static const QStringList& formats();
  /// Throws apfm::Error "--format: <what> are png, svg or pdf, not '<format>'" for the first of
  /// `formats` that is none of them.
  static void checkFormats(const QStringList& formats, const QString& what);

  /// Writes `bytes` to `path` through apfm::AtomicFileWriter; throws apfm::Error
  /// "<path>: <step> failed: <OS reason>".
  static void writeBytes(const QString& path, const QByteArray& bytes);
  static void writePng(const QString& path, const QImage& image);
  static void writeSvg(const QString& path, const QSize& size, int dpi, const QString& title,
                       const PaintFn& paint);
  static void writePdf(const QString& path, const QSize& size, int dpi, const QString& title,
                       const PaintFn& paint);

  /// `widget` (laid out, shown or not) drawn at its size through a painter scaled by `scale`
  /// (text and lines drawn at the finer pixels, not an image blown up), on `background`.
  static QImage widgetImage(QWidget& widget, double scale, const QColor& background);
  /// `widget` painted at its size onto `painter` (a vector device: it stays paths and text).
  static void paintWidget(QWidget& widget, QPainter& painter);
  /// `widget` at its size to `path` in the format its suffix names (png, svg, pdf; PNG at
  /// `png_scale` device pixels a logical pixel); throws apfm::Error "<path>: <why>".
  static void writeWidget(const QString& path, QWidget& widget, double png_scale,
                          const QColor& background, const QString& title);
};

}  // namespace apfm::plotter
