#pragma once

#include <Eigen/Core>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "apfm/eval/room_generator.h"
#include "apfm/eval/run_metrics.h"
#include "apfm/parameters.h"
#include "apfm/pose2d.h"

namespace apfm::eval {

/// An evaluation protocol (`samples/benchmarks/NAME.json`): the rules every run follows (start,
/// goal, success radius, time limit, robot: fixed parameters), the parameters each method starts
/// from, and the scoring. The built-in names are the files of samples/benchmarks compiled into
/// the program (`barn`, and `rooms`: our own evaluations, whose rooms keep their start and goal);
/// a path to such a file works too, so a new benchmark is a new file.
class Benchmark {
 public:
  /// A built-in name or a path to a protocol file. Throws apfm::Error "<file>: <path>: <what>".
  static Benchmark load(const std::string& name_or_path);
  static Benchmark fromJson(const nlohmann::json& doc, const std::string& source);
  static std::vector<std::string> builtinNames();

  const std::string& name() const { return name_; }
  /// The line printed under the summary table (BARN's published numbers); may be empty.
  const std::string& context() const { return context_; }
  bool scored() const { return !reference_file_.empty(); }
  /// The reference file's name, looked up in the rooms' folder (BARN: optimal_paths.csv).
  const std::string& referenceFile() const { return reference_file_; }

  /// The parameters of `method` (a kernel name or apf): the defaults, then the protocol's
  /// `parameters`, its `methods[method]`, the user's parameters file (`user`, may be null), and
  /// the rules last. A user file that changes a rule is an error naming the key.
  Parameters parametersFor(const std::string& method, const nlohmann::json& user,
                           const std::string& user_source) const;
  /// The protocol's start and goal put into the room (a room keeps its own where the protocol
  /// gives none).
  void prepare(GeneratedRoom& room) const;
  /// Scores the rows of one run of rooms: `reference_m` maps a room name to its reference path
  /// length (m). A scored benchmark's row with no reference gets no score and a line in
  /// `warnings`.
  void score(std::vector<RunMetrics>& rows, const std::map<std::string, double>& reference_m,
             std::vector<std::string>* warnings) const;
  /// The reference file of `dir` read as a map from room name to length (BARN: `world_N` for the
  /// row N). Without it, the protocol's reference paths where `dir` has their folder (BARN's own
  /// layout: `path_files/path_N.npy` beside `world_N.world`), each path measured as the
  /// benchmark measures it. A missing file is an empty map and one line in `warnings`. Throws
  /// apfm::Error on a malformed file.
  std::map<std::string, double> readReference(const std::string& dir,
                                              std::vector<std::string>* warnings) const;

  /// BARN's score of one run: success * t_opt / clip(t, low * t_opt, high * t_opt), t_opt the
  /// reference length over the reference speed (0 for a failed run).
  static double barnScore(bool success, double time_s, double optimal_time_s, double low = 2.0,
                          double high = 8.0);
  double optimalTimeS(double reference_length_m) const {
    return reference_length_m / reference_speed_mps_;
  }

 private:
  /// Reference paths as grid cells in NumPy files (`scoring.reference_paths`): the folder, the
  /// files' prefix before the room's number, the cell size and the world position of cell (0, 0)'s
  /// centre (metres).
  struct ReferencePaths {
    std::string folder;
    std::string file_prefix;
    double cell_m = 0.0;
    Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();
  };
  std::map<std::string, double> readReferencePaths(const std::string& dir) const;

  std::string name_;
  std::string source_;
  std::string context_;
  std::optional<Pose2D> start_;
  std::optional<Eigen::Vector2d> goal_;
  nlohmann::json parameters_ = nlohmann::json::object();
  nlohmann::json rules_ = nlohmann::json::object();
  std::map<std::string, nlohmann::json> methods_;
  std::string reference_file_;
  std::string reference_prefix_;
  std::optional<ReferencePaths> reference_paths_;
  double reference_speed_mps_ = 1.0;
  double clip_low_ = 2.0;
  double clip_high_ = 8.0;
};

}  // namespace apfm::eval
