#pragma once

#include <QString>
#include <QStringList>
#include <vector>

class PlotRenderer;
class RunModel;

/// The paper-figure report of a run: parameters and end status, the trajectory (Fig. 12), and
/// for each chosen frame the scan and the forces side by side (Fig. 6-11) with captions. Figures
/// are numbered from 6 as in the paper: scan 6, forces 7 for the first chosen frame, and so on;
/// the trajectory follows them.
class ReportWriter {
 public:
  ReportWriter(RunModel* model, PlotRenderer* renderer);

  /// A vector PDF (A4), written atomically. Throws apfm::Error naming the file on failure.
  void writePdf(const QString& path, const std::vector<int>& frames);
  /// An HTML page with PNGs beside it (`<stem>_room.png`, `<stem>_frame_0015_scan.png`...).
  /// Returns every file written, the page last.
  QStringList writeHtml(const QString& path, const std::vector<int>& frames);

 private:
  RunModel* model_;
  PlotRenderer* renderer_;
};
