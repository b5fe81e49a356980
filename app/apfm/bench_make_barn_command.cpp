#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "apfm/bench/barn_worlds.h"
#include "apfm/error.h"
#include "apfm/json_file.h"
#include "apfm/sim/world_importer.h"
#include "command.h"

namespace apfm::cli {

void addBenchMakeBarnCommand(CLI::App& bench) {
  auto* cmd = bench.add_subcommand(
      "make-barn",
      "Write COUNT BARN-like worlds (world_0.world, ...: BARN's grid, cylinders and <state> "
      "poses) and their optimal_paths.csv, made from the BARN worlds of a folder by mirroring "
      "and moving cylinders: the input of a timed `evaluate --benchmark barn`");
  struct Options {
    std::string from = "samples/benchmarks/barn", out;
    int count = 300;
    std::uint64_t seed = 1;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("out", opt->out, "Folder to write into (created)")->required();
  cmd->add_option("--from", opt->from, "Folder of BARN worlds with their optimal_paths.csv");
  cmd->add_option("--count", opt->count, "Worlds to write")->check(CLI::Range(1, 100000));
  cmd->add_option("--seed", opt->seed, "Random seed of the moves");
  cmd->callback([opt] {
    namespace fs = std::filesystem;
    std::map<std::string, double> lengths;
    {
      const std::string csv = (fs::path(opt->from) / "optimal_paths.csv").string();
      std::istringstream in(readTextFile(csv));
      std::string line;
      std::getline(in, line);  // header
      while (std::getline(in, line)) {
        const auto comma = line.find(',');
        if (comma == std::string::npos) continue;
        lengths["world_" + line.substr(0, comma)] = std::stod(line.substr(comma + 1));
      }
    }
    std::vector<bench::BarnLayout> sources;
    for (const auto& [name, length] : lengths) {
      const std::string path = (fs::path(opt->from) / (name + ".world")).string();
      if (!fs::is_regular_file(path)) continue;
      const sim::ImportedWorld world = sim::importWorld(path, Parameters{});
      bench::BarnLayout layout;
      for (const auto& shape : world.room.obstacles()) {
        layout.cylinders_m.push_back(shape->boundingCircle().center_m);
      }
      layout.optimal_path_length_m = length;
      sources.push_back(std::move(layout));
    }
    if (sources.empty())
      throw Error(opt->from + ": no world_N.world with a row in optimal_paths.csv");
    fs::create_directories(opt->out);
    std::string csv = "world,optimal_path_length_m\n";
    for (int i = 0; i < opt->count; ++i) {
      const auto& source = sources[static_cast<std::size_t>(i) % sources.size()];
      const int variant = i / static_cast<int>(sources.size());
      const bench::BarnLayout layout = bench::barnVariant(source, variant, opt->seed);
      writeFileAtomic((fs::path(opt->out) / ("world_" + std::to_string(i) + ".world")).string(),
                      bench::barnWorldSdf(layout));
      csv += std::to_string(i) + "," + std::to_string(layout.optimal_path_length_m) + "\n";
    }
    writeFileAtomic((fs::path(opt->out) / "optimal_paths.csv").string(), csv);
    std::cout << opt->out << ": " << opt->count << " worlds from " << sources.size() << "\n";
  });
}

}  // namespace apfm::cli
