#pragma once

#include <optional>
#include <string_view>

namespace apfm::sim {

/// How a navigation run stands: still running, or how it ended (laplace-apfm.md, section 6).
enum class NavigationStatus { kRunning, kReached, kCollision, kStuck, kMaxSteps, kTimeout };

/// "running", "reached", "collision", "stuck", "max_steps", "timeout" (the time_limit): the recording's `meta.status`
/// (where a run in progress is "").
std::string_view statusName(NavigationStatus status);
/// The status of that name, or nothing.
std::optional<NavigationStatus> statusFromName(std::string_view name);

}  // namespace apfm::sim
