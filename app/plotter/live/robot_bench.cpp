#include "live/robot_bench.h"

#include <QApplication>
#include <QChartView>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFile>
#include <QTimer>
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <ctime>
#include <iterator>
#include <vector>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include "bench_percentile.h"
#include "live/robot_controller.h"
#include "main_window.h"
#include "paint_watcher.h"
#include "panels/forces_panel.h"
#include "panels/frame_details_panel.h"
#include "panels/room_panel.h"
#include "panels/room_view.h"
#include "panels/scan_panel.h"
#include "panels/series_panel.h"
#include "plotter_command_line.h"
#include "run_model.h"

namespace apfm::plotter {
namespace {

// A pass of the event loop longer than this is a stall (the goal's 16 ms: a display frame).
constexpr double kStallMs = 16.0;

/// The calling thread's CPU time (ns): what it worked, as opposed to waited for a core.
std::int64_t threadCpuNs() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<std::int64_t>(now.tv_sec) * 1'000'000'000 + now.tv_nsec;
}

std::int64_t steadyNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

/// A line of /proc/self/status in kB ("VmRSS", "VmHWM"); 0 where there is none.
long long statusKb(const char* key) {
  QFile status(QStringLiteral("/proc/self/status"));
  if (!status.open(QIODevice::ReadOnly)) return 0;
  const QByteArray wanted = QByteArray(key) + ':';
  for (const QByteArray& line : status.readAll().split('\n')) {
    if (line.startsWith(wanted))
      return line.mid(wanted.size()).trimmed().split(' ').front().toLongLong();
  }
  return 0;
}

QString ms(double value) { return QString::number(value, 'f', 2); }

}  // namespace

