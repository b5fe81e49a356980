#pragma once

#include <QWidget>

class QComboBox;
class QLabel;
class QPushButton;

namespace apfm::plotter {

class LiveSession;

/// The buttons of a live session: Step, Run / Pause at a chosen rate, Reset, and how the run
/// stands (running, or how it ended). Disabled while no session is open.
class LiveControls : public QWidget {
  Q_OBJECT

 public:
  explicit LiveControls(LiveSession* session, QWidget* parent = nullptr);

  QPushButton* stepButton() const { return step_; }
  QPushButton* runButton() const { return run_; }
  QPushButton* resetButton() const { return reset_; }
  QLabel* statusLabel() const { return status_; }

 private:
  void updateState();
  void applyRate();

  LiveSession* session_;
  QPushButton* step_;
  QPushButton* run_;
  QPushButton* reset_;
  QComboBox* rate_;
  QLabel* status_;
};

}  // namespace apfm::plotter
