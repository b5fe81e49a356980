#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QTextStream>
#include <cstring>

#include "main_window.h"
#include "scrub_bench.h"

namespace {

/// The platform must be chosen before QApplication exists, so this looks at argv by hand.
bool wantsHeadless(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--bench-scrub") == 0) return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  if (wantsHeadless(argc, argv) && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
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
      "FILE is a forces file (the paper's ROS 2 node format) or a recording of `apfm simulate`."));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("The file to open."),
                               QStringLiteral("[FILE]"));
  QCommandLineOption bench(QStringLiteral("bench-scrub"),
                           QStringLiteral("Time frame switches with repaint over FILE."),
                           QStringLiteral("FILE"));
  bench.setFlags(QCommandLineOption::HiddenFromHelp);
  parser.addOption(bench);
  parser.process(app);

  QTextStream out(stdout);
  QTextStream err(stderr);
  if (parser.isSet(bench)) return runScrubBench(parser.value(bench), out, err);

  const QStringList files = parser.positionalArguments();
  if (files.size() > 1) {
    err << "apfm-plotter: give at most one FILE (see --help)" << Qt::endl;
    return 2;
  }
  MainWindow window;
  window.show();
  if (!files.isEmpty()) window.openFile(QFileInfo(files.front()).absoluteFilePath());
  return QApplication::exec();
}
