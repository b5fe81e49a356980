#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "apfm/eval/room_generator.h"
#include "apfm/eval/run_metrics.h"
#include "apfm/external_planner.h"
#include "apfm/parameters.h"

namespace apfm::eval {

/// Runs every method in every room, in parallel, and measures each run (the paper's "evaluation
/// framework" at scale). Results come in room order, then method order, whatever the number of
/// threads: the same inputs give the same rows, timings apart.
class Evaluator {
 public:
  /// `methods`: words of the method registry (throws apfm::Error for an unknown one; run()
  /// throws when there is no method at all). `params` is the base every run starts from;
  /// `jobs` <= 0 uses every core.
  Evaluator(std::vector<std::string> methods, Parameters params, int jobs = 0);

  /// The parameters of each named method (a benchmark's), instead of `params`; parametersFor
  /// still sets the method and kernel. A method not in the map starts from `params`.
  void setMethodParameters(std::map<std::string, Parameters> per_method) {
    per_method_ = std::move(per_method);
  }
  /// A method outside the registry (a Python callable, ...), evaluated after the named ones: its
  /// rows are named `name`, its runs take the base parameters (or setMethodParameters' for
  /// `name`) and ask a planner `make` builds for each run, on the worker threads (so `make` and
  /// the planners must be safe to use from several threads). Throws apfm::Error for a name
  /// already evaluated.
  void addExternalMethod(std::string name, std::function<std::unique_ptr<ExternalPlanner>()> make);
  /// Writes each run's recording (`<room>_<method>.mcap` or `.json`, see setRecordFormat) and
  /// each room file into `dir` (created if needed).
  void setRecordDir(std::string dir) { record_dir_ = std::move(dir); }
  /// "mcap" (the default: zstd chunks, a tenth of the JSON's size) or "json" (the paper's
  /// schema, compact). Throws apfm::Error for another name.
  void setRecordFormat(const std::string& format);
  /// With true, only the runs that did not reach their goal are recorded (the ones a researcher
  /// opens); their rooms are written all the same.
  void setRecordOnlyFailures(bool only_failures) { record_only_failures_ = only_failures; }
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
  std::map<std::string, Parameters> per_method_;
  std::map<std::string, std::function<std::unique_ptr<ExternalPlanner>()>> external_;
  std::string record_dir_;
  std::string record_extension_ = ".mcap";
  bool record_only_failures_ = false;
  std::function<void(std::size_t, std::size_t)> progress_;
};

/// The rooms of a folder: every `.json` room file and Gazebo world in it, by file name; a name
/// ending `_easy`, `_medium`, `_hard` or `_dynamic` gives the difficulty. A room file's name on
/// anything but a regular file (a dangling link, a FIFO, a device) is skipped, one line in
/// `warnings` each. Throws apfm::Error.
std::vector<GeneratedRoom> loadRoomDir(const std::string& dir, const Parameters& params,
                                       const std::vector<std::string>& model_paths = {},
                                       std::vector<std::string>* warnings = nullptr);

/// The rooms of these files (room files or Gazebo worlds), in the order given, named and graded
/// by their file names as loadRoomDir names them. Throws apfm::Error.
std::vector<GeneratedRoom> loadRoomFiles(const std::vector<std::string>& paths,
                                         const Parameters& params,
                                         const std::vector<std::string>& model_paths = {});

/// Every `count`-th room from `index` (the shard index/count of a sweep).
std::vector<GeneratedRoom> shard(std::vector<GeneratedRoom> rooms, std::uint64_t index,
                                 std::uint64_t count);
/// "I/N" as two 64-bit numbers, 0 <= I < N; throws apfm::Error "--shard 'TEXT': ..." quoting the
/// text as given.
std::pair<std::uint64_t, std::uint64_t> parseShard(const std::string& text);

}  // namespace apfm::eval
