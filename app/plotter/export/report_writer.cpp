#include "export/report_writer.h"

#include <QBuffer>
#include <QDir>
#include <QFileInfo>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <algorithm>

#include "apfm/error.h"
#include "apfm/json_file.h"
#include "export/plot_renderer.h"
#include "export/report_text.h"
#include "figure_writer.h"
#include "run_model.h"

namespace apfm::plotter {

namespace {

/// The report's figures when the style gives no figure size: panels 4:3, the room 16:10.
constexpr double kPanelAspect = 3.0 / 4.0;
constexpr double kRoomAspect = 0.62;
const QSize kHtmlPanel(720, 540);
const QSize kHtmlRoom(900, 560);

QString html(const QString& text) { return text.toHtmlEscaped(); }

/// Lays out text and figures down the pages of one PDF, all pages alike (the style's page and
/// orientation), starting a new page when the next block does not fit.
class PageFlow {
 public:
  PageFlow(QPdfWriter& pdf, QPainter& painter, QList<ReportWriter::Block>& blocks)
      : pdf_(pdf), painter_(painter), blocks_(blocks) {
    reset();
  }

  QRectF page() const { return page_; }
  double top() const { return y_; }
  double remaining() const { return page_.bottom() - y_; }

  double measure(const QString& text, const QFont& font, double width) const {
    painter_.setFont(font);
    return painter_.boundingRect(QRectF(0, 0, width, 1e6), Qt::TextWordWrap | Qt::AlignLeft, text)
        .height();
  }
  /// Starts a new page unless `height` fits on this one (or the page is still empty).
  void need(double height) {
    if (height <= remaining() || y_ <= page_.top()) return;
    pdf_.newPage();
    ++page_number_;
    reset();
  }
  /// Notes a block laid out on this page.
  void note(const QRectF& rect, const QString& what) { blocks_.append({page_number_, rect, what}); }
  void paragraph(const QString& text, const QFont& font, double space_after) {
    const double height = measure(text, font, page_.width());
    need(height);
    painter_.setFont(font);
    const QRectF box(page_.left(), y_, page_.width(), height);
    painter_.drawText(box, Qt::TextWordWrap | Qt::AlignLeft, text);
    note(box, text);
    y_ += height + space_after;
  }
  void advance(double height) { y_ += height; }

 private:
  void reset() {
    page_ = QRectF(QPointF(0, 0), QSizeF(pdf_.width(), pdf_.height()));
    y_ = page_.top();
  }

  QPdfWriter& pdf_;
  QPainter& painter_;
  QList<ReportWriter::Block>& blocks_;
  QRectF page_;
  double y_ = 0.0;
  int page_number_ = 0;
};

}  // namespace

ReportWriter::ReportWriter(RunModel* model, PlotRenderer* renderer, const FigureStyle& style)
    : model_(model), renderer_(renderer), style_(style) {}

bool ReportWriter::comparing() const { return !model_->comparisons().empty(); }

QString ReportWriter::rowCaption(int figure) const {
  return comparing() ? comparisonFrameCaption(*model_, figure, style_)
                     : frameCaption(*model_, figure, style_);
}

QList<QStringList> ReportWriter::outcomeRows() const {
  QList<QStringList> rows{outcomeHeader(),
                          outcomeRow(model_->runName(0), model_->run(), model_->parameters())};
  for (const ComparedRun& run : model_->comparisons()) {
    rows << outcomeRow(run.name, run.run, run.params);
  }
  return rows;
}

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
    const double margin = style_.margin_mm;
    // One layout for every page: a paper's pages do not turn.
    pdf.setPageLayout(QPageLayout(QPageSize(style_.page), style_.orientation,
                                  QMarginsF(margin, margin, margin, margin),
                                  QPageLayout::Millimeter));
    QPainter painter(&pdf);
    blocks_.clear();
    PageFlow flow(pdf, painter, blocks_);
    printable_ = flow.page();
    QFont body(style_.font_family);
    body.setPointSizeF(style_.caption_pt + 1.0);
    QFont heading = body;
    heading.setPointSizeF(style_.caption_pt * 1.6);
    heading.setBold(true);
    QFont caption(style_.font_family);
    caption.setPointSizeF(style_.caption_pt);
    const double gap = body.pointSizeF() * renderer_->resolution() / 72.0;

