#pragma once

#include <QString>
#include <QStringList>
#include <vector>

#include "figure_style.h"

namespace apfm::plotter {

class PlotRenderer;
class RunModel;

/// The report of a run a paper can use: parameters and end status, the trajectory to scale,
/// then each chosen frame as one row (scan and forces side by side over the full width) with one
/// caption, every figure numbered by the report (Figure 1, 2, ...). Every page has the style's
/// size and orientation; the figures are the panels the exporter writes alone, drawn by the same
/// code (PlotRenderer) in the same style.
class ReportWriter {
 public:
  ReportWriter(RunModel* model, PlotRenderer* renderer, const FigureStyle& style);

  /// Makes it a comparison report of the model's run and `others` (each loaded into its own
  /// model): a table of the runs' outcomes after the parameters, and after each chosen frame's
  /// row a figure of the runs' total fields at that frame overlaid.
  void setComparison(std::vector<const RunModel*> others);

  /// A vector PDF, written atomically. Throws apfm::Error naming the file on failure.
  void writePdf(const QString& path, const std::vector<int>& frames);
  /// An HTML page with PNGs beside it (`<stem>_room.png`, `<stem>_frame_0015_scan.png`...).
  /// Returns every file written, the page last.
  QStringList writeHtml(const QString& path, const std::vector<int>& frames);

 private:
  RunModel* model_;
  PlotRenderer* renderer_;
  /// Draws the overlay of the runs' totals at `frame` with the forces panel: paints through
  /// `paint(panel name)`, then the panel is as before.
  template <typename Paint>
  void withOverlay(int frame, const Paint& paint);
  QStringList runLabels() const;

  FigureStyle style_;
  std::vector<const RunModel*> others_;
};

}  // namespace apfm::plotter
