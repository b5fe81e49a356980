#include <QApplication>
#include <QFileInfo>
#include <QStatusBar>
#include <QTextStream>
#include <QTimer>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#ifdef __GLIBC__
#include <malloc.h>
#endif

#include "apfm/fifo_notice.h"
#include "error_line.h"
#include "export/export_command.h"
#include "live/live_controller.h"
#include "live/robot_bench.h"
#include "live/robot_controller.h"
#include "live/robot_record_command.h"
#include "main_window.h"
#include "plotter_command_line.h"
#include "run_loader.h"
#include "run_model.h"
#include "scrub_bench.h"
#include "signal_quitter.h"
#include "window_layout.h"

namespace apfm::plotter {

int runPlotter(int argc, char** argv) {
#ifdef __GLIBC__
  // glibc gives each thread that allocates an arena of its own (the connection's decoding, the
  // painting and measuring threads): an hour of a live robot left 3.7 MB free in their pages,
  // one arena 1.2 MB (docs/performance.md). Those threads allocate little, and their small
  // blocks come from their own caches (tcache) without the arena's lock.
  mallopt(M_ARENA_MAX, 1);
#endif
  // The command line is checked before QApplication exists: a usage error, or a window asked
  // for without a display, must be one line and exit 2, not Qt's abort for a missing platform.
  apfm::FifoNotice::enable("apfm-plotter");
  QStringList arguments;
  for (int i = 0; i < argc; ++i) arguments << QString::fromLocal8Bit(argv[i]);
  PlotterCommandLine command_line;
  if (const QString error = command_line.parse(arguments); !error.isEmpty()) {
    std::fprintf(stderr, "%s\n", errorLine(error).toLocal8Bit().constData());
    return 2;
  }
  if (!command_line.isHeadless() && !command_line.displayAvailable()) {
    std::fprintf(stderr, "%s\n", PlotterCommandLine::noDisplayLine().toLocal8Bit().constData());
    return 2;
  }
  // Help, version, the benchmark and exports draw nothing on a screen: without a display (and
  // for help and version always) they run on the offscreen platform.
  const bool text_only = command_line.wantsHelp() || command_line.wantsVersion();
  if (command_line.isHeadless() && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") &&
      (text_only || command_line.wantsBench() || command_line.liveBenchFrames() > 0 ||
       !command_line.displayAvailable())) {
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
  if (command_line.wantsHelp()) command_line.parser().showHelp(0);
  if (command_line.wantsVersion()) command_line.parser().showVersion();

  QTextStream out(stdout);
  QTextStream err(stderr);
  if (command_line.wantsBench()) return runScrubBench(command_line.benchFile(), out, err);
  if (exportRequested(command_line.parser())) {
    return runExportCommand(command_line.parser(), out, err);
  }
  if (command_line.wantsConnect() && command_line.connectSeconds() > 0) {
    return runRobotRecordCommand(command_line, out, err);
  }
  if (command_line.wantsConnect() && command_line.liveBenchFrames() > 0) {
    return runRobotBench(command_line, out, err);
  }

  // SIGTERM and Ctrl+C quit as the window's close does, so that live journals are removed.
  SignalQuitter quitter;
  MainWindow window;
  if (!command_line.theme().isEmpty()) window.setTheme(Theme::byName(command_line.theme()));
  if (!command_line.method().isEmpty()) window.live()->setMethod(command_line.method());
  if (!command_line.layout().isEmpty() &&
      !WindowLayout::loadShowingErrors(window, command_line.layout())) {
    err << errorLine("apfm-plotter: " + window.statusBar()->currentMessage()) << Qt::endl;
  }
  window.show();
  // After the window is up: a bar in the window, never a question before the file opens.
  QTimer::singleShot(0, window.live(), &LiveController::offerRecovery);
  if (command_line.wantsConnect()) {
    window.robot()->connectTo(command_line.connectUrl(), command_line.scanTopic(),
                              command_line.odomTopic(), command_line.recordPath());
  }
  const QStringList files = command_line.files();
  if (!files.isEmpty()) {
    const int first_frame = command_line.firstFrame();
    QObject::connect(
        window.loader(), &RunLoader::loaded, &window,
        [&window, &err, first_frame] {
          RunModel* model = window.model();
          if (first_frame >= model->frameCount() && model->frameCount() > 0) {
            // Said, not silently clamped: the user asked for a frame the run does not have.
            const QString message =
                QObject::tr("--frame %1: past the end of %2, whose last frame is %3")
                    .arg(first_frame)
                    .arg(QFileInfo(model->source()).fileName())
                    .arg(model->frameCount() - 1);
            err << errorLine("apfm-plotter: " + message) << Qt::endl;
            window.statusBar()->showMessage(errorLine(message));
          }
          model->setCurrentIndex(first_frame);
        },
        Qt::SingleShotConnection);
    QStringList paths;
    for (const QString& file : files) paths.append(QFileInfo(file).absoluteFilePath());
    window.openFiles(paths);
  }
  return QApplication::exec();
}

}  // namespace apfm::plotter

int main(int argc, char** argv) { return apfm::plotter::runPlotter(argc, argv); }
