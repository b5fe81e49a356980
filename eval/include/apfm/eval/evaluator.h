#pragma once

#include <functional>
#include <string>
#include <vector>

#include "apfm/eval/room_generator.h"
#include "apfm/eval/run_metrics.h"
#include "apfm/parameters.h"

namespace apfm::eval {

/// Runs every method in every room, in parallel, and measures each run (the paper's "evaluation
/// framework" at scale). Results come in room order, then method order, whatever the number of
/// threads: the same inputs give the same rows, timings apart.
class Evaluator {
 public:
  /// `methods`: kernel names and/or "apf" (throws apfm::Error for an unknown one). `params` is
  /// the base every run starts from; `jobs` <= 0 uses every core.
  Evaluator(std::vector<std::string> methods, Parameters params, int jobs = 0);

  /// Writes each run's recording and its room file into `dir` (created if needed).
  void setRecordDir(std::string dir) { record_dir_ = std::move(dir); }
  /// Called from worker threads (serialized) after each run with (done, total).
  void setProgress(std::function<void(std::size_t, std::size_t)> progress) {
    progress_ = std::move(progress);
  }

  std::vector<RunMetrics> run(const std::vector<GeneratedRoom>& rooms) const;
  /// One run; the parameters for `method` are `params` with its method and kernel set.
  RunMetrics runOne(const GeneratedRoom& room, const std::string& method) const;
  Parameters parametersFor(const std::string& method) const;

 private:
  std::vector<std::string> methods_;
  Parameters params_;
  int jobs_;
  std::string record_dir_;
  std::function<void(std::size_t, std::size_t)> progress_;
};

/// The rooms of a folder: every `.json` room file and Gazebo world in it, by file name; a name
/// ending `_easy`, `_medium`, `_hard` or `_dynamic` gives the difficulty. Throws apfm::Error.
std::vector<GeneratedRoom> loadRoomDir(const std::string& dir, const Parameters& params,
                                       const std::vector<std::string>& model_paths = {});

/// Every `count`-th room from `index` (the shard index/count of a sweep).
std::vector<GeneratedRoom> shard(std::vector<GeneratedRoom> rooms, int index, int count);

}  // namespace apfm::eval
