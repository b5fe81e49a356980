#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "apfm/bench/cpu_stopwatch.h"
#include "apfm/error.h"
#include "apfm/planner.h"
#include "apfm/scan_file.h"
#include "command.h"
#include "method_options.h"

namespace apfm::cli {
namespace {

// The worst field difference between two solutions, relative as the spec measures it
// (|a - b| / max(1, |b|)), b the reference.
double worstDifference(const Solution& ours, const Solution& ref) {
  double worst = 0.0;
  for (std::size_t i = 0; i < ref.total.size(); ++i) {
    for (auto [a, b] : {std::pair{ours.repulsive[i], ref.repulsive[i]},
                        std::pair{ours.attractive[i], ref.attractive[i]},
                        std::pair{ours.total[i], ref.total[i]}}) {
      worst = std::max(worst, std::abs(a - b) / std::max(1.0, std::abs(b)));
    }
  }
  return worst;
}

// Scans per CPU second of `solveOne` cycling through the scans, in slices of about 0.1 s, until
// `seconds` have run. `elapsed` and `count` carry over between calls so that the two sides can
// take turns.
template <typename SolveOne>
void runSlice(const std::vector<Scan>& scans, SolveOne solveOne, double& elapsed,
              std::size_t& count) {
  // The thread's CPU clock is a system call on some machines: read it once per 512 scans or
  // more, so that it costs nothing next to the work it times.
  bench::CpuStopwatch watch;
  std::size_t done = 0;
  do {
    for (std::size_t batch = 0; batch < 512; batch += scans.size()) {
      for (const Scan& s : scans) solveOne(s);
      done += scans.size();
    }
  } while (watch.seconds() < 0.1);
  elapsed += watch.seconds();
  count += done;
}

}  // namespace

void addBenchFieldsCommand(CLI::App& bench) {
  auto* cmd = bench.add_subcommand(
      "fields",
      "Solve scans with the spec's literal planner (baseline) and ours, check they agree, and "
      "print scans per CPU second; the last line is `scans_per_s N` (ours)");
  struct Options {
    std::vector<std::string> scans;
    double seconds = 2.0;
    MethodOptions method;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("scans", opt->scans, "Scan files (JSON)")->required();
  cmd->add_option("--seconds", opt->seconds, "CPU seconds per side")->check(CLI::Range(0.1, 600.0));
  addMethodOptions(*cmd, opt->method);
  cmd->callback([opt] {
    std::vector<Scan> scans;
    for (const auto& path : opt->scans) scans.push_back(readScanFile(path));
    const Parameters params = resolveParameters(opt->method, scans.front().range_max_m);
    const auto ref = makeReferencePlanner(params);
    const auto fast = makePlanner(params);

    double worst = 0.0;
    std::size_t same_safe = 0, obstacles_min = SIZE_MAX, obstacles_max = 0, obstacles_sum = 0;
    for (const Scan& s : scans) {
      const Solution a = fast->solve(s), b = ref->solve(s);
      worst = std::max(worst, worstDifference(a, b));
      same_safe += a.safe_index == b.safe_index && a.obstacles.size() == b.obstacles.size();
      obstacles_min = std::min(obstacles_min, b.obstacles.size());
      obstacles_max = std::max(obstacles_max, b.obstacles.size());
      obstacles_sum += b.obstacles.size();
    }
    std::printf(
        "scans: %zu files, %zu beams (first), %zu to %zu obstacles (mean %.1f), kernel %s\n",
        scans.size(), scans.front().size(), obstacles_min, obstacles_max,
        static_cast<double>(obstacles_sum) / static_cast<double>(scans.size()),
        params.kernel.c_str());
    std::printf(
        "agreement: worst field difference %.2e (spec: 1e-9), same obstacles and safe "
        "beam in %zu of %zu\n",
        worst, same_safe, scans.size());

    Solution out;
    std::size_t sink = 0;
    double t_ref = 0, t_fast = 0, t_alloc = 0;
    std::size_t n_ref = 0, n_fast = 0, n_alloc = 0;
    // The sides take turns, so that a change in the machine's load falls on all of them alike.
    while (t_ref < opt->seconds || t_fast < opt->seconds || t_alloc < opt->seconds) {
      runSlice(
          scans, [&](const Scan& s) { sink += ref->solve(s).safe_index; }, t_ref, n_ref);
      runSlice(
          scans,
          [&](const Scan& s) {
            fast->solveInto(s, out);
            sink += out.safe_index;
          },
          t_fast, n_fast);
      runSlice(
          scans, [&](const Scan& s) { sink += fast->solve(s).safe_index; }, t_alloc, n_alloc);
    }
    const double ref_rate = static_cast<double>(n_ref) / t_ref;
    const double fast_rate = static_cast<double>(n_fast) / t_fast;
    const double alloc_rate = static_cast<double>(n_alloc) / t_alloc;
    std::printf("baseline (literal spec, solve): %.0f scans/s\n", ref_rate);
    std::printf("ours (solve, a new Solution each scan): %.0f scans/s (%.1fx)\n", alloc_rate,
                alloc_rate / ref_rate);
    std::printf("ours (solveInto, buffers reused): %.0f scans/s (%.1fx)\n", fast_rate,
                fast_rate / ref_rate);
    std::printf("ratio %.1f\n", fast_rate / ref_rate);
    std::printf("(checksum %zu)\n", sink % 1000);
    std::printf("scans_per_s %.0f\n", fast_rate);
    if (same_safe != scans.size() || !(worst <= 1e-9)) {
      throw Error("the fast planner disagrees with the reference on these scans");
    }
  });
}

}  // namespace apfm::cli
