#pragma once

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QString>
#include <QStringList>

namespace apfm::plotter {

/// The command line of apfm-plotter, parsed and checked before QApplication exists (whether a
/// display is needed decides the Qt platform, which must be chosen before it). Every usage error
/// is one line, "apfm-plotter: <what>" naming the option or word at fault and what was
/// expected, with "did you mean --export?" for a mistyped option; main() prints it and exits 2.
/// Qt's own options (-platform, -style, ...) are known too, so that QApplication still gets them.
class PlotterCommandLine {
 public:
  PlotterCommandLine();

  QCommandLineParser& parser() { return parser_; }
  const QCommandLineParser& parser() const { return parser_; }

  /// Parses `arguments` (argv, the program first) and checks every value: --frame, --theme,
  /// the export options (--frames, --format, --size, --panels only with --export or --report;
  /// a report named .pdf or .html), and the number of FILEs. Returns the usage-error line, or
  /// "" when the command line is good.
  QString parse(const QStringList& arguments);

  bool wantsHelp() const;
  bool wantsVersion() const;
  /// --connect URL (a robot's Foxglove WebSocket server) and its options: --scan-topic,
  /// --odom-topic, --record OUT, --for S (record headless for S seconds).
  bool wantsConnect() const;
  QString connectUrl() const;
  QString scanTopic() const;
  QString odomTopic() const;
  QString recordPath() const;
  /// --for's seconds (0 without it: a window).
  double connectSeconds() const;
  /// --bench-live N (with --connect): the window, offscreen, timed until N frames came
  /// (robot_bench.h); 0 without it.
  int liveBenchFrames() const;
  /// --help, --version, --bench-scrub, --export, --report or --for: nothing is shown on a screen.
  bool isHeadless() const;
  QString benchFile() const;
  bool wantsBench() const;
  /// The frame to show first (--frame, 0 without it).
  int firstFrame() const;
  /// --theme's value, "" when not given.
  QString theme() const;
  /// --method's value (a word of the method registry: laplace, dwa, exec:COMMAND, ...), "" when
  /// not given.
  QString method() const;
  /// --layout's file (a layout of View → Save Layout…), "" when not given.
  QString layout() const;
  QStringList files() const;

  /// Whether the Qt platform that will be used can show a window: QT_QPA_PLATFORM (or
  /// -platform) names one that needs no display (offscreen, minimal, vnc, eglfs, linuxfb...), or
  /// DISPLAY / WAYLAND_DISPLAY is set for xcb / wayland.
  bool displayAvailable() const;
  /// The line said when no display is found for a window.
  static QString noDisplayLine();

 private:
  QString check() const;

  QCommandLineParser parser_;
  QCommandLineOption help_, version_, bench_, frame_, theme_, method_, layout_, platform_;
  QCommandLineOption connect_, scan_topic_, odom_topic_, record_, for_, bench_live_;
};

}  // namespace apfm::plotter
