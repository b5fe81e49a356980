#include "ratio_reporter.h"

#include <cstdio>

namespace apfm::bench {
namespace {

// CPU time per iteration, in nanoseconds, whatever unit the benchmark is shown in. CPU rather
// than wall time: on a shared machine the wall clock also counts other processes' turns.
double nanoseconds(const benchmark::BenchmarkReporter::Run& run) {
  return run.GetAdjustedCPUTime() * 1e9 / benchmark::GetTimeUnitMultiplier(run.time_unit);
}

}  // namespace

void RatioReporter::ReportRuns(const std::vector<Run>& runs) {
  ConsoleReporter::ReportRuns(runs);
  for (const Run& run : runs) {
    if (run.error_occurred || run.run_type != Run::RT_Iteration) continue;
    // The family name without its arguments ("fields/ours/360" -> case "fields", side "ours").
    const std::string name = run.run_name.function_name;
    const auto slash = name.rfind('/');
    if (slash == std::string::npos) continue;
    const std::string side = name.substr(slash + 1);
    const std::string key = name.substr(0, slash) + run.run_name.args;
    if (side == "baseline") pairs_[key].baseline_ns = nanoseconds(run);
    if (side == "ours") pairs_[key].ours_ns = nanoseconds(run);
  }
}

void RatioReporter::Finalize() {
  ConsoleReporter::Finalize();
  std::printf("\n%-40s %14s %14s %8s\n", "pair", "baseline", "ours", "ratio");
  for (const auto& [key, p] : pairs_) {
    if (p.baseline_ns <= 0.0 || p.ours_ns <= 0.0) continue;
    std::printf("%-40s %11.0f ns %11.0f ns %7.1fx\n", key.c_str(), p.baseline_ns, p.ours_ns,
                p.baseline_ns / p.ours_ns);
  }
}

}  // namespace apfm::bench
