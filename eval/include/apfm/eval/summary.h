#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "apfm/eval/run_metrics.h"
#include "apfm/eval/statistics.h"

namespace apfm::eval {

/// The figures of one group of runs (one method, or one method at one difficulty).
struct GroupSummary {
  std::string method;
  std::string difficulty;  ///< "" for the method's whole group
  int runs = 0;
  Proportion success;  ///< status reached
  Proportion collision;
  Proportion stuck;
  Proportion max_steps;
  Proportion timeout;       ///< status timeout (a benchmark's time limit)
  int scored_runs = 0;      ///< runs with a score
  double mean_score = 0.0;  ///< mean of their scores (NaN with none): a benchmark's figure
  double median_steps = 0.0;
  double median_path_length_m = 0.0;
  double median_path_efficiency = 0.0;  ///< over the runs that reached the goal
  double median_min_clearance_m = 0.0;
  double median_mean_clearance_m = 0.0;
  double median_heading_oscillation_deg = 0.0;
  double median_compute_us = 0.0;  ///< of the runs' mean compute time per scan
};

/// The summary per method and, within each, per difficulty. Methods come in the order of the
/// kernel registry, then apf, then any other name alphabetically; difficulties easy, medium,
/// hard, dynamic, then others. Independent of the order of `rows`, so shards merged give the
/// same summary as one run.
class Summary {
 public:
  explicit Summary(const std::vector<RunMetrics>& rows);

  const std::vector<GroupSummary>& methods() const { return methods_; }
  const std::vector<GroupSummary>& byDifficulty() const { return by_difficulty_; }

  nlohmann::json toJson() const;
  /// A plain-text table for a terminal.
  std::string table() const;
  /// A benchmark's table: per method, runs, success, collision and timeout rates with their 95%
  /// intervals, and the mean score.
  std::string benchmarkTable() const;

 private:
  std::vector<GroupSummary> methods_;
  std::vector<GroupSummary> by_difficulty_;
};

}  // namespace apfm::eval
