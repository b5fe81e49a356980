#include <cmath>
#include <iostream>
#include <memory>

#include "apfm/bag/recording_file.h"
#include "apfm/sim/navigator.h"
#include "apfm/sim/recorder.h"
#include "apfm/sim/room_file.h"
#include "apfm/sim/room_loader.h"
#include "command.h"
#include "method_options.h"

namespace apfm::cli {

void addSimulateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "simulate",
      "Run the navigation loop in a room file or Gazebo world, write the recording and print a "
      "one-line JSON summary");
  struct Options {
    std::string room, out, robot;
    MethodOptions method;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("--room", opt->room, "Room file (JSON) or Gazebo world (.sdf, .world)")
      ->required();
  cmd->add_option("--out", opt->out,
                  "Recording to write: RUN.json (forces file) or RUN.mcap (MCAP for Foxglove)")
      ->required();
  cmd->add_option("--robot", opt->robot, "The world's robot model (Gazebo worlds)");
  addMethodOptions(*cmd, opt->method);
  cmd->callback([opt] {
    bag::recordingFormatFor(opt->out);  // a wrong extension fails before the run, not after it
    const Parameters params = resolveParameters(opt->method);
    std::vector<std::string> warnings;
    const sim::Room room = sim::loadRoom(opt->room, params, opt->robot, &warnings);
    for (const auto& w : warnings) std::cerr << "apfm: warning: " << w << '\n';

    sim::Navigator navigator(room, params);
    sim::Recorder recorder(params, sim::roomToJson(room));
    recorder.openJournal(opt->out);
    recorder.stream(opt->out);
    while (true) {
      const bool more = navigator.step();
      recorder.addFrame(navigator.frames().back());
      if (!more) break;
    }
    recorder.finish(std::string(sim::statusName(navigator.status())), navigator.pose());
    recorder.write(opt->out);

    auto finiteOrNull = [](double v) {
      return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json();
    };
    nlohmann::ordered_json summary;
    summary["status"] = sim::statusName(navigator.status());
    summary["steps"] = navigator.frames().size();
    summary["path_length"] = navigator.pathLengthM();
    summary["min_clearance"] = finiteOrNull(navigator.minClearanceM());
    std::cout << summary.dump() << '\n';
  });
}

}  // namespace apfm::cli
