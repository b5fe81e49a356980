#include <iostream>

#include "apfm/bag/recording_file.h"
#include "apfm/forces_file.h"
#include "apfm/run_resolver.h"
#include "command.h"
#include "method_options.h"

namespace apfm::cli {

void addResolveCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "resolve",
      "Re-solve every scan of a recording or of a paper-node file (with `lidar`) with other "
      "parameters; writes a recording and prints a summary with the frames whose safe direction "
      "changed");
  struct Options {
    std::string in, out;
    MethodOptions method;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("file", opt->in, "Forces file or recording with scans")->required();
  cmd->add_option("--out", opt->out, "Recording to write: OUT.json or OUT.mcap")->required();
  addMethodOptions(*cmd, opt->method);
  cmd->callback([opt] {
    bag::recordingFormatFor(opt->out);
    const Run in = readForcesFile(opt->in);
    // A recording's own parameters are the base the what-if changes; a paper-node file has
    // none, so the defaults (the paper's Table 2) are.
    const Parameters base = in.meta && in.meta->parameters ? *in.meta->parameters : Parameters{};
    const Parameters params = resolveParameters(opt->method, std::nullopt, base);
    const Run out = resolveRun(in, params, opt->in);
    for (const auto& w : in.warnings) std::cerr << "apfm: warning: " << w << '\n';
    for (const auto& w : out.warnings) std::cerr << "apfm: warning: " << w << '\n';
    bag::writeRecording(opt->out, out);
    std::cout << nlohmann::json{{"frames", out.frames.size()},
                                {"changed_safe_direction", changedSafeDirections(in, out)},
                                {"out", opt->out}}
                     .dump()
              << '\n';
  });
}

}  // namespace apfm::cli
