#pragma once

#include <optional>
#include <string>

namespace apfm::eval {

/// What one run of one method in one room measured: one row of results.csv.
struct RunMetrics {
  std::string room;        ///< the room's name (file stem or generated name)
  std::string difficulty;  ///< easy, medium, hard, dynamic, or "" for rooms read from files
  std::string method;      ///< a kernel name (laplace, gaussian, ...) or apf
  std::string status;      ///< reached, collision, stuck, max_steps, timeout
  int steps = 0;           ///< frames recorded
  double path_length_m = 0.0;
  double path_efficiency = 0.0;          ///< straight start-goal distance / path length, in [0, 1]
  double min_clearance_m = 0.0;          ///< smallest gap robot disc - shapes along the path
  double mean_clearance_m = 0.0;         ///< mean gap at the scan poses
  double heading_oscillation_deg = 0.0;  ///< mean |change of safe angle| between steps
  double mean_compute_us = 0.0;          ///< planner time per scan, mean (timing: not reproducible)
  double max_compute_us = 0.0;           ///< and the largest
  double time_s = 0.0;                   ///< simulated seconds the run took (Navigator::timeS)
  std::optional<double> score;           ///< a scored benchmark's score of the run (BARN's)

  /// Everything but the timings, which vary between runs and machines.
  bool sameOutcome(const RunMetrics& o) const;
};

}  // namespace apfm::eval