int runRobotBench(const PlotterCommandLine& command_line, QTextStream& out, QTextStream& err) {
  const int wanted = command_line.liveBenchFrames();
  MainWindow window;
  window.resize(1600, 900);
  window.show();
  // The empty window drawn and settled: what the session adds is measured from here.
  QElapsedTimer settle;
  settle.start();
  // The Series tab raised over the Forces, as a user watching a robot has it: the scan, the
  // path, the series over the last minutes and the details on screen.
  auto* series_dock = window.findChild<QDockWidget*>(QStringLiteral("seriesDock"));
  // Once the layout is in place: a raise before it is undone by the tabs' own order.
  while (settle.elapsed() < 300) QApplication::processEvents(QEventLoop::AllEvents, 50);
  if (series_dock) series_dock->raise();
  while (settle.elapsed() < 1000) QApplication::processEvents(QEventLoop::AllEvents, 50);
  const long long rss_empty_kb = statusKb("VmRSS");
  const long long anon_empty_kb = statusKb("RssAnon");
  const long long file_empty_kb = statusKb("RssFile");

  // Every panel, the Series (a tab beside the Forces) included: a panel counts where it is
  // shown when a frame is (PaintWatcher), and each must have painted that frame for it to count
  // as drawn.
  PaintWatcher watcher;
  watcher.watch(QStringLiteral("scan"), {window.scanPanel()->currentView()->viewport()});
  watcher.watch(QStringLiteral("forces"), {window.forcesPanel()->currentView()->viewport()});
  watcher.watch(QStringLiteral("room"), {window.roomPanel()->view()->viewport()});
  watcher.watch(QStringLiteral("details"), window.detailsPanel()->findChildren<QWidget*>());
  QList<QWidget*> series;
  for (int m = 0; m < SeriesPanel::kMetrics; ++m) {
    series << window.seriesPanel()->metricView(m)->viewport();
  }
  watcher.watch(QStringLiteral("series"), series);

  RunModel* model = window.model();
  RobotController* robot = window.robot();
  std::int64_t pending_arrival_ns = 0;  // of the frame shown and not yet drawn; 0: none
  std::vector<double> latency_ms;
  std::vector<double> gap_ms;
  std::vector<double> gap_cpu_ms;    // the GUI thread's own CPU in each gap
  long long superseded = 0;          // shown, then replaced by a newer one before it was drawn
  std::vector<int> cpu_over_frames;  // the frame count at each pass of over 16 ms of CPU
  QObject::connect(model, &RunModel::frameChanged, &window, [&](int index) {
    if (!robot->follows() || index != model->frameCount() - 1) return;
    if (pending_arrival_ns != 0) ++superseded;
    pending_arrival_ns = robot->newestArrivalNs();
    watcher.reset();
  });

  // The watchdog: a 1 ms timer on the GUI thread. A gap between its ticks is a time the loop
  // could not run (the longest is the longest stall); a tick after every panel painted the
  // frame shown ends that frame's latency.
  QTimer tick;
  tick.setTimerType(Qt::PreciseTimer);
  tick.setInterval(1);
  std::int64_t last_tick_ns = 0;
  std::int64_t last_tick_cpu_ns = 0;
  std::int64_t last_frame_ns = steadyNs();
  // The anonymous memory's peak, read about once a second (VmHWM is only kept for the whole).
  long long anon_peak_kb = statusKb("RssAnon");
  std::int64_t last_memory_ns = 0;
  int last_count = 0;
  int code = 0;
  QObject::connect(&tick, &QTimer::timeout, &window, [&] {
    const std::int64_t now = steadyNs();
    const std::int64_t cpu = threadCpuNs();
    if (last_tick_ns != 0 && model->frameCount() > 0) {
      gap_ms.push_back(static_cast<double>(now - last_tick_ns) / 1e6);
      gap_cpu_ms.push_back(static_cast<double>(cpu - last_tick_cpu_ns) / 1e6);
      if (gap_cpu_ms.back() > kStallMs) cpu_over_frames.push_back(model->frameCount());
    }
    last_tick_ns = now;
    last_tick_cpu_ns = cpu;
    if (pending_arrival_ns != 0 && watcher.allPainted()) {
      latency_ms.push_back(static_cast<double>(now - pending_arrival_ns) / 1e6);
      pending_arrival_ns = 0;
    }
    if (now - last_memory_ns > 1'000'000'000) {
      last_memory_ns = now;
      anon_peak_kb = std::max(anon_peak_kb, statusKb("RssAnon"));
    }
    if (model->frameCount() != last_count) {
      last_count = model->frameCount();
      last_frame_ns = now;
    }
    const bool done = model->frameCount() >= wanted && pending_arrival_ns == 0;
    // A frame shown and never drawn by some panel in 5 s: the panels named rather than a wait
    // for ever (the server sends on).
    const bool undrawn = pending_arrival_ns != 0 && now - pending_arrival_ns > 5'000'000'000;
    if (done || undrawn || now - last_frame_ns > 30'000'000'000) {
      if (undrawn) {
        err << "frame " << model->currentIndex() << " not drawn in 5 s by "
            << watcher.missing().join(QLatin1Char(',')) << Qt::endl;
      }
      if (!done) code = 1;
      QCoreApplication::exit(code);
    }
  });
  robot->connectTo(command_line.connectUrl(), command_line.scanTopic(), command_line.odomTopic());
  tick.start();
  QElapsedTimer wall;
  wall.start();
  QApplication::exec();
  const double seconds = static_cast<double>(wall.elapsed()) / 1000.0;
  const long long rss_peak_kb = statusKb("VmHWM");
  const long long rss_end_kb = statusKb("VmRSS");
  const long long anon_end_kb = statusKb("RssAnon");
  anon_peak_kb = std::max(anon_peak_kb, anon_end_kb);
  const long long file_end_kb = statusKb("RssFile");
  const std::uint64_t dropped = robot->droppedFrames();
  const QStringList watched = watcher.shown();
  robot->disconnectFromRobot();
  if (code != 0) {
    err << command_line.connectUrl() << ": " << model->frameCount() << " of " << wanted
        << " frames, then none for 30 s" << Qt::endl;
  }

  const auto frames = static_cast<std::size_t>(model->frameCount());
  const std::size_t scan_bytes = model->run().scans.bytes();
  // A frame's own data: its compact scan, its time and its pose (x, y, yaw).
  const std::size_t own_bytes = scan_bytes + frames * 4 * sizeof(double);
  out << "url " << command_line.connectUrl() << '\n';
  out << "window " << window.width() << 'x' << window.height() << " panels "
      << watched.join(QLatin1Char(',')) << '\n';
  out << "frames " << frames << " in " << QString::number(seconds, 'f', 1) << " s\n";
  out << "drawn " << latency_ms.size() << " superseded " << superseded << " dropped " << dropped
      << '\n';
  out << "latency_median_ms " << ms(benchPercentile(latency_ms, 0.5)) << '\n';
  out << "latency_p95_ms " << ms(benchPercentile(latency_ms, 0.95)) << '\n';
  out << "latency_max_ms " << ms(benchPercentile(latency_ms, 1.0)) << '\n';
  out << "stall_max_ms " << ms(benchPercentile(gap_ms, 1.0)) << '\n';
  out << "stall_p99_ms " << ms(benchPercentile(gap_ms, 0.99)) << '\n';
  // On a loaded machine a gap is mostly waiting for a core: the GUI thread's own work in it is
  // what the program blocks the loop with.
  out << "stall_cpu_median_ms " << ms(benchPercentile(gap_cpu_ms, 0.5)) << '\n';
  // Most ticks find nothing to do: the median of the passes that did work (over 1 ms of CPU,
  // the timer's own period) is the typical frame's cost.
  std::vector<double> busy_cpu_ms;
  std::copy_if(gap_cpu_ms.begin(), gap_cpu_ms.end(), std::back_inserter(busy_cpu_ms),
               [](double g) { return g > 1.0; });
  out << "busy_passes " << busy_cpu_ms.size() << " cpu_median_ms "
      << ms(benchPercentile(busy_cpu_ms, 0.5)) << '\n';
  out << "stall_cpu_max_ms " << ms(benchPercentile(gap_cpu_ms, 1.0)) << '\n';
  out << "stall_cpu_p99_ms " << ms(benchPercentile(gap_cpu_ms, 0.99)) << '\n';
  out << "stalls_cpu_over_16ms " << cpu_over_frames.size() << '\n';
  // Which passes those were: the first frame's (every panel's first drawing) or later ones.
  QStringList over_at;
  for (int f : cpu_over_frames) over_at << QString::number(f);
  out << "stalls_cpu_over_16ms_at_frames "
      << (over_at.isEmpty() ? QStringLiteral("-") : over_at.join(QLatin1Char(','))) << '\n';
  out << "stalls_over_16ms "
      << std::count_if(gap_ms.begin(), gap_ms.end(), [](double g) { return g > kStallMs; })
      << " of " << gap_ms.size() << " ticks\n";
  out << "scans_stored " << model->run().scans.size() << '\n';
  out << "frames_own_kb " << own_bytes / 1024 << '\n';
  out << "rss_empty_kb " << rss_empty_kb << '\n';
  out << "rss_peak_kb " << rss_peak_kb << '\n';
  out << "rss_end_kb " << rss_end_kb << '\n';
  // What the session added of the process's own memory (anonymous: heaps, buffers) and of the
  // libraries' pages it came to use (file-backed: code and fonts mapped, shared and clean).
  out << "rss_anon_empty_kb " << anon_empty_kb << " rss_anon_peak_kb " << anon_peak_kb
      << " rss_anon_end_kb " << anon_end_kb << " rss_file_empty_kb " << file_empty_kb
      << " rss_file_end_kb " << file_end_kb << '\n';
  // Where the session's memory is: the frames' and their facts' structs (their arrays are
  // reserved ahead, RunModel::appendFrame: only what is written is resident), what malloc holds in
  // use in its heaps (uordblks), in use in chunks of their own (mmapped, as reserved) and free
  // in its heaps (fragments); then what the process keeps once malloc gave back its free pages.
  out << "frames_structs_kb " << frames * sizeof(apfm::Frame) / 1024 << " facts_structs_kb "
      << model->facts().frames.size() * sizeof(FrameFacts) / 1024 << '\n';
#ifdef __GLIBC__
  const struct mallinfo2 heap = mallinfo2();
  out << "malloc_heap_in_use_kb " << heap.uordblks / 1024 << " malloc_mmapped_kb "
      << heap.hblkhd / 1024 << " malloc_heap_free_kb " << heap.fordblks / 1024 << '\n';
  malloc_trim(0);
  out << "rss_after_trim_kb " << statusKb("VmRSS") << '\n';
#endif
  const auto ratio = [own_bytes](double kb) {
    return QString::number(own_bytes ? kb * 1024.0 / static_cast<double>(own_bytes) : 0.0, 'f', 3);
  };
  const double above = static_cast<double>(rss_peak_kb - rss_empty_kb);
  const double anon_above = static_cast<double>(anon_peak_kb - anon_empty_kb);
  out << "rss_above_empty_kb " << static_cast<long long>(above) << " anon_above_empty_kb "
      << static_cast<long long>(anon_above) << '\n';
  // As the bag path's figure is taken: the whole resident size. Beside it the anonymous part,
  // without the library pages first read while drawing (code, fonts: file-backed, shared,
  // dropped and read again as the system needs).
  out << "memory_ratio " << ratio(above) << '\n';
  out << "memory_ratio_anon " << ratio(anon_above) << Qt::endl;
  return code;
}

}  // namespace apfm::plotter
