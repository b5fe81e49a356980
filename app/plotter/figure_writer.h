#pragma once

#include <QImage>
#include <QSize>
#include <QString>
#include <QStringList>
#include <functional>

class QPainter;

/// Writes one figure to a file in one of the export formats, whole or not at all (QSaveFile):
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

  static void writePng(const QString& path, const QImage& image);
  static void writeSvg(const QString& path, const QSize& size, int dpi, const QString& title,
                       const PaintFn& paint);
  static void writePdf(const QString& path, const QSize& size, int dpi, const QString& title,
                       const PaintFn& paint);
};
