#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <set>

#include "apfm/error.h"
#include "apfm/eval/benchmark.h"
#include "apfm/eval/benchmark_replay.h"
#include "apfm/eval/evaluator.h"
#include "apfm/eval/results_csv.h"
#include "apfm/eval/summary.h"
#include "apfm/json_file.h"
#include "apfm/method_registry.h"
#include "apfm/parameters_file.h"
#include "apfm/sim/room_loader.h"
#include "command.h"
#include "world_options.h"

namespace apfm::cli {
namespace {

std::vector<std::string> splitList(const std::string& list) {
  std::vector<std::string> out;
  std::string item;
  // Blanks around a word go; those inside stay (exec:python3 planner.py).
  for (char c : list + ",") {
    if (c == ',') {
      const auto first = item.find_first_not_of(' '), last = item.find_last_not_of(' ');
      if (first != std::string::npos) out.push_back(item.substr(first, last - first + 1));
      item.clear();
    } else {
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

// A benchmark's summary ends with its table and its context line; our own evaluations print the
// table per difficulty.
void writeSummary(const std::vector<eval::RunMetrics>& rows, const std::string& summary_path,
                  const eval::Benchmark* benchmark = nullptr) {
  const eval::Summary summary(rows);
  if (!summary_path.empty()) writeFileAtomic(summary_path, summary.toJson().dump(2) + "\n");
  if (!benchmark) {
    std::cout << summary.table();
    return;
  }
  std::cout << summary.benchmarkTable();
  if (!benchmark->context().empty()) std::cout << benchmark->context() << "\n";
}

void printWarnings(const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) std::cerr << "evaluate: warning: " << w << "\n";
}

/// The first item of `items` that is there twice, or "".
std::string repeatedItem(const std::vector<std::string>& items) {
  std::set<std::string> seen;
  for (const std::string& item : items) {
    if (!seen.insert(item).second) return item;
  }
  return {};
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
    std::optional<double> planner_timeout;
    std::optional<std::string> planner_cpu;
    std::uint64_t seed = 1;
    std::vector<std::string> merge_inputs;
    WorldOptions world;
    std::string merge_out;
    std::string record_format = "mcap", record_only = "all";
    std::string benchmark;
  };
  // Outputs that would overwrite each other or land where the next evaluate reads its rooms.
  const auto checkOutputPaths = [](const Options& o) {
    namespace fs = std::filesystem;
    const auto same = [](const std::string& a, const std::string& b) {
      std::error_code ec;
      return !a.empty() && !b.empty() &&
             fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec) && !ec;
    };
    if (same(o.out, o.summary)) {
      throw Error("evaluate: --out and --summary are the same file (" + o.out + ")");
    }
    if (same(o.record, o.rooms)) {
      throw Error("evaluate: --record " + o.record +
                  " is the --rooms folder: its recordings' rooms would be read as rooms next time");
    }
    const std::pair<const char*, const std::string*> outputs[] = {{"--out", &o.out},
                                                                  {"--summary", &o.summary}};
    for (const auto& [name, path] : outputs) {
      if (path->empty()) continue;
      const fs::path parent = fs::path(*path).parent_path();
      if (same(parent.empty() ? "." : parent.string(), o.record)) {
        throw Error(std::string("evaluate: ") + name + " " + *path +
                    " is in the --record folder, where the runs are written");
      }
      const std::string ext = fs::path(*path).extension().string();
      if ((ext == ".json" || sim::isWorldFile(*path)) &&
          same(parent.empty() ? "." : parent.string(), o.rooms)) {
        throw Error(std::string("evaluate: ") + name + " " + *path +
                    " is in the --rooms folder: the next evaluate would read it as a room");
      }
    }
  };
  auto opt = std::make_shared<Options>();
  auto* rooms_opt =
      cmd->add_option("--rooms", opt->rooms, "Folder of room files (or Gazebo worlds)");
  auto* gen = cmd->add_option("--generate", opt->generate, "Generate N rooms in memory instead")
                  ->check(CLI::Range(1, 1000000));
  rooms_opt->excludes(gen);
  cmd->add_option("--difficulty", opt->difficulty,
                  "With --generate: easy|medium|hard|dynamic|mixed");
  cmd->add_option("--seed", opt->seed, "With --generate: the seed (default 1)");
  cmd->add_option(
      "--methods,--kernels", opt->kernels,
      "Comma-separated methods: " + methodWordsText() + " (--kernels is the older name)");
  cmd->add_option("--planner-timeout", opt->planner_timeout,
                  "exec: planners: the longest wait for an answer (s, default 5)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--planner-cpu", opt->planner_cpu,
                  "exec: planners: auto (a fast planner shares its run's CPU) or any (never "
                  "pinned, for a planner with threads of its own)")
      ->check(CLI::IsMember({"auto", "any"}));
  cmd->add_option("--params", opt->params, "Parameters file: the base of every run");
  cmd->add_option("--jobs", opt->jobs, "Threads (default: every core)")->check(CLI::Range(1, 4096));
  cmd->add_option("--out", opt->out, "results.csv to write");
  cmd->add_option("--summary", opt->summary, "summary.json to write");
  cmd->add_option("--record", opt->record, "Folder for every run's recording and room");
  cmd->add_option("--record-format", opt->record_format,
                  "With --record: mcap (zstd, the default) or json (the paper's schema)");
  cmd->add_option("--record-only", opt->record_only,
                  "With --record: all runs (the default) or only the failures (not reached)");
  cmd->add_option("--model-path", opt->world.model_paths,
                  "With --rooms: folder searched first for a Gazebo world's model:// URIs "
                  "(repeatable)")
      ->take_all()
      ->allow_extra_args(false);
  cmd->add_option("--goal", opt->world.goal,
                  "With --rooms: X,Y, the goal point of every room (world frame, m)");
  cmd->add_option("--shard", opt->shard, "I/N: run every N-th room from the I-th (0 <= I < N)");
  cmd->add_option("--benchmark", opt->benchmark,
                  "A protocol: a built-in name (barn) or a protocol file; with --rooms DIR, its "
                  "start, goal, rules, robot, per-method parameters and score");

  auto* merge = cmd->add_subcommand("merge", "Combine the results.csv of shards into one summary");
  merge->add_option("results", opt->merge_inputs, "results.csv files of the shards")->required();
  merge->add_option("--summary", opt->summary, "summary.json to write");
  merge->add_option("--out", opt->merge_out, "merged results.csv to write");
  merge->add_option("--benchmark", opt->benchmark,
                    "The shards' benchmark: print its table and context line");
  merge->callback([opt, checkOutputPaths] {
    Options outputs;
    outputs.out = opt->merge_out;
    outputs.summary = opt->summary;
    checkOutputPaths(outputs);
    std::vector<eval::RunMetrics> rows;
    // A shard given twice, or two shards holding the same run, would count runs twice.
    std::map<std::string, std::string> shard_of_file;
    std::map<std::pair<std::string, std::string>, std::string> shard_of_run;
    for (const auto& f : opt->merge_inputs) {
      std::error_code ec;
      const std::string same = std::filesystem::weakly_canonical(f, ec).string();
      if (const auto [at, added] = shard_of_file.emplace(ec ? f : same, f); !added) {
        throw Error("evaluate merge: " + f + " is given twice" +
                    (at->second == f ? std::string() : " (also as " + at->second + ")"));
      }
      auto part = eval::readResultsCsv(f);
      for (const auto& row : part) {
        const auto [at, added] = shard_of_run.emplace(std::pair(row.room, row.method), f);
        if (!added && at->second != f) {
          throw Error("evaluate merge: " + at->second + " and " + f + " overlap: both hold room " +
                      row.room + " with " + row.method);
        }
      }
      rows.insert(rows.end(), part.begin(), part.end());
    }
    if (!opt->merge_out.empty()) eval::writeResultsCsv(opt->merge_out, rows);
    if (opt->benchmark.empty()) {
      writeSummary(rows, opt->summary);
    } else {
      const eval::Benchmark benchmark = eval::Benchmark::load(opt->benchmark);
      writeSummary(rows, opt->summary, &benchmark);
    }
  });

  cmd->callback([cmd, merge, opt, checkOutputPaths] {
    if (merge->parsed()) return;
    if (opt->out.empty()) throw Error("evaluate: --out results.csv is required");
    const bool is_benchmark = !opt->benchmark.empty();
    if (is_benchmark && opt->rooms.empty()) {
      throw Error("evaluate: --benchmark needs --rooms DIR (the benchmark's worlds)");
    }
    // Our own evaluations follow the built-in `rooms` protocol: the defaults, but fair gains
    // for apf (the parameters file's own defaults stay those of formats.md).
    const eval::Benchmark protocol =
        eval::Benchmark::load(is_benchmark ? opt->benchmark : std::string("rooms"));
    const nlohmann::json user = opt->params.empty() ? nlohmann::json() : readJsonFile(opt->params);
    const std::vector<std::string> methods = splitList(opt->kernels);
    if (methods.empty()) throw Error("evaluate: --methods names no method");
    if (const std::string twice = repeatedItem(methods); !twice.empty()) {
      throw Error("evaluate: --methods names " + twice + " twice");
    }
    checkOutputPaths(*opt);
    std::map<std::string, Parameters> per_method;
    for (const auto& m : methods) {
      Parameters& p = per_method[m] = protocol.parametersFor(m, user, opt->params);
      if (opt->planner_timeout) p.planner_timeout = *opt->planner_timeout;
      if (opt->planner_cpu) p.planner_cpu = *opt->planner_cpu;
    }
    const Parameters params = per_method.begin()->second;
    std::vector<eval::GeneratedRoom> rooms;
    std::vector<std::string> skipped;
    if (opt->generate > 0) {
      rooms = eval::RoomGenerator(opt->difficulty, opt->seed, params).generate(0, opt->generate);
    } else if (!opt->rooms.empty()) {
      rooms = eval::loadRoomDir(opt->rooms, params, opt->world.model_paths, &skipped);
      for (auto& room : rooms) room.room = placed(std::move(room.room), opt->world);
    } else {
      throw Error("evaluate: give --rooms DIR or --generate N");
    }
    printWarnings(skipped);
    if (cmd->count("--shard") > 0) {
      const auto [index, count] = eval::parseShard(opt->shard);
      rooms = eval::shard(std::move(rooms), index, count);
    }
    for (auto& room : rooms) protocol.prepare(room);
    std::vector<std::string> warnings;
    const auto reference = protocol.readReference(opt->rooms, &warnings);
    eval::Evaluator evaluator(methods, params, opt->jobs);
    evaluator.setMethodParameters(per_method);
    if (opt->record_only != "all" && opt->record_only != "failures") {
      throw Error("--record-only '" + opt->record_only + "': want all or failures");
    }
    if (!opt->record.empty()) {
      evaluator.setRecordDir(opt->record);
      evaluator.setRecordFormat(opt->record_format);
      evaluator.setRecordOnlyFailures(opt->record_only == "failures");
    }
    evaluator.setProgress(printProgress);
    auto rows = evaluator.run(rooms);
    protocol.score(rows, reference, &warnings);
    printWarnings(warnings);
    eval::writeResultsCsv(opt->out, rows);
    if (is_benchmark) {
      // What the plotter needs to rebuild a run that was not recorded.
      namespace fs = std::filesystem;
      eval::BenchmarkReplay replay;
      replay.benchmark =
          fs::exists(opt->benchmark) ? fs::absolute(opt->benchmark).string() : opt->benchmark;
      replay.rooms = fs::absolute(opt->rooms).string();
      replay.params = opt->params.empty() ? std::string() : fs::absolute(opt->params).string();
      for (const auto& dir : opt->world.model_paths) {
        replay.model_paths.push_back(fs::absolute(dir).string());
      }
      if (!opt->world.goal.empty() && !rooms.empty()) replay.goal_m = rooms.front().room.goal();
      replay.writeFor(opt->out);
    }
    writeSummary(rows, opt->summary, is_benchmark ? &protocol : nullptr);
    (void)cmd;
  });
}

}  // namespace apfm::cli
