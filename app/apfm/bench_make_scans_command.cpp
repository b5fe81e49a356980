#include <cstdio>
#include <filesystem>
#include <iostream>

#include "apfm/bench/room_scans.h"
#include "apfm/json_file.h"
#include "apfm/scan_file.h"
#include "command.h"

namespace apfm::cli {

void addBenchMakeScansCommand(CLI::App& bench) {
  auto* cmd = bench.add_subcommand(
      "make-scans",
      "Write synthetic scan files of the paper's LiDAR in rooms with 0 to 12 obstacles "
      "(room_00.json, ...), the input of `apfm bench fields`");
  struct Options {
    std::string dir;
    std::size_t count = 13;
    std::uint64_t seed = 7;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("dir", opt->dir, "Folder to write into (created)")->required();
  cmd->add_option("--count", opt->count, "Number of scans; scan k has k mod 13 obstacles")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--seed", opt->seed, "Random seed of the synthetic rooms");
  cmd->callback([opt] {
    std::filesystem::create_directories(opt->dir);
    const auto scans = bench::makeRoomScans(opt->count, opt->seed, Parameters{});
    for (std::size_t k = 0; k < scans.size(); ++k) {
      char name[32];
      std::snprintf(name, sizeof name, "room_%02zu.json", k);
      const std::string path = (std::filesystem::path(opt->dir) / name).string();
      writeFileAtomic(path, scanToJson(scans[k]).dump() + "\n");
    }
    std::cout << opt->dir << ": " << scans.size() << " scans\n";
  });
}

}  // namespace apfm::cli
