#include <iostream>

#include "apfm/bag/recording_file.h"
#include "apfm/sim/journal_reader.h"
#include "command.h"

namespace apfm::cli {

void addRecoverCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "recover", "Turn the journal of a killed run (RUN.json.journal) into a recording");
  struct Options {
    std::string journal, out;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("journal", opt->journal, "The journal, RUN.json.journal")->required();
  cmd->add_option("--out", opt->out, "The recording to write (.json or .mcap)")->required();
  cmd->callback([opt] {
    bag::recordingFormatFor(opt->out);
    const Run run = sim::readJournal(opt->journal);
    for (const auto& w : run.warnings) std::cerr << "apfm: warning: " << w << '\n';
    bag::writeRecording(opt->out, run);
    std::cout << nlohmann::json{{"frames", run.frames.size()},
                                {"status", run.meta->status},
                                {"out", opt->out}}
                     .dump()
              << '\n';
  });
}

}  // namespace apfm::cli
