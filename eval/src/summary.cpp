#include "apfm/eval/summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "apfm/method_registry.h"
#include "apfm/sim/navigation_status.h"

namespace apfm::eval {
namespace {

// The registry's order; exec planners and unknown words after it.
int methodRank(const std::string& m) {
  const auto& all = methods();
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (m == all[i].name) return static_cast<int>(i);
  }
  return static_cast<int>(all.size());
}

int difficultyRank(const std::string& d) {
  static const std::vector<std::string> order = {"", "easy", "medium", "hard", "dynamic"};
  const auto it = std::find(order.begin(), order.end(), d);
  return it == order.end() ? static_cast<int>(order.size()) : static_cast<int>(it - order.begin());
}

GroupSummary summarize(const std::string& method, const std::string& difficulty,
                       const std::vector<const RunMetrics*>& runs) {
  GroupSummary g;
  g.method = method;
  g.difficulty = difficulty;
  g.runs = static_cast<int>(runs.size());
  int reached = 0, collision = 0, stuck = 0, max_steps = 0, timeout = 0;
  std::vector<double> scores;
  std::vector<double> steps, length, efficiency, min_clear, mean_clear, oscillation, compute;
  for (const RunMetrics* r : runs) {
    reached += sim::isReachedStatus(r->status);
    collision += r->status == "collision";
    stuck += r->status == "stuck";
    max_steps += r->status == "max_steps";
    timeout += r->status == "timeout";
    if (r->score) scores.push_back(*r->score);
    steps.push_back(r->steps);
    length.push_back(r->path_length_m);
    if (r->status == "reached") efficiency.push_back(r->path_efficiency);
    min_clear.push_back(r->min_clearance_m);
    mean_clear.push_back(r->mean_clearance_m);
    oscillation.push_back(r->heading_oscillation_deg);
    compute.push_back(r->mean_compute_us);
  }
  g.success = wilson(reached, g.runs);
  g.collision = wilson(collision, g.runs);
  g.stuck = wilson(stuck, g.runs);
  g.max_steps = wilson(max_steps, g.runs);
  g.timeout = wilson(timeout, g.runs);
  // Summed in sorted order: shards merged in any order give the very same mean.
  std::sort(scores.begin(), scores.end());
  double score_sum = 0.0;
  for (double v : scores) score_sum += v;
  g.scored_runs = static_cast<int>(scores.size());
  g.mean_score = g.scored_runs > 0 ? score_sum / g.scored_runs : NAN;
  g.median_steps = median(steps);
  g.median_path_length_m = median(length);
  g.median_path_efficiency = median(efficiency);
  g.median_min_clearance_m = median(min_clear);
  g.median_mean_clearance_m = median(mean_clear);
  g.median_heading_oscillation_deg = median(oscillation);
  g.median_compute_us = median(compute);
  return g;
}

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

nlohmann::json proportion(const Proportion& p) {
  return {{"rate", p.rate}, {"ci95_low", p.low}, {"ci95_high", p.high}};
}

nlohmann::json groupJson(const GroupSummary& g) {
  nlohmann::json j = {{"method", g.method},
                      {"runs", g.runs},
                      {"success", proportion(g.success)},
                      {"collision", proportion(g.collision)},
                      {"stuck", proportion(g.stuck)},
                      {"max_steps", proportion(g.max_steps)},
                      {"timeout", proportion(g.timeout)},
                      {"scored_runs", g.scored_runs},
                      {"mean_score", number(g.mean_score)},
                      {"median_steps", number(g.median_steps)},
                      {"median_path_length_m", number(g.median_path_length_m)},
                      {"median_path_efficiency", number(g.median_path_efficiency)},
                      {"median_min_clearance_m", number(g.median_min_clearance_m)},
                      {"median_mean_clearance_m", number(g.median_mean_clearance_m)},
                      {"median_heading_oscillation_deg", number(g.median_heading_oscillation_deg)},
                      {"median_compute_us", number(g.median_compute_us)}};
  if (!g.difficulty.empty()) j["difficulty"] = g.difficulty;
  return j;
}

}  // namespace

Summary::Summary(const std::vector<RunMetrics>& rows) {
  using Key = std::pair<std::pair<int, std::string>, std::pair<int, std::string>>;
  std::map<std::pair<int, std::string>, std::vector<const RunMetrics*>> per_method;
  std::map<Key, std::vector<const RunMetrics*>> per_difficulty;
  for (const RunMetrics& r : rows) {
    const auto m = std::make_pair(methodRank(r.method), r.method);
    per_method[m].push_back(&r);
    if (!r.difficulty.empty()) {
      per_difficulty[{m, {difficultyRank(r.difficulty), r.difficulty}}].push_back(&r);
    }
  }
  for (const auto& [m, runs] : per_method) methods_.push_back(summarize(m.second, "", runs));
  for (const auto& [k, runs] : per_difficulty) {
    by_difficulty_.push_back(summarize(k.first.second, k.second.second, runs));
  }
}

nlohmann::json Summary::toJson() const {
  nlohmann::json methods = nlohmann::json::array(), by = nlohmann::json::array();
  for (const auto& g : methods_) methods.push_back(groupJson(g));
  for (const auto& g : by_difficulty_) by.push_back(groupJson(g));
  return {{"methods", methods}, {"by_difficulty", by}};
}

std::string Summary::table() const {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "%-10s %-8s %5s  %-21s %-21s %-21s %6s %6s %7s %7s %7s\n",
                "method", "level", "runs", "success [95% CI]", "collision [95% CI]",
                "stuck [95% CI]", "steps", "eff", "clr_min", "osc_deg", "us/scan");
  out += line;
  auto pct = [](const Proportion& p) {
    char b[32];
    std::snprintf(b, sizeof b, "%5.1f%% [%4.1f, %5.1f]", 100 * p.rate, 100 * p.low, 100 * p.high);
    return std::string(b);
  };
  auto row = [&](const GroupSummary& g) {
    std::snprintf(line, sizeof line,
                  "%-10s %-8s %5d  %-21s %-21s %-21s %6.0f %6.3f %7.3f %7.2f %7.1f\n",
                  g.method.c_str(), g.difficulty.empty() ? "all" : g.difficulty.c_str(), g.runs,
                  pct(g.success).c_str(), pct(g.collision).c_str(), pct(g.stuck).c_str(),
                  g.median_steps, g.median_path_efficiency, g.median_min_clearance_m,
                  g.median_heading_oscillation_deg, g.median_compute_us);
    out += line;
  };
  for (const auto& m : methods_) {
    row(m);
    for (const auto& d : by_difficulty_) {
      if (d.method == m.method) row(d);
    }
  }
  return out;
}

std::string Summary::benchmarkTable() const {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "%-10s %5s  %-21s %-21s %-21s %10s\n", "method", "runs",
                "success [95% CI]", "collision [95% CI]", "timeout [95% CI]", "mean score");
  out += line;
  auto pct = [](const Proportion& p) {
    char b[32];
    std::snprintf(b, sizeof b, "%5.1f%% [%4.1f, %5.1f]", 100 * p.rate, 100 * p.low, 100 * p.high);
    return std::string(b);
  };
  for (const auto& g : methods_) {
    char score[32] = "-";
    if (g.scored_runs > 0) std::snprintf(score, sizeof score, "%.4f", g.mean_score);
    std::snprintf(line, sizeof line, "%-10s %5d  %-21s %-21s %-21s %10s\n", g.method.c_str(),
                  g.runs, pct(g.success).c_str(), pct(g.collision).c_str(), pct(g.timeout).c_str(),
                  score);
    out += line;
  }
  return out;
}

}  // namespace apfm::eval
