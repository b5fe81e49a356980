#pragma once

#include <string>
#include <vector>

#include "apfm/eval/run_metrics.h"

namespace apfm::eval {

/// results.csv: a header row, then one row per run, numbers with 17 significant digits so they
/// read back exactly. Columns: room, difficulty, method, status, steps, path_length_m,
/// path_efficiency, min_clearance_m, mean_clearance_m, heading_oscillation_deg,
/// mean_compute_us, max_compute_us, time_s, score (empty: not scored). Files of the first 12
/// columns (written before time_s and score) read too.
std::string resultsToCsv(const std::vector<RunMetrics>& rows);
/// Writes atomically (temporary file, then rename). Throws apfm::Error.
void writeResultsCsv(const std::string& path, const std::vector<RunMetrics>& rows);
/// Throws apfm::Error "<path>: line L: <what>" on a malformed file.
std::vector<RunMetrics> readResultsCsv(const std::string& path);
std::vector<RunMetrics> parseResultsCsv(const std::string& text, const std::string& source);

}  // namespace apfm::eval
