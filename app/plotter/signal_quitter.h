#pragma once

#include <QObject>

class QSocketNotifier;

namespace apfm::plotter {

/// Makes SIGTERM and SIGINT (Ctrl+C) quit the event loop, so that the program ends the way
/// closing its window does (destructors run: live journals are removed, settings kept) instead
/// of dying where it stood. The handler only writes the signal's number to a socket pair (the
/// one thing a handler may safely do); a QSocketNotifier reads it on the GUI thread and calls
/// QCoreApplication::quit(). One instance at a time; the old handlers come back when it goes.
class SignalQuitter : public QObject {
  Q_OBJECT

 public:
  explicit SignalQuitter(QObject* parent = nullptr);
  ~SignalQuitter() override;
  SignalQuitter(const SignalQuitter&) = delete;
  SignalQuitter& operator=(const SignalQuitter&) = delete;

  /// The last signal that asked to quit (0 when none has).
  int received() const { return received_; }

 private:
  void readSignal();

  QSocketNotifier* notifier_ = nullptr;
  int received_ = 0;
};

}  // namespace apfm::plotter