    flow.paragraph(reportTitle(*model_), heading, gap);
    for (const QString& line : parameterLines(*model_)) flow.paragraph(line, body, gap * 0.2);
    flow.paragraph(endStatusLine(*model_), body, gap);

    int figure = 1;
    const double width = flow.page().width();
    if (comparing()) {
      // The table of outcomes: one row per run, columns at fixed fractions of the width.
      const QList<QStringList> rows = outcomeRows();
      const double fractions[] = {0.26, 0.2, 0.1, 0.12, 0.18, 0.14};
      const double line = flow.measure(QStringLiteral("Ag"), caption, width) * 1.3;
      flow.need(line * rows.size() + line * 3);
      flow.note(QRectF(flow.page().left(), flow.top(), width, line * rows.size()),
                QStringLiteral("table"));
      painter.setFont(caption);
      for (qsizetype r = 0; r < rows.size(); ++r) {
        double x = flow.page().left();
        for (qsizetype c = 0; c < rows[r].size(); ++c) {
          const double w = width * fractions[c];
          QFont cell = caption;
          cell.setBold(r == 0);
          painter.setFont(cell);
          painter.drawText(QRectF(x, flow.top(), w - 4, line),
                           (c == 0 ? Qt::AlignLeft : Qt::AlignRight) | Qt::AlignVCenter,
                           painter.fontMetrics().elidedText(rows[r][c], Qt::ElideMiddle,
                                                            static_cast<int>(w - 4)));
          x += w;
        }
        if (r == 0) {
          painter.drawLine(QPointF(flow.page().left(), flow.top() + line),
                           QPointF(flow.page().left() + width, flow.top() + line));
        }
        flow.advance(line);
      }
      flow.advance(gap * 0.4);
      flow.paragraph(outcomeCaption(1), caption, gap * 1.5);
    }
    const double aspect = style_.width_mm > 0.0 ? style_.height_mm / style_.width_mm : kPanelAspect;

    // The trajectory over the full width (as tall as the page allows).
    model_->setCurrentIndex(model_->frameCount() - 1);
    const QString room_caption = trajectoryCaption(*model_, figure, style_);
    const double room_caption_height = flow.measure(room_caption, caption, width);
    const double room_height =
        std::min(width * kRoomAspect, flow.page().height() * 0.6 - room_caption_height);
    flow.need(room_height + room_caption_height);
    const QRectF room_area(flow.page().left(), flow.top(), width, room_height);
    // Panels are laid out at their size on the page: fonts and lines at the style's points.
    renderer_->paint(QStringLiteral("room"), room_area.size().toSize(), painter, room_area);
    flow.note(room_area, QStringLiteral("room"));
    flow.advance(room_height + gap * 0.4);
    flow.paragraph(room_caption, caption, gap * 1.5);
    ++figure;

