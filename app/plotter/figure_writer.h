#pragma once

#include <QByteArray>
#include <QImage>
#include <QSize>
#include <QString>
#include <QStringList>
#include <functional>

class QPainter;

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
};

}  // namespace apfm::plotter
