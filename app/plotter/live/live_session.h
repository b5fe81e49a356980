#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>
#include <memory>
#include <optional>
#include <vector>

#include "apfm/frame.h"
#include "apfm/parameters.h"
#include "apfm/pose2d.h"
#include "apfm/sim/navigation_status.h"
#include "apfm/sim/room.h"

namespace apfm::sim {
class Navigator;
class Recorder;
}  // namespace apfm::sim

namespace apfm::plotter {

class RunModel;

/// A live simulation in the plotter: owns a Navigator on a room and drives it, appending every
/// step's frame to the RunModel so the live run shows on the same screen as a replay. Steps run
/// on the GUI thread in timer slices that stop after a few milliseconds, so the window never
/// blocks and closing mid-run needs no thread to be joined. Each frame is journalled (Recorder)
/// into `journalDir()` so that a killed plotter loses at most the scan in flight. The journal
/// starts with the first step and goes when the run ends, is saved, is reset or stopped, and
/// when the session is destroyed (the plotter quits, SIGTERM and SIGINT included): what is left
/// behind is only ever a run that was stepping when the plotter died.
class LiveSession : public QObject {
  Q_OBJECT

 public:
  explicit LiveSession(RunModel* model, QObject* parent = nullptr);
  ~LiveSession() override;

  /// True when `path` names a room file or a Gazebo world rather than a forces file: a `.sdf` or
  /// `.world`, or a JSON object with "obstacles" and no "forces". Never throws.
  static bool isRoomFile(const QString& path);
  /// Where live runs are journalled (QStandardPaths::AppDataLocation/journals).
  static QString journalDir();

  /// Starts a session on `room` with `params` (throws apfm::Error on bad parameters; the old
  /// session stays then). `name` is what the window shows as the source.
  void start(apfm::sim::Room room, const apfm::Parameters& params, const QString& name);
  /// Reads a room file or world (throws apfm::Error "<file>: <place>: <what>") and starts on it.
  /// A world's models are looked for in `model_paths` first (README, "Your own Gazebo world");
  /// `start_world`, when given, replaces the room's start (a sample world's spawn pose).
  void open(const QString& path, const apfm::Parameters& params,
            const QStringList& model_paths = {},
            std::optional<apfm::Pose2D> start_world = std::nullopt);
  /// Stops and forgets the session (the journal of an unfinished run is removed: the user chose
  /// to leave it).
  void stop();

  bool isActive() const { return navigator_ != nullptr; }
  bool isRunning() const { return timer_.isActive(); }
  apfm::sim::NavigationStatus status() const;
  /// The room of the current run.
  const apfm::sim::Room& room() const { return room_; }
  /// The room the next Reset starts in (an edited room); before the first step it applies at
  /// once. Throws apfm::Error "room: <place>: <what>" for a room the simulator refuses (nothing
  /// changes then).
  void setRoom(apfm::sim::Room room);
  /// True when setRoom() gave a room that waits for Reset.
  bool hasPendingRoom() const { return next_room_.has_value(); }
  const apfm::Parameters& parameters() const { return params_; }
  /// Applies `params` to the next steps: a run in progress goes on from where the robot stands
  /// with them (the stuck check starts counting again there), and Reset uses them. Throws
  /// apfm::Error on bad parameters (nothing changes then).
  void setParameters(const apfm::Parameters& params);
  /// `frame` re-solved from its own scan with `params` (makePlanner + frameFromSolution), its
  /// time and pose kept. Throws apfm::Error on bad parameters or a frame without a scan.
  static apfm::Frame resolveFrame(const apfm::Frame& frame, const apfm::Parameters& params);
  /// Writes the live run so far as a recording (formats.md) atomically to `path`, then removes
  /// the journal (a next step starts a new one). Throws apfm::Error (the journal stays then).
  void saveRecording(const QString& path);
  /// Steps per second while running; 0 runs as fast as it goes.
  void setRate(double steps_per_s);
  double rate() const { return rate_; }
  /// The journal of the current run ("" before the first step, after the run ended or was
  /// saved, when journalling failed, or without a session).
  const QString& journalPath() const { return journal_path_; }

 public slots:
  /// One iteration; false when the run has ended (or there is no session).
  bool step();
  void run();
  void pause();
  /// Starts the run again from the room's start (the room setRoom() gave, if any) with the
  /// current parameters.
  void reset();

 signals:
  /// Running started or stopped.
  void runningChanged(bool running);
  /// The run ended; `status` is the file word ("reached", "reached_wall_ahead", "collision",
  /// "stuck", "max_steps"; apfm::sim::statusLabel gives the words to show).
  void ended(const QString& status);
  /// A session started or was reset (a new, empty run is in the model).
  void started();
  /// The session was stopped (no session any more).
  void stopped();
  /// Something worth telling the user that does not stop the run (e.g. the journal failed).
  void warning(const QString& message);

 private:
  void runSlice();
  bool stepOnce();
  void openJournal();
  void closeJournal(bool remove);

  RunModel* model_;
  apfm::sim::Room room_;
  std::optional<apfm::sim::Room> next_room_;
  apfm::Parameters params_;
  QString name_;
  std::unique_ptr<apfm::sim::Navigator> navigator_;
  std::unique_ptr<apfm::sim::Recorder> recorder_;
  /// Every frame of the run as simulated (a re-solve for display changes only the model's).
  std::vector<apfm::Frame> frames_;
  /// Time of the first frame of the current navigator within the run (after a change of
  /// parameters the run goes on with a new navigator whose clock starts at 0).
  double time_offset_s_ = 0.0;
  QString journal_path_;
  bool journal_failed_ = false;  ///< journalling failed in this run: not tried at every step
  QTimer timer_;
  double rate_ = 10.0;
};

}  // namespace apfm::plotter
