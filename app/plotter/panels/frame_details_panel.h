#pragma once

#include "panels/panel.h"

class QLabel;
class QTableView;
class QTableWidget;

namespace apfm::plotter {

class ObstacleTableModel;

/// The numbers behind the plots: time, pose, safe direction, the obstacles table (centre,
/// width, distance, sigma, amplitude) and the run's parameters. How the run ended (its status)
/// is said on every frame, marked on the last. With a comparison, a table puts every run side by
/// side: its name (editable), the frame matched, its safe direction and how it ended.
class FrameDetailsPanel : public Panel {
  Q_OBJECT

 public:
  explicit FrameDetailsPanel(RunModel* model, QWidget* parent = nullptr);

  QTableView* obstaclesTable() const { return obstacles_; }
  QTableWidget* parametersTable() const { return parameters_; }
  QTableWidget* runsTable() const { return runs_; }
  QLabel* statusLabel() const { return status_; }

 protected:
  void showFrame() override;
  void showRun() override;
  void showComparison() override;
  void restyle() override {}

 private:
  void showRuns();

  QLabel* frame_ = nullptr;
  QLabel* time_ = nullptr;
  QLabel* pose_ = nullptr;
  QLabel* safe_ = nullptr;
  QLabel* status_ = nullptr;
  QTableWidget* runs_ = nullptr;
  QLabel* obstacle_note_ = nullptr;
  ObstacleTableModel* obstacle_model_ = nullptr;
  QTableView* obstacles_ = nullptr;
  QTableWidget* parameters_ = nullptr;
};

}  // namespace apfm::plotter