    // Each chosen frame one row: scan (a) and forces (b) side by side, one caption. A style whose
    // figure is wider than half the page (the slides') sets its fonts for that width: its two
    // figures go one above the other over the full width, so no label is cut to fit.
    const double half = (width - gap) / 2.0;
    const double dots_per_mm = renderer_->resolution() / 25.4;
    const bool stacked = style_.width_mm * dots_per_mm > half * 1.05;
    const double row_width = stacked ? width : half;
    for (const int frame : frames) {
      model_->setCurrentIndex(frame);
      const QString text = rowCaption(figure);
      const double text_height = flow.measure(text, caption, width);
      // Stacked, both figures and the caption share one page.
      const double row_height =
          stacked
              ? std::min(row_width * aspect, (flow.page().height() - text_height - gap * 1.2) / 2.0)
              : half * aspect;
      const double row_total = stacked ? 2 * row_height + gap * 0.8 : row_height + gap * 0.4;
      flow.need(row_total + text_height);
      const QRectF left(flow.page().left(), flow.top(), row_width, row_height);
      const QRectF right =
          stacked ? QRectF(left.left(), left.bottom() + gap * 0.4, row_width, row_height)
                  : QRectF(left.right() + gap, flow.top(), half, row_height);
      renderer_->paint(QStringLiteral("scan"), left.size().toSize(), painter, left);
      renderer_->paint(QStringLiteral("forces"), right.size().toSize(), painter, right);
      flow.note(left, QStringLiteral("scan"));
      flow.note(right, QStringLiteral("forces"));
      painter.setFont(caption);
      painter.drawText(QRectF(left.left(), left.top(), 3 * gap, 2 * gap), QStringLiteral("(a)"));
      painter.drawText(QRectF(right.left(), right.top(), 3 * gap, 2 * gap), QStringLiteral("(b)"));
      flow.advance(row_total);
      flow.paragraph(text, caption, gap * 1.5);
      ++figure;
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
  const QSize panel_size = style_.figureSizePx(renderer_->resolution(), kHtmlPanel);

  QString body;
  body += QStringLiteral("<h1>%1</h1>\n").arg(html(reportTitle(*model_)));
  body += QStringLiteral("<ul>\n");
  for (const QString& line : parameterLines(*model_)) {
    body += QStringLiteral("<li>%1</li>\n").arg(html(line));
  }
  body += QStringLiteral("</ul>\n<p>%1</p>\n").arg(html(endStatusLine(*model_)));
  if (comparing()) {
    const QList<QStringList> rows = outcomeRows();
    body += QStringLiteral("<table>\n<caption>%1</caption>\n").arg(html(outcomeCaption(1)));
    for (qsizetype r = 0; r < rows.size(); ++r) {
      const QString cell = r == 0 ? QStringLiteral("th") : QStringLiteral("td");
      body += QStringLiteral("<tr>");
      for (const QString& text : rows[r]) {
        body += QStringLiteral("<%1>%2</%1>").arg(cell, html(text));
      }
      body += QStringLiteral("</tr>\n");
    }
    body += QStringLiteral("</table>\n");
  }

  int figure = 1;
  model_->setCurrentIndex(model_->frameCount() - 1);
  const QString room = image(QStringLiteral("room"), kHtmlRoom, QStringLiteral("room"));
  body += QStringLiteral(
              "<figure><img src=\"%1\" alt=\"trajectory\"><figcaption>%2</figcaption>"
              "</figure>\n")
              .arg(room, html(trajectoryCaption(*model_, figure++, style_)));
  for (const int frame : frames) {
    model_->setCurrentIndex(frame);
    const QString tag = QStringLiteral("frame_%1").arg(frame, 4, 10, QLatin1Char('0'));
    const QString scan = image(QStringLiteral("scan"), panel_size, tag + QStringLiteral("_scan"));
    const QString forces =
        image(QStringLiteral("forces"), panel_size, tag + QStringLiteral("_forces"));
    body += QStringLiteral(
                "<figure><div class=\"pair\"><img src=\"%1\" alt=\"(a) scan\">"
                "<img src=\"%2\" alt=\"(b) forces\"></div><figcaption>%3</figcaption>"
                "</figure>\n")
                .arg(scan, forces, html(rowCaption(figure++)));
  }

  const QString page =
      QStringLiteral(
          "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
          "<title>%1</title>\n<style>body{font-family:sans-serif;max-width:1200px;margin:auto}"
          ".pair{display:flex;gap:1em}.pair img{flex:1;min-width:0}figure{margin:1em 0}"
          "img{max-width:100%}figcaption{font-size:90%}</style>\n</head>\n<body>\n%2</body>\n"
          "</html>\n")
          .arg(html(reportTitle(*model_)), body);
  apfm::writeFileAtomic(path.toStdString(), page.toStdString());
  written << path;
  return written;
}

}  // namespace apfm::plotter
