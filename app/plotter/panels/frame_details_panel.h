#pragma once

#include "panels/panel.h"

class QLabel;
class QTableWidget;

/// The numbers behind the plots: time, pose, safe direction, the obstacles table (centre,
/// width, distance, sigma, amplitude) and the run's parameters.
class FrameDetailsPanel : public Panel {
  Q_OBJECT

 public:
  explicit FrameDetailsPanel(RunModel* model, QWidget* parent = nullptr);

  QTableWidget* obstaclesTable() const { return obstacles_; }
  QTableWidget* parametersTable() const { return parameters_; }

 protected:
  void showFrame() override;
  void showRun() override;
  void restyle() override {}

 private:
  QLabel* frame_ = nullptr;
  QLabel* time_ = nullptr;
  QLabel* pose_ = nullptr;
  QLabel* safe_ = nullptr;
  QLabel* obstacle_note_ = nullptr;
  QTableWidget* obstacles_ = nullptr;
  QTableWidget* parameters_ = nullptr;
};
