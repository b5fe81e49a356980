#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

#include "apfm/bag/recording_file.h"
#include "apfm/bag/run_reader.h"
#include "apfm/bench/stopwatch.h"
#include "apfm/error.h"
#include "apfm/forces_file.h"
#include "apfm/run_resolver.h"
#include "command.h"

namespace apfm::cli {
namespace {

// The reference scripts live in the source tree's tests/npm (their node_modules from `npm ci`).
const std::string kNpmDir = APFM_NPM_DIR;

std::string shellQuoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

void runNode(const std::string& script, const std::string& args) {
  const std::string cmd = "node " + shellQuoted(kNpmDir + "/" + script) + " " + args;
  if (std::system(cmd.c_str()) != 0) {
    throw Error(script + ": failed (node and `npm ci` in " + kNpmDir + " are needed)");
  }
}

// The median of `repeat` timings of fn(), each after prepare() (not timed).
template <typename Fn, typename Prepare>
double median(int repeat, Fn fn, Prepare prepare) {
  std::vector<double> t;
  for (int i = 0; i < repeat; ++i) {
    prepare();
    bench::Stopwatch w;
    fn();
    t.push_back(w.seconds());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

template <typename Fn>
double median(int repeat, Fn fn) {
  return median(repeat, fn, [] {});
}

}  // namespace

void addBenchBagCommands(CLI::App& bench) {
  auto* make = bench.add_subcommand(
      "make-bag",
      "Write the one-hour benchmark bag (36,000 LaserScans of 360 beams at 10 Hz, 108,000 "
      "odometry messages, zstd MCAP) with the reference MCAP writer (node, tests/npm)");
  auto out = std::make_shared<std::string>();
  make->add_option("out", *out, "MCAP file to write")->required();
  make->callback([out] {
    runNode("make_hour_bag.js", shellQuoted(*out));
    std::cout << *out << ": " << std::filesystem::file_size(*out) / 1'000'000 << " MB\n";
  });

  auto* cmd = bench.add_subcommand(
      "bag",
      "Time `apfm inspect` and `apfm resolve` (read, decode, solve every scan, write) on a bag "
      "beside the official TypeScript MCAP reader reading and decoding every message");
  struct Options {
    std::string bag;
    int repeat = 3;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("bag", opt->bag, "MCAP bag (apfm bench make-bag)")->required();
  cmd->add_option("--repeat", opt->repeat, "Runs per figure (the median is printed)")
      ->check(CLI::Range(1, 100));
  cmd->callback([opt] {
    const std::string result =
        (std::filesystem::temp_directory_path() / "apfm_bench_bag_baseline.json").string();
    const double baseline_s = median(opt->repeat, [&] {
      runNode("read_bag_baseline.js", shellQuoted(opt->bag) + " > " + shellQuoted(result));
    });
    std::ifstream base_file(result);
    const nlohmann::json base = nlohmann::json::parse(base_file, nullptr, false);
    const double base_read_s =
        base.is_object() ? base.value("read_decode_s", baseline_s) : baseline_s;

    const double inspect_s = median(opt->repeat, [&] { (void)bag::inspectBag(opt->bag); });
    const std::string mcap_out =
        (std::filesystem::temp_directory_path() / "apfm_bench_bag_resolved.mcap").string();
    std::size_t frames = 0;
    const auto resolve = [&] {
      // What `apfm resolve BAG --out OUT.mcap` does.
      bag::LoadOptions load;
      load.compact_scans = true;
      const Run in = bag::loadRun(opt->bag, load);
      Parameters params;
      Frame scratch;
      if (const Frame* first = in.frames.empty() ? nullptr : &in.frameAt(0, scratch);
          first && first->scan && first->scan->range_max_m) {
        params.range_max = *first->scan->range_max_m;
      }
      frames = bag::writeResolvedRecording(mcap_out, in, params, opt->bag).frames;
    };
    // Into a new file, as a first resolve writes; and over the file of the run before, where
    // the kernel frees the old file's 200 MB as the new one takes its name (about 50 ms).
    const double resolve_s =
        median(opt->repeat, resolve, [&] { std::filesystem::remove(mcap_out); });
    const double overwrite_s = median(opt->repeat, resolve);
    std::filesystem::remove(mcap_out);
    std::printf("bag: %s (%.1f MB, %zu scans)\n", opt->bag.c_str(),
                static_cast<double>(std::filesystem::file_size(opt->bag)) / 1e6, frames);
    std::printf(
        "baseline (@mcap/core + rosmsg2-serialization, read and decode every message): "
        "%.3f s in-script, %.3f s with node's start\n",
        base_read_s, baseline_s);
    std::printf("apfm inspect (summary only):   %.4f s  ratio %.4fx  (goal <= 0.05x)\n", inspect_s,
                inspect_s / base_read_s);
    std::printf(
        "apfm resolve into a new file (read, decode, solve, write MCAP): %.3f s  ratio %.3fx  "
        "(goal <= 0.5x)\n",
        resolve_s, resolve_s / base_read_s);
    std::printf("apfm resolve over the file it wrote before: %.3f s  ratio %.3fx\n", overwrite_s,
                overwrite_s / base_read_s);
  });
}

}  // namespace apfm::cli
