#include "frame_matching.h"

#include <algorithm>
#include <cmath>

namespace apfm::plotter {

namespace {

/// Equal readings, where "no return" written as NaN equals NaN.
bool sameReadings(const std::vector<double>& a, const std::vector<double>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [](double x, double y) { return x == y || (std::isnan(x) && std::isnan(y)); });
}

}  // namespace

bool sharesScans(const apfm::Run& a, const apfm::Run& b) {
  if (a.frames.size() != b.frames.size()) return false;
  apfm::Frame scratch_a, scratch_b;
  for (std::size_t i = 0; i < a.frames.size(); ++i) {
    const auto& x = a.frameAt(i, scratch_a).scan;
    const auto& y = b.frameAt(i, scratch_b).scan;
    if (x.has_value() != y.has_value()) return false;
    if (x && (!sameReadings(x->ranges_m, y->ranges_m) || x->angle_min_rad != y->angle_min_rad))
      return false;
  }
  return true;
}

int matchFrame(const apfm::Run& main, int index, const apfm::Run& other, bool by_index) {
  if (index < 0 || index >= static_cast<int>(main.frames.size()) || other.frames.empty()) {
    return -1;
  }
  const auto& time = main.frames[static_cast<std::size_t>(index)].time_s;
  const bool timed = time && other.frames.front().time_s && other.frames.back().time_s;
  if (by_index || !timed) return index < static_cast<int>(other.frames.size()) ? index : -1;
  // Recordings are in time order; a frame without a time sorts as at the start.
  const auto after = std::upper_bound(
      other.frames.begin(), other.frames.end(), *time,
      [](double t, const apfm::Frame& f) { return t < f.time_s.value_or(-1e300); });
  return static_cast<int>(after - other.frames.begin()) - 1;
}

}  // namespace apfm::plotter
