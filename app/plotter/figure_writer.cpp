#include "figure_writer.h"

#include <QBuffer>
#include <QFileInfo>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QPicture>
#include <QSvgGenerator>
#include <QWidget>
#include <cmath>
#include <string_view>

#include "apfm/atomic_file_writer.h"
#include "apfm/error.h"

namespace apfm::plotter {

namespace {

[[noreturn]] void fail(const QString& path, const QString& why) {
  throw apfm::Error(path.toStdString() + ": " + why.toStdString());
}

void openBuffer(QBuffer& buffer, const QString& path) {
  if (!buffer.open(QIODevice::WriteOnly)) fail(path, QStringLiteral("cannot encode the figure"));
}

}  // namespace

void FigureWriter::writeBytes(const QString& path, const QByteArray& bytes) {
  apfm::AtomicFileWriter file(path.toStdString());
  file.append(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
  file.commit();
}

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
  QBuffer file;
  openBuffer(file, path);
  if (!image.save(&file, "PNG")) fail(path, QStringLiteral("cannot encode the PNG"));
  writeBytes(path, file.data());
}

void FigureWriter::writeSvg(const QString& path, const QSize& size, int dpi, const QString& title,
                            const PaintFn& paint) {
  QBuffer file;
  openBuffer(file, path);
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
  writeBytes(path, file.data());
}

void FigureWriter::writePdf(const QString& path, const QSize& size, int dpi, const QString& title,
                            const PaintFn& paint) {
  QBuffer file;
  openBuffer(file, path);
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
  writeBytes(path, file.data());
}

QImage FigureWriter::widgetImage(QWidget& widget, double scale, const QColor& background) {
  const QSize size = widget.size();
  QImage out(QSize(static_cast<int>(std::lround(size.width() * scale)),
                   static_cast<int>(std::lround(size.height() * scale))),
             QImage::Format_ARGB32_Premultiplied);
  out.fill(background);
  {
    QPainter painter(&out);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.scale(scale, scale);
    widget.render(&painter, QPoint(), QRegion(), QWidget::DrawChildren);
  }
  return out;
}

void FigureWriter::paintWidget(QWidget& widget, QPainter& painter) {
  // QWidget::render sends the pending resize events and paints through the painter's device,
  // so charts and the room stay vector graphics on SVG and PDF. Recorded at the origin first:
  // legends clip in untranslated coordinates and lose entries when drawn straight at an offset.
  QPicture picture;
  {
    QPainter recorder(&picture);
    widget.render(&recorder, QPoint(), QRegion(),
                  QWidget::DrawChildren | QWidget::DrawWindowBackground);
  }
  painter.drawPicture(0, 0, picture);
}

void FigureWriter::writeWidget(const QString& path, QWidget& widget, double png_scale,
                               const QColor& background, const QString& title) {
  const QString format = QFileInfo(path).suffix().toLower();
  checkFormats({format}, QStringLiteral("figures"));
  const int dpi = widget.logicalDpiX();
  const auto paint = [&widget](QPainter& painter) { paintWidget(widget, painter); };
  if (format == QLatin1String("png")) {
    QImage image = widgetImage(widget, png_scale, background);
    const int per_metre = static_cast<int>(std::lround(dpi * png_scale / 0.0254));
    image.setDotsPerMeterX(per_metre);
    image.setDotsPerMeterY(per_metre);
    writePng(path, image);
  } else if (format == QLatin1String("svg")) {
    writeSvg(path, widget.size(), dpi, title, paint);
  } else {
    writePdf(path, widget.size(), dpi, title, paint);
  }
}

}  // namespace apfm::plotter
