#pragma once

#include <QObject>
#include <array>

class QLabel;
class QStatusBar;

namespace apfm::plotter {

class RunModel;

/// The status bar's standing read-out of the run: the open file, the current frame ("11 / 27",
/// counted from 0), every run's safe direction at that frame (degrees, robot frame) and how the
/// run ended. It follows the model by itself, so the window only places it.
class RunStatusLabels : public QObject {
  Q_OBJECT

 public:
  /// Adds its labels to `bar` (which owns them) and shows the model's state at once.
  RunStatusLabels(RunModel* model, QStatusBar* bar);

 private:
  void updateFile();
  void updateFrame();
  /// The labels whose texts change at every frame (held at a steady size, steady_size.h).
  std::array<QLabel*, 3> frameLabels() const { return {frame_label_, safe_label_, status_label_}; }

  RunModel* model_;
  QLabel* file_label_;
  QLabel* frame_label_;
  QLabel* safe_label_;
  QLabel* status_label_;
};

}  // namespace apfm::plotter
