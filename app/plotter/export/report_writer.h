#pragma once

#include <QList>
#include <QRectF>
#include <QString>
#include <QStringList>
#include <vector>

#include "figure_style.h"

namespace apfm::plotter {

class PlotRenderer;
class RunModel;

/// The report of a run a paper can use: parameters and end status, the trajectory to scale,
/// then each chosen frame as one row (scan and forces side by side over the full width, or one
/// above the other when the style's figure is wider than half the page, as the slides') with one
/// caption, every figure numbered by the report (Figure 1, 2, ...). When the model compares runs
/// (several FILEs), a table of the runs' outcomes follows the parameters and each row's forces
/// figure overlays the runs, as the window and `--export` draw them. Every page has the style's
/// size and orientation; the figures are the panels the exporter writes alone, drawn by the same
/// code (PlotRenderer) in the same style.
class ReportWriter {
 public:
  /// One block the last writePdf laid out: a paragraph, the outcomes table or a figure, in the
  /// page's printable area (device pixels, origin at its top-left corner).
  struct Block {
    int page = 0;  ///< 0 the first
    QRectF rect;
    QString what;  ///< the paragraph's text, "table", or the figure's panel name
  };

  ReportWriter(RunModel* model, PlotRenderer* renderer, const FigureStyle& style);

  /// A vector PDF, written atomically. Throws apfm::Error naming the file on failure.
  void writePdf(const QString& path, const std::vector<int>& frames);
  /// An HTML page with PNGs beside it (`<stem>_room.png`, `<stem>_frame_0015_scan.png`...).
  /// Returns every file written, the page last.
  QStringList writeHtml(const QString& path, const std::vector<int>& frames);
  /// What the last writePdf laid out, in order, and its pages' printable area: the figure check
  /// reads them (every block on its page, none over another).
  const QList<Block>& blocks() const { return blocks_; }
  QRectF printableArea() const { return printable_; }

 private:
  /// The model compares runs (RunModel::comparisons): the report adds the table of outcomes, and
  /// each frame's forces figure overlays the runs.
  bool comparing() const;
  /// The caption of the current frame's row, for one run or the runs compared.
  QString rowCaption(int figure) const;
  /// The table of outcomes: the header, then one row per run (the main run first).
  QList<QStringList> outcomeRows() const;

  RunModel* model_;
  PlotRenderer* renderer_;
  FigureStyle style_;
  QList<Block> blocks_;
  QRectF printable_;
};

}  // namespace apfm::plotter
