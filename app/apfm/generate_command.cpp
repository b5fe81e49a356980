#include <filesystem>
#include <iostream>

#include "apfm/error.h"
#include "apfm/eval/room_generator.h"
#include "apfm/json_file.h"
#include "apfm/sim/room_file.h"
#include "command.h"

namespace apfm::cli {

void addGenerateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "generate", "Write room files of graded difficulty with a goal point, each checked solvable");
  struct Options {
    int count = 10;
    std::string difficulty = "mixed";
    std::uint64_t seed = 1;
    std::string out;
    double robot_width = 0.2;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("--count", opt->count, "How many rooms")->check(CLI::Range(1, 1000000));
  cmd->add_option("--difficulty", opt->difficulty,
                  "easy|medium|hard|dynamic|mixed (mixed: easy, medium, hard in turn)");
  cmd->add_option("--seed", opt->seed, "Random seed: the same seed gives the same rooms");
  cmd->add_option("--robot-width", opt->robot_width, "The disc the solvability check moves (m)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--out", opt->out, "Folder to write the rooms into")->required();
  cmd->callback([opt] {
    const eval::RoomGenerator generator(opt->difficulty, opt->seed, opt->robot_width);
    std::error_code ec;
    std::filesystem::create_directories(opt->out, ec);
    if (ec) throw Error(opt->out + ": cannot create the folder: " + ec.message());
    for (int i = 0; i < opt->count; ++i) {
      const eval::GeneratedRoom room = generator.generate(i);
      const std::string path = (std::filesystem::path(opt->out) / (room.name + ".json")).string();
      writeFileAtomic(path, sim::roomToJson(room.room).dump(2) + "\n");
      std::cout << path << '\n';
    }
  });
}

}  // namespace apfm::cli
