#include <iostream>

#include "apfm/bag/recording_file.h"
#include "apfm/bag/run_reader.h"
#include "apfm/error.h"
#include "apfm/method_registry.h"
#include "apfm/run_resolver.h"
#include "command.h"
#include "method_options.h"

namespace apfm::cli {

void addResolveCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "resolve",
      "Solve every scan of a ROS 2 bag, or re-solve those of a recording or of a paper-node file "
      "(with `lidar`), with the given parameters and any method (one without fields, such as "
      "dwa or exec:, re-decides the frames in order from their poses, scans and recorded "
      "motion); writes a recording and prints a summary with the frames whose safe direction "
      "(or velocity command) changed");
  struct Options {
    std::string in, out;
    bag::LoadOptions load;
    MethodOptions method;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("file", opt->in, "Bag (folder, .db3, .mcap), forces file or recording with scans")
      ->required();
  cmd->add_option("--out", opt->out, "Recording to write: OUT.json or OUT.mcap")->required();
  cmd->add_option("--scan-topic", opt->load.topics.scan_topic,
                  "A bag's LaserScan topic (default: the only one, or /scan)");
  cmd->add_option("--odom-topic", opt->load.topics.odom_topic,
                  "A bag's Odometry topic (default: the only one, or /odom; none: no poses)");
  addMethodOptions(*cmd, opt->method);
  cmd->callback([opt] {
    bag::recordingFormatFor(opt->out);
    // float32 scans, as the bag holds them: half the memory of doubles, the same readings.
    opt->load.compact_scans = true;
    const Run in = bag::loadRun(opt->in, opt->load);
    // A recording's own parameters are the base the what-if changes; a paper-node file or a bag
    // has none, so the defaults (the paper's Table 2) are, with a bag's sensor range.
    const ResolveBase base = resolveBase(in);
    const Parameters params = resolveParameters(opt->method, base.sensor_range_m, base.parameters);
    // What the plotter shows for a frame that records no safe direction (a bag's): its scan
    // solved with the base, which is what `changed_safe_direction` compares such a frame with.
    const Parameters shown =
        resolveParameters(MethodOptions{}, base.sensor_range_m, base.parameters);
    const bool shown_solves = methodByName(methodWord(shown)).fields != nullptr;
    for (const auto& w : in.warnings) std::cerr << "apfm: warning: " << w << '\n';
    const bag::ResolvedRecording out =
        bag::writeResolvedRecording(opt->out, in, params, opt->in, shown_solves ? &shown : nullptr);
    for (const auto& w : out.warnings) std::cerr << "apfm: warning: " << w << '\n';
    std::cout << nlohmann::json{{"frames", out.frames},
                                {"changed_safe_direction", out.changed_safe_direction},
                                {"out", opt->out}}
                     .dump()
              << '\n';
  });
}

}  // namespace apfm::cli
