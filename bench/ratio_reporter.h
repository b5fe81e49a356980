#pragma once

#include <benchmark/benchmark.h>

#include <map>
#include <string>

namespace apfm::bench {

/// The console table, then one line per benchmark pair: every benchmark of the suite is
/// registered twice, as "<case>/baseline" (the obvious way) and "<case>/ours", and this prints
/// "<case>: baseline <t>, ours <t>, ratio <baseline / ours>" once both have run. A benchmark
/// whose name ends otherwise is shown in the table only.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override;
  void Finalize() override;

 private:
  struct Pair {
    double baseline_ns = 0.0;
    double ours_ns = 0.0;
  };
  std::map<std::string, Pair> pairs_;
};

}  // namespace apfm::bench
