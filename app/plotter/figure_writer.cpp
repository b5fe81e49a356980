#include "figure_writer.h"

#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>
#include <QSvgGenerator>

#include "apfm/error.h"

namespace {

[[noreturn]] void fail(const QString& path, const QString& why) {
  throw apfm::Error(path.toStdString() + ": " + why.toStdString());
}

void openSave(QSaveFile& file, const QString& path) {
  if (!file.open(QIODevice::WriteOnly)) {
    fail(path, QStringLiteral("cannot write: ") + file.errorString());
  }
}

void commit(QSaveFile& file, const QString& path) {
  if (!file.commit()) fail(path, QStringLiteral("cannot write: ") + file.errorString());
}

}  // namespace

const QStringList& FigureWriter::formats() {
  static const QStringList kFormats = {QStringLiteral("png"), QStringLiteral("svg"),
                                       QStringLiteral("pdf")};
  return kFormats;
}

void FigureWriter::checkFormats(const QStringList& wanted, const QString& what) {
  for (const QString& format : wanted) {
    if (!formats().contains(format)) {
      throw apfm::Error("--format: " + what.toStdString() + " are png, svg or pdf, not '" +
                        format.toStdString() + "'");
    }
  }
}

void FigureWriter::writePng(const QString& path, const QImage& image) {
  QSaveFile file(path);
  openSave(file, path);
  if (!image.save(&file, "PNG")) fail(path, QStringLiteral("cannot encode the PNG"));
  commit(file, path);
}

void FigureWriter::writeSvg(const QString& path, const QSize& size, int dpi, const QString& title,
                            const PaintFn& paint) {
  QSaveFile file(path);
  openSave(file, path);
  {
    QSvgGenerator svg;
    svg.setOutputDevice(&file);
    svg.setSize(size);
    svg.setViewBox(QRect(QPoint(0, 0), size));
    svg.setTitle(title);
    svg.setResolution(dpi);
    QPainter painter(&svg);
    paint(painter);
  }
  commit(file, path);
}

void FigureWriter::writePdf(const QString& path, const QSize& size, int dpi, const QString& title,
                            const PaintFn& paint) {
  QSaveFile file(path);
  openSave(file, path);
  {
    QPdfWriter pdf(&file);
    pdf.setResolution(dpi);
    pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
    const QSizeF points = QSizeF(size) * 72.0 / dpi;
    pdf.setPageSize(QPageSize(points, QPageSize::Point, QString(), QPageSize::ExactMatch));
    pdf.setTitle(title);
    QPainter painter(&pdf);
    paint(painter);
  }
  commit(file, path);
}
