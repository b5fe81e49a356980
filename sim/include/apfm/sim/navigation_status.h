#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace apfm::sim {

/// How a navigation run stands: still running, or how it ended (laplace-apfm.md, section 6).
/// kReached is the goal point; kReachedWallAhead the paper's rule of a run without a goal point
/// (the wall ahead within 1 m), which is no goal reached and says so.
enum class NavigationStatus {
  kRunning,
  kReached,
  kReachedWallAhead,
  kCollision,
  kStuck,
  kMaxSteps,
  kTimeout,      ///< a benchmark's time limit (time_limit)
  kPlannerError  ///< the method failed (an exec planner exited, wrote junk, took too long)
};

/// The word files, summaries and CSV use (formats.md, "Recording"): "running", "reached",
/// "reached_wall_ahead", "collision", "stuck", "max_steps", "timeout", "planner_error"; the
/// recording's `meta.status` (where a run in progress is "").
std::string_view statusName(NavigationStatus status);
/// The status of that word, or nothing.
std::optional<NavigationStatus> statusFromName(std::string_view name);
/// The words shown to people for a status word: "reached (wall ahead)", "max steps", ...; a word
/// this program does not know (a newer file's), as it is.
std::string statusLabel(std::string_view name);
/// True for the statuses that end a run where it should end: "reached", "reached_wall_ahead".
bool isReachedStatus(std::string_view name);

}  // namespace apfm::sim
