#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "apfm/eval/run_metrics.h"

namespace apfm::eval {

/// What a benchmark's results.csv needs to rebuild any of its runs: the protocol, the folder of
/// worlds and the user's parameters file. `evaluate --benchmark` writes it beside the CSV as
/// `<results.csv>.benchmark.json`; the plotter's results window reads it to replay a run that
/// was not recorded (formats.md's runs are deterministic: the same world, protocol and
/// parameters give the same run).
class BenchmarkReplay {
 public:
  std::string benchmark;  ///< a built-in name (barn) or an absolute path to a protocol file
  std::string rooms;      ///< the folder of worlds, absolute
  std::string params;     ///< the `--params` file, absolute, or ""
  std::vector<std::string> model_paths;   ///< `--model-path` folders, absolute
  std::optional<Eigen::Vector2d> goal_m;  ///< `--goal` (world frame), when given

  /// The file that goes with `csv_path`.
  static std::string pathFor(const std::string& csv_path);
  /// Reads the file beside `csv_path`; nullopt when there is none. Throws apfm::Error naming
  /// the file and the key on a malformed one.
  static std::optional<BenchmarkReplay> forResults(const std::string& csv_path);
  /// Writes this beside `csv_path` (through the atomic writer). Throws apfm::Error.
  void writeFor(const std::string& csv_path) const;

  /// The run of `method` in the world named `room` (its file stem in `rooms`) as the
  /// evaluation made it, with its recording written into `dir` (created) as
  /// `<room>_<method>.mcap`. Returns the recording's path; `metrics`, when given, gets the
  /// run's row (scored as the evaluation scored it). Throws apfm::Error naming the file.
  std::string record(const std::string& room, const std::string& method, const std::string& dir,
                     RunMetrics* metrics = nullptr) const;
};

}  // namespace apfm::eval
