#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "apfm/error.h"
#include "apfm/eval/evaluator.h"
#include "apfm/eval/results_csv.h"
#include "apfm/eval/summary.h"
#include "apfm/json_file.h"
#include "apfm/parameters_file.h"
#include "command.h"

namespace apfm::cli {
namespace {

std::vector<std::string> splitList(const std::string& list) {
  std::vector<std::string> out;
  std::string item;
  for (char c : list + ",") {
    if (c == ',') {
      if (!item.empty()) out.push_back(item);
      item.clear();
    } else if (c != ' ') {
      item += c;
    }
  }
  return out;
}

// A bar on a terminal; on a pipe or a log file, a line at every tenth.
void printProgress(std::size_t done, std::size_t total) {
  static const bool tty = ::isatty(STDERR_FILENO);
  if (tty) {
    const int width = 40;
    const int filled = static_cast<int>(width * done / std::max<std::size_t>(total, 1));
    std::fprintf(stderr, "\r[%s%s] %zu/%zu runs", std::string(filled, '#').c_str(),
                 std::string(width - filled, ' ').c_str(), done, total);
    if (done == total) std::fputc('\n', stderr);
  } else if (done == total || (total >= 10 && done % (total / 10) == 0)) {
    std::fprintf(stderr, "evaluate: %zu/%zu runs\n", done, total);
  }
}

void writeSummary(const std::vector<eval::RunMetrics>& rows, const std::string& summary_path) {
  const eval::Summary summary(rows);
  if (!summary_path.empty()) writeFileAtomic(summary_path, summary.toJson().dump(2) + "\n");
  std::cout << summary.table();
}

}  // namespace

void addEvaluateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "evaluate",
      "Run every method in every room and summarize success, collisions, path "
      "efficiency, clearance, oscillation and compute time per method and difficulty");
  struct Options {
    std::string rooms, out, summary, record, params, kernels = "laplace", shard,
                                                     difficulty = "mixed";
    int generate = 0, jobs = 0;
    std::uint64_t seed = 1;
    std::vector<std::string> merge_inputs;
    std::string merge_out;
    std::string record_format = "mcap", record_only = "all";
  };
  auto opt = std::make_shared<Options>();
  auto* rooms_opt =
      cmd->add_option("--rooms", opt->rooms, "Folder of room files (or Gazebo worlds)");
  auto* gen = cmd->add_option("--generate", opt->generate, "Generate N rooms in memory instead");
  rooms_opt->excludes(gen);
  cmd->add_option("--difficulty", opt->difficulty,
                  "With --generate: easy|medium|hard|dynamic|mixed");
  cmd->add_option("--seed", opt->seed, "With --generate: the seed (default 1)");
  cmd->add_option("--kernels", opt->kernels,
                  "Comma-separated methods: laplace, gaussian, sech, logistic, apf");
  cmd->add_option("--params", opt->params, "Parameters file: the base of every run");
  cmd->add_option("--jobs", opt->jobs, "Threads (default: every core)");
  cmd->add_option("--out", opt->out, "results.csv to write");
  cmd->add_option("--summary", opt->summary, "summary.json to write");
  cmd->add_option("--record", opt->record, "Folder for every run's recording and room");
  cmd->add_option("--record-format", opt->record_format,
                  "With --record: mcap (zstd, the default) or json (the paper's schema)");
  cmd->add_option("--record-only", opt->record_only,
                  "With --record: all runs (the default) or only the failures (not reached)");
  cmd->add_option("--shard", opt->shard, "I/N: run every N-th room from the I-th (0 <= I < N)");

  auto* merge = cmd->add_subcommand("merge", "Combine the results.csv of shards into one summary");
  merge->add_option("results", opt->merge_inputs, "results.csv files of the shards")->required();
  merge->add_option("--summary", opt->summary, "summary.json to write");
  merge->add_option("--out", opt->merge_out, "merged results.csv to write");
  merge->callback([opt] {
    std::vector<eval::RunMetrics> rows;
    for (const auto& f : opt->merge_inputs) {
      auto part = eval::readResultsCsv(f);
      rows.insert(rows.end(), part.begin(), part.end());
    }
    if (!opt->merge_out.empty()) eval::writeResultsCsv(opt->merge_out, rows);
    writeSummary(rows, opt->summary);
  });

  cmd->callback([cmd, merge, opt] {
    if (merge->parsed()) return;
    if (opt->out.empty()) throw Error("evaluate: --out results.csv is required");
    const Parameters params = opt->params.empty() ? Parameters{} : readParametersFile(opt->params);
    std::vector<eval::GeneratedRoom> rooms;
    if (opt->generate > 0) {
      rooms = eval::RoomGenerator(opt->difficulty, opt->seed, params.robot_width)
                  .generate(0, opt->generate);
    } else if (!opt->rooms.empty()) {
      rooms = eval::loadRoomDir(opt->rooms, params);
    } else {
      throw Error("evaluate: give --rooms DIR or --generate N");
    }
    if (!opt->shard.empty()) {
      int index = -1, count = 0;
      char extra = 0;
      if (std::sscanf(opt->shard.c_str(), "%d/%d%c", &index, &count, &extra) != 2) {
        throw Error("--shard '" + opt->shard + "': want I/N, such as 0/4");
      }
      rooms = eval::shard(std::move(rooms), index, count);
    }
    eval::Evaluator evaluator(splitList(opt->kernels), params, opt->jobs);
    if (opt->record_only != "all" && opt->record_only != "failures") {
      throw Error("--record-only '" + opt->record_only + "': want all or failures");
    }
    if (!opt->record.empty()) {
      evaluator.setRecordDir(opt->record);
      evaluator.setRecordFormat(opt->record_format);
      evaluator.setRecordOnlyFailures(opt->record_only == "failures");
    }
    evaluator.setProgress(printProgress);
    const auto rows = evaluator.run(rooms);
    eval::writeResultsCsv(opt->out, rows);
    writeSummary(rows, opt->summary);
    (void)cmd;
  });
}

}  // namespace apfm::cli
