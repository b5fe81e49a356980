#include "command.h"

namespace apfm::cli {

void addBenchCommand(CLI::App& app) {
  auto* bench = app.add_subcommand(
      "bench", "Benchmarks: each runs the obvious way (baseline) beside ours and prints the ratio");
  bench->require_subcommand(1);
  addBenchFieldsCommand(*bench);
  addBenchLoadCommand(*bench);
  addBenchMakeBarnCommand(*bench);
  addBenchMakeFileCommand(*bench);
  addBenchMakeScansCommand(*bench);
  addBenchRaycastCommand(*bench);
  addBenchBagCommands(*bench);
}

}  // namespace apfm::cli
