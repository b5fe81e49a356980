#include "apfm/sim/navigation_status.h"

#include <array>
#include <utility>

namespace apfm::sim {

namespace {

constexpr std::array<std::pair<NavigationStatus, std::string_view>, 8> kNames{{
    {NavigationStatus::kRunning, "running"},
    {NavigationStatus::kReached, "reached"},
    {NavigationStatus::kReachedWallAhead, "reached_wall_ahead"},
    {NavigationStatus::kCollision, "collision"},
    {NavigationStatus::kStuck, "stuck"},
    {NavigationStatus::kMaxSteps, "max_steps"},
    {NavigationStatus::kTimeout, "timeout"},
    {NavigationStatus::kPlannerError, "planner_error"},
}};

}  // namespace

std::string_view statusName(NavigationStatus status) {
  for (const auto& [s, name] : kNames) {
    if (s == status) return name;
  }
  return "running";
}

std::optional<NavigationStatus> statusFromName(std::string_view name) {
  for (const auto& [s, n] : kNames) {
    if (n == name) return s;
  }
  return std::nullopt;
}

std::string statusLabel(std::string_view name) {
  if (name == "reached_wall_ahead") return "reached (wall ahead)";
  if (name == "max_steps") return "max steps";
  if (name == "planner_error") return "planner error";
  return std::string(name);
}

bool isReachedStatus(std::string_view name) {
  return name == "reached" || name == "reached_wall_ahead";
}

}  // namespace apfm::sim
