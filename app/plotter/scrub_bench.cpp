#include "scrub_bench.h"

#include <QAbstractItemView>
#include <QApplication>
#include <QChartView>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTableWidget>
#include <QTimer>
#include <algorithm>
#include <ctime>
#include <vector>

#include "bench_percentile.h"
#include "main_window.h"
#include "paint_watcher.h"
#include "panels/chart_panel.h"
#include "panels/forces_panel.h"
#include "panels/frame_details_panel.h"
#include "panels/room_panel.h"
#include "panels/room_view.h"
#include "panels/scan_panel.h"
#include "run_loader.h"
#include "run_model.h"

namespace apfm::plotter {

namespace {

double processCpuMs() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) * 1e3 + static_cast<double>(now.tv_nsec) / 1e6;
}

}  // namespace

int runScrubBench(const QString& path, QTextStream& out, QTextStream& err) {
  MainWindow window;
  window.resize(1600, 900);
  window.show();

  QEventLoop wait;
  bool ok = false;
  QObject::connect(window.loader(), &RunLoader::loaded, &wait, [&] {
    ok = true;
    wait.quit();
  });
  QObject::connect(window.loader(), &RunLoader::failed, &wait,
                   [&](const QString&, const QString& message) {
                     err << message << Qt::endl;
                     wait.quit();
                   });
  PaintWatcher watcher;
  watcher.watch(QStringLiteral("scan"), {window.scanPanel()->currentView()->viewport()});
  watcher.watch(QStringLiteral("forces"), {window.forcesPanel()->currentView()->viewport()});
  watcher.watch(QStringLiteral("room"), {window.roomPanel()->view()->viewport()});
  watcher.watch(QStringLiteral("details"), window.detailsPanel()->findChildren<QWidget*>());
  QApplication::processEvents();

  // From the open to frame 0 painted in every panel: what the user waits for.
  QElapsedTimer opening;
  opening.start();
  window.loader()->load(path);
  wait.exec();
  if (!ok) return 1;
  watcher.reset();
  while (!watcher.allPainted() && opening.elapsed() < 60'000) {
    QApplication::processEvents(QEventLoop::AllEvents);
  }
  const double first_frame_ms = static_cast<double>(opening.nsecsElapsed()) / 1e6;
  RunModel* model = window.model();
  if (model->frameCount() < 2) {
    err << path << ": the bench needs at least two frames" << Qt::endl;
    return 1;
  }

  std::vector<double> cpu_ms;
  const auto switchTo = [&](int index) {
    watcher.reset();
    const double cpu_start = processCpuMs();
    QElapsedTimer clock;
    clock.start();
    model->setCurrentIndex(index);
    // Qt Charts and the graphics views repaint through posted events: run the loop until each
    // watched view has painted this frame (a second's safety net for a view that never does).
    while (!watcher.allPainted() && clock.elapsed() < 1000) {
      QApplication::processEvents(QEventLoop::AllEvents);
    }
    if (!watcher.allPainted() && qEnvironmentVariableIsSet("APFM_BENCH_DEBUG")) {
      qWarning("frame %d: not painted: %s", index, qPrintable(watcher.missing().join(", ")));
    }
    const double wall_ms = static_cast<double>(clock.nsecsElapsed()) / 1e6;
    cpu_ms.push_back(processCpuMs() - cpu_start);
    return wall_ms;
  };

  switchTo(model->frameCount() - 1);  // warm-up: caches, fonts, first layout
  switchTo(0);
  cpu_ms.clear();
  std::vector<double> times_ms;
  // Every frame and back for files of up to 300 frames; a longer run (a bag, 20,000 steps) is
  // sampled evenly over its whole length with the same number of switches, late frames (the
  // longest paths so far) included.
  const int last = model->frameCount() - 1;
  const int stride = std::max(1, (last + 299) / 300);
  for (int i = stride; i <= last; i += stride) times_ms.push_back(switchTo(i));
  for (int i = last - stride; i >= 0; i -= stride) times_ms.push_back(switchTo(i));

  out << "file " << path << '\n';
  out << "window " << window.width() << 'x' << window.height() << " panels 4\n";
  out << "frames " << model->frameCount() << " switches " << times_ms.size() << '\n';
  out << "first_frame_ms " << QString::number(first_frame_ms, 'f', 1) << '\n';
  out << "median_ms " << QString::number(benchPercentile(times_ms, 0.5), 'f', 2) << '\n';
  out << "p95_ms " << QString::number(benchPercentile(times_ms, 0.95), 'f', 2) << '\n';
  out << "max_ms " << QString::number(benchPercentile(times_ms, 1.0), 'f', 2) << '\n';
  // CPU time of the whole process (the raster engine's helper threads too) per switch: the
  // work done, which unlike wall time does not grow when other programs load the machine.
  out << "median_cpu_ms " << QString::number(benchPercentile(cpu_ms, 0.5), 'f', 2) << '\n';
  out << "p95_cpu_ms " << QString::number(benchPercentile(cpu_ms, 0.95), 'f', 2) << Qt::endl;
  return 0;
}

}  // namespace apfm::plotter
