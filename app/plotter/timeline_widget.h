#pragma once

#include <QList>
#include <QTimer>
#include <QWidget>

class QAction;
class QCheckBox;
class QComboBox;
class QLabel;
class QSlider;
class QSpinBox;
class QToolButton;

namespace apfm::plotter {

class RunModel;

/// The timeline under the panels: a slider over the scans, the frame number (editable),
/// play/pause, steps of 1 and 10, first/last, playback speed and loop. It steps by scan, never
/// by a time quantum: playback at 1x waits the run's time between scans (or 0.1 s for files
/// without times) and always shows every scan.
class TimelineWidget : public QWidget {
  Q_OBJECT

 public:
  explicit TimelineWidget(RunModel* model, QWidget* parent = nullptr);

  /// Play/pause (Space), ±1 (Left/Right), ±10 (Page Up/Down), first/last (Home/End). Their
  /// shortcuts work anywhere in the window the widget is in.
  QList<QAction*> playbackActions() const { return actions_; }
  bool isPlaying() const { return timer_.isActive(); }
  double speed() const;
  void setSpeed(double factor);
  bool loops() const;
  void setLoops(bool loop);

 public slots:
  void play();
  void pause();
  void togglePlay();
  void step(int frames);
  void goFirst();
  void goLast();

 protected:
  void changeEvent(QEvent* event) override;

 private:
  void updateIcons();
  void updateRange();
  void showIndex(int index);
  void advance();
  int intervalMs() const;

  RunModel* model_;
  QSlider* slider_;
  QSpinBox* frame_box_;
  QLabel* count_label_;
  QLabel* time_label_;
  QToolButton* play_button_;
  QComboBox* speed_box_;
  QCheckBox* loop_box_;
  QAction* play_action_;
  QList<QAction*> actions_;
  QTimer timer_;
};

}  // namespace apfm::plotter
