#include <cmath>
#include <csignal>
#include <iostream>
#include <memory>

#include "apfm/bag/recording_file.h"
#include "apfm/input_files.h"
#include "apfm/sim/navigator.h"
#include "apfm/sim/recorder.h"
#include "apfm/sim/room_file.h"
#include "apfm/sim/room_loader.h"
#include "command.h"
#include "method_options.h"
#include "world_options.h"

namespace apfm::cli {
namespace {

volatile std::sig_atomic_t g_stop_signal = 0;

void onStopSignal(int signal_number) { g_stop_signal = signal_number; }

/// SIGINT and SIGTERM are taken between steps, never in the middle of a journal line or of the
/// final write: a run still stepping stops with its journal whole (and recoverable), and a run
/// that has ended is written and its journal removed before the program goes.
class StopSignals {
 public:
  StopSignals() {
    struct sigaction action = {};
    action.sa_handler = onStopSignal;
    sigemptyset(&action.sa_mask);
    ::sigaction(SIGINT, &action, &old_int_);
    ::sigaction(SIGTERM, &action, &old_term_);
  }
  ~StopSignals() {
    ::sigaction(SIGINT, &old_int_, nullptr);
    ::sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction old_int_ = {}, old_term_ = {};
};

}  // namespace

void addSimulateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "simulate",
      "Run the navigation loop in a room file or Gazebo world, write the recording and print a "
      "one-line JSON summary");
  struct Options {
    std::string room, out, robot;
    MethodOptions method;
    WorldOptions world;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("--room", opt->room, "Room file (JSON) or Gazebo world (.sdf, .world)")
      ->required();
  cmd->add_option("--out", opt->out,
                  "Recording to write: RUN.json (forces file) or RUN.mcap (MCAP for Foxglove)")
      ->required();
  cmd->add_option("--robot", opt->robot, "The world's robot model (Gazebo worlds)");
  addMethodOptions(*cmd, opt->method);
  addWorldOptions(*cmd, opt->world, true);
  cmd->callback([opt] {
    bag::recordingFormatFor(opt->out);  // a wrong extension fails before the run, not after it
    const Parameters params = resolveParameters(opt->method);
    std::vector<std::string> warnings;
    const sim::Room room =
        placed(sim::loadRoom(opt->room, params, opt->robot, &warnings, opt->world.model_paths),
               opt->world);
    for (const auto& w : warnings) std::cerr << "apfm: warning: " << w << '\n';

    // Refused before the run rather than after it: the journal beside the output is written
    // from the first step.
    InputFiles::checkOutput(opt->out);
    InputFiles::checkOutput(sim::Recorder::journalPath(opt->out));
    sim::Navigator navigator(room, params);
    // Each frame goes to the recorder as it comes: the navigator need not keep them too.
    navigator.keepNewestFrameOnly();
    sim::Recorder recorder(params, sim::roomToJson(room));
    const StopSignals stop_signals;
    warnings.clear();
    recorder.openJournal(opt->out, &warnings);
    for (const auto& w : warnings) std::cerr << "apfm: warning: " << w << '\n';
    recorder.stream(opt->out);
    while (true) {
      const std::size_t before = navigator.frameCount();
      const bool more = navigator.step();
      // A step whose planner failed records no frame (at step 0 there is none to repeat).
      if (navigator.frameCount() > before) recorder.addFrame(navigator.frames().back());
      if (!more) break;
      if (const int signal_number = g_stop_signal) {
        std::cerr << "apfm: simulate: stopped by "
                  << (signal_number == SIGINT ? "SIGINT" : "SIGTERM") << " after "
                  << navigator.frameCount() << " steps; the journal "
                  << sim::Recorder::journalPath(opt->out) << " keeps them (apfm recover)\n";
        // Die of the signal as the caller asked, the journal left whole for recovery.
        ::signal(signal_number, SIG_DFL);
        ::raise(signal_number);
        return;
      }
    }
    recorder.finish(std::string(sim::statusName(navigator.status())), navigator.pose());
    recorder.write(opt->out);
    if (navigator.status() == sim::NavigationStatus::kPlannerError) {
      std::cerr << "apfm: simulate: " << navigator.plannerError() << '\n';
    }

    auto finiteOrNull = [](double v) {
      return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json();
    };
    nlohmann::ordered_json summary;
    summary["status"] = sim::statusName(navigator.status());
    summary["steps"] = navigator.frameCount();
    summary["path_length"] = navigator.pathLengthM();
    summary["min_clearance"] = finiteOrNull(navigator.minClearanceM());
    std::cout << summary.dump() << '\n';
  });
}

}  // namespace apfm::cli
