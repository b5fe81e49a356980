#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QTextStream>
#include <QTimer>
#include <cstring>
#include <string>
#include <vector>

#include "export/export_command.h"
#include "live/live_controller.h"
#include "main_window.h"
#include "run_loader.h"
#include "run_model.h"
#include "scrub_bench.h"

namespace {

/// The platform must be chosen before QApplication exists, so this looks at argv by hand.
/// --help and --version print and exit, so they need no display either.
bool wantsHeadless(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    for (const char* flag : {"--bench-scrub", "--help", "-h", "--help-all", "--version", "-v"}) {
      if (std::strcmp(argv[i], flag) == 0) return true;
    }
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  if (wantsHeadless(argc, argv) && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
  }
  // An export needs no window: without a display it draws on the offscreen platform.
  if (wantsExport(argc, argv) && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") &&
      qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY")) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
  }
  // QApplication takes "--style NAME" for a widget style and drops it from argv; the figure style
  // of --export and --report is renamed before it can (the parser knows both names).
  std::vector<std::string> renamed;
  renamed.reserve(static_cast<std::size_t>(argc));
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--style" || arg.rfind("--style=", 0) == 0) {
      renamed.push_back("--figure-style" + arg.substr(7));
      argv[i] = renamed.back().data();
    }
  }
  QApplication app(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("APFM"));
  QApplication::setApplicationName(QStringLiteral("apfm-plotter"));
  QApplication::setApplicationDisplayName(QStringLiteral("APFM Plotter"));
  QApplication::setApplicationVersion(QStringLiteral(APFM_VERSION));
  QApplication::setDesktopFileName(QStringLiteral("apfm-plotter"));
  QApplication::setWindowIcon(QIcon(QStringLiteral(":/apfm/apfm-plotter.svg")));

  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral(
      "Replays runs of the Laplace APFM: LiDAR scans, forces and the robot's path.\n"
      "FILE is a forces file (the paper's ROS 2 node format) or a recording of `apfm simulate`;\n"
      "a room file or a Gazebo world (.sdf, .world) opens a live simulation of it."));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("The file to open."),
                               QStringLiteral("[FILE]"));
  QCommandLineOption bench(QStringLiteral("bench-scrub"),
                           QStringLiteral("Time frame switches with repaint over FILE."),
                           QStringLiteral("FILE"));
  bench.setFlags(QCommandLineOption::HiddenFromHelp);
  parser.addOption(bench);
  QCommandLineOption frame(QStringLiteral("frame"),
                           QStringLiteral("Show frame N of FILE first (frames count from 0)."),
                           QStringLiteral("N"), QStringLiteral("0"));
  parser.addOption(frame);
  QCommandLineOption theme(QStringLiteral("theme"),
                           QStringLiteral("Colours: light or dark (kept for the next start)."),
                           QStringLiteral("NAME"));
  parser.addOption(theme);
  addExportOptions(parser);
  parser.process(app);

  QTextStream out(stdout);
  QTextStream err(stderr);
  if (parser.isSet(bench)) return runScrubBench(parser.value(bench), out, err);
  if (exportRequested(parser)) return runExportCommand(parser, out, err);

  const QStringList files = parser.positionalArguments();
  if (files.size() > 1) {
    err << "apfm-plotter: give at most one FILE (see --help)" << Qt::endl;
    return 2;
  }
  bool frame_ok = false;
  const int first_frame = parser.value(frame).toInt(&frame_ok);
  if (!frame_ok || first_frame < 0) {
    err << "apfm-plotter: --frame: not a frame number: " << parser.value(frame) << Qt::endl;
    return 2;
  }
  if (parser.isSet(theme) && parser.value(theme) != QLatin1String("light") &&
      parser.value(theme) != QLatin1String("dark")) {
    err << "apfm-plotter: --theme: light or dark, not " << parser.value(theme) << Qt::endl;
    return 2;
  }

  MainWindow window;
  if (parser.isSet(theme)) window.setTheme(Theme::byName(parser.value(theme)));
  window.show();
  // After the window is up, so that the question has a parent to sit on.
  QTimer::singleShot(0, window.live(), &LiveController::offerRecovery);
  if (!files.isEmpty()) {
    QObject::connect(
        window.loader(), &RunLoader::loaded, &window,
        [&window, first_frame] { window.model()->setCurrentIndex(first_frame); },
        Qt::SingleShotConnection);
    window.openFile(QFileInfo(files.front()).absoluteFilePath());
  }
  return QApplication::exec();
}
