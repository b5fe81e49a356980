#pragma once

#include "panels/panel.h"

class QFormLayout;
class QLabel;
class QTableView;
class QTableWidget;

namespace apfm::plotter {

class ObstacleTableModel;

/// The numbers behind the plots: time, pose, safe direction, the obstacles table (centre,
/// width, distance, sigma, amplitude) and the run's parameters. How the run ended (its status)
/// is said on every frame, marked on the last. With a comparison, a table puts every run side by
/// side: its name (editable), the frame matched, its safe direction and how it ended. A run on
/// a clock (a bag) gives its start as a date and time in UTC, and a bag its topics and frame.
class FrameDetailsPanel : public Panel {
  Q_OBJECT

 public:
  explicit FrameDetailsPanel(RunModel* model, QWidget* parent = nullptr);

  QTableView* obstaclesTable() const { return obstacles_; }
  QTableWidget* parametersTable() const { return parameters_; }
  QTableWidget* runsTable() const { return runs_; }
  QLabel* statusLabel() const { return status_; }
  /// The clock's start ("2023-11-14T22:13:20.000Z (UTC)"); hidden for runs without a clock.
  QLabel* clockLabel() const { return clock_; }
  /// A bag's topics and its scans' frame; hidden for other files.
  QLabel* topicsLabel() const { return topics_; }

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
  QFormLayout* form_ = nullptr;
  QLabel* clock_ = nullptr;
  QLabel* topics_ = nullptr;
  QTableWidget* runs_ = nullptr;
  QLabel* obstacle_note_ = nullptr;
  ObstacleTableModel* obstacle_model_ = nullptr;
  QTableView* obstacles_ = nullptr;
  QTableWidget* parameters_ = nullptr;
};

}  // namespace apfm::plotter
