#include "export/report_writer.h"

#include <QBuffer>
#include <QDir>
#include <QFileInfo>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>

#include "apfm/error.h"
#include "apfm/json_file.h"
#include "export/figure_writer.h"
#include "export/plot_renderer.h"
#include "export/report_text.h"
#include "run_model.h"

namespace {

constexpr int kFirstFigure = 6;   // the paper's Fig. 6 is the first scan
const QSize kPlotSize(720, 540);  // logical pixels each panel is laid out at
const QSize kRoomSize(720, 560);

/// Draws `text` wrapped into the page width from `top`; returns the height used.
double drawParagraph(QPainter& painter, const QRectF& page, double top, const QString& text,
                     const QFont& font) {
  painter.setFont(font);
  const QRectF area(page.left(), top, page.width(), page.bottom() - top);
  const QRectF used = painter.boundingRect(area, Qt::TextWordWrap | Qt::AlignLeft, text);
  painter.drawText(area, Qt::TextWordWrap | Qt::AlignLeft, text);
  return used.height();
}

QString html(const QString& text) { return text.toHtmlEscaped(); }

}  // namespace

ReportWriter::ReportWriter(RunModel* model, PlotRenderer* renderer)
    : model_(model), renderer_(renderer) {}

void ReportWriter::writePdf(const QString& path, const std::vector<int>& frames) {
  // Laid out in memory and written by the one checked-write path: no failed write reaches the
  // rename over an old report.
  QBuffer file;
  file.open(QIODevice::WriteOnly);
  {
    QPdfWriter pdf(&file);
    pdf.setResolution(renderer_->resolution());
    pdf.setTitle(reportTitle(*model_));
    pdf.setCreator(QStringLiteral("apfm-plotter"));
    pdf.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait,
                                  QMarginsF(40, 40, 40, 40), QPageLayout::Point));
    QPainter painter(&pdf);
    QFont body(QStringLiteral("DejaVu Sans"));
    body.setPointSize(9);
    QFont heading = body;
    heading.setPointSize(14);
    heading.setBold(true);
    QFont caption = body;
    caption.setPointSize(8);

    // Page 1: the run and its trajectory.
    QRectF page = QRectF(QPointF(0, 0), QSizeF(pdf.width(), pdf.height()));
    double y = page.top();
    y += drawParagraph(painter, page, y, reportTitle(*model_), heading) + 12;
    for (const QString& line : parameterLines(*model_)) {
      y += drawParagraph(painter, page, y, line, body) + 2;
    }
    y += drawParagraph(painter, page, y, endStatusLine(*model_), body) + 12;
    const int room_figure = kFirstFigure + 2 * static_cast<int>(frames.size());
    model_->setCurrentIndex(model_->frameCount() - 1);
    const double room_height = page.width() * kRoomSize.height() / kRoomSize.width();
    // Panels are laid out at their size on the page: a scaled vector pass drops legend entries.
    const QRectF room_area(page.left(), y, page.width(), room_height);
    renderer_->paint(QStringLiteral("room"), room_area.size().toSize(), painter, room_area);
    y += room_height + 6;
    drawParagraph(painter, page, y, trajectoryCaption(*model_, room_figure), caption);

    // Then one landscape page per frame: scan and forces side by side.
    int figure = kFirstFigure;
    for (const int frame : frames) {
      pdf.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Landscape,
                                    QMarginsF(30, 30, 30, 30), QPageLayout::Point));
      pdf.newPage();
      page = QRectF(QPointF(0, 0), QSizeF(pdf.width(), pdf.height()));
      model_->setCurrentIndex(frame);
      y = page.top();
      y += drawParagraph(painter, page, y, QStringLiteral("Frame %1").arg(frame), heading) + 8;
      const double gap = 16;
      const double width = (page.width() - gap) / 2;
      const double height = width * kPlotSize.height() / kPlotSize.width();
      const QRectF left(page.left(), y, width, height);
      const QRectF right(page.left() + width + gap, y, width, height);
      renderer_->paint(QStringLiteral("scan"), left.size().toSize(), painter, left);
      renderer_->paint(QStringLiteral("forces"), right.size().toSize(), painter, right);
      const double below = y + height + 8;
      drawParagraph(painter, QRectF(left.left(), 0, width, page.bottom()), below,
                    scanCaption(*model_, figure), caption);
      drawParagraph(painter, QRectF(right.left(), 0, width, page.bottom()), below,
                    forcesCaption(*model_, figure + 1), caption);
      figure += 2;
    }
  }
  FigureWriter::writeBytes(path, file.data());
}

QStringList ReportWriter::writeHtml(const QString& path, const std::vector<int>& frames) {
  const QFileInfo info(path);
  const QDir dir = info.absoluteDir();
  const QString stem = info.completeBaseName();
  QStringList written;
  const auto image = [&](const QString& panel, const QSize& size, const QString& suffix) {
    const QString name = stem + QLatin1Char('_') + suffix + QStringLiteral(".png");
    renderer_->writePng(panel, size, dir.filePath(name));
    written << dir.filePath(name);
    return name;
  };

  QString body;
  body += QStringLiteral("<h1>%1</h1>\n").arg(html(reportTitle(*model_)));
  body += QStringLiteral("<ul>\n");
  for (const QString& line : parameterLines(*model_)) {
    body += QStringLiteral("<li>%1</li>\n").arg(html(line));
  }
  body += QStringLiteral("</ul>\n<p>%1</p>\n").arg(html(endStatusLine(*model_)));

  int figure = kFirstFigure;
  QString frames_html;
  for (const int frame : frames) {
    model_->setCurrentIndex(frame);
    const QString tag = QStringLiteral("frame_%1").arg(frame, 4, 10, QLatin1Char('0'));
    const QString scan = image(QStringLiteral("scan"), kPlotSize, tag + QStringLiteral("_scan"));
    const QString forces =
        image(QStringLiteral("forces"), kPlotSize, tag + QStringLiteral("_forces"));
    frames_html += QStringLiteral(
                       "<h2>Frame %1</h2>\n<div class=\"pair\">\n"
                       "<figure><img src=\"%2\" alt=\"scan\"><figcaption>%3</figcaption></figure>\n"
                       "<figure><img src=\"%4\" alt=\"forces\"><figcaption>%5</figcaption>"
                       "</figure>\n</div>\n")
                       .arg(QString::number(frame), scan, html(scanCaption(*model_, figure)),
                            forces, html(forcesCaption(*model_, figure + 1)));
    figure += 2;
  }
  model_->setCurrentIndex(model_->frameCount() - 1);
  const QString room = image(QStringLiteral("room"), kRoomSize, QStringLiteral("room"));
  body += QStringLiteral(
              "<figure><img src=\"%1\" alt=\"trajectory\"><figcaption>%2</figcaption>"
              "</figure>\n")
              .arg(room, html(trajectoryCaption(*model_, figure)));
  body += frames_html;

  const QString page =
      QStringLiteral(
          "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
          "<title>%1</title>\n<style>body{font-family:sans-serif;max-width:1200px;margin:auto}"
          ".pair{display:flex;gap:1em}figure{margin:0;flex:1}img{max-width:100%}"
          "figcaption{font-size:90%}</style>\n</head>\n<body>\n%2</body>\n</html>\n")
          .arg(html(reportTitle(*model_)), body);
  apfm::writeFileAtomic(path.toStdString(), page.toStdString());
  written << path;
  return written;
}
