#include <iostream>

#include "apfm/bench/paper_file.h"
#include "command.h"

namespace apfm::cli {

void addBenchMakeFileCommand(CLI::App& bench) {
  auto* cmd = bench.add_subcommand(
      "make-file",
      "Write a forces file in the paper's node format (synthetic rooms, pretty-printed with four "
      "spaces); 300 scans give the 53 MB file of the loading benchmark");
  struct Options {
    std::string out;
    std::size_t scans = 300;
    std::uint64_t seed = 1;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("out", opt->out, "File to write")->required();
  cmd->add_option("--scans", opt->scans, "Number of scans (frames)")->check(CLI::Range(1, 100000));
  cmd->add_option("--seed", opt->seed, "Random seed of the synthetic rooms");
  cmd->callback([opt] {
    const std::size_t bytes = bench::writePaperForcesFile(opt->out, opt->scans, opt->seed);
    std::cout << opt->out << ": " << opt->scans << " scans, " << bytes << " bytes\n";
  });
}

}  // namespace apfm::cli
