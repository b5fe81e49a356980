#include "run_facts.h"

#include <algorithm>
#include <cmath>

#include "apfm/angles.h"
#include "apfm/sim/footprint.h"
#include "apfm/sim/room.h"
#include "frame_series.h"
#include "run_outcome.h"

namespace apfm::plotter {

namespace {

std::optional<double> nearestReturn(const apfm::Frame& frame, double range_max_m) {
  if (!frame.scan) return std::nullopt;
  std::optional<double> best;
  for (double r : frame.scan->ranges_m) {
    if (std::isfinite(r) && r > 0.0 && r <= range_max_m) best = std::min(best.value_or(r), r);
  }
  return best.value_or(range_max_m);
}

}  // namespace

RunFacts runFacts(const apfm::Run& run, const apfm::Parameters& params, bool params_from_run) {
  RunFacts out;
  extendRunFacts(out, run, params, params_from_run);
  return out;
}

void extendRunFacts(RunFacts& out, const apfm::Run& run, const apfm::Parameters& params,
                    bool params_from_run) {
  const std::optional<apfm::sim::Room> room = recordedRoom(run);
  out.has_room = room.has_value();
  out.rate_per_second = !run.frames.empty() && run.frames.front().time_s.has_value();
  if (out.frames.size() > run.frames.size()) out.frames.clear();
  out.frames.reserve(run.frames.size());
  // The run's own robot: a Jackal's clearance is its rectangle's, not the disc of robot_width.
  const apfm::sim::Footprint footprint(params.robot, params.robot_width);
  apfm::Frame scratch;
  for (std::size_t i = out.frames.size(); i < run.frames.size(); ++i) {
    const apfm::Frame& frame = run.frameAt(i, scratch);
    const FrameSeries series = makeFrameSeries(frame, params);
    FrameFacts f;
    f.frame = static_cast<int>(i);
    f.time_s = frame.time_s;
    f.safe_angle_deg = series.safe_angle_deg;
    f.min_range_m = nearestReturn(frame, effectiveRangeMax(frame, params, params_from_run));
    f.obstacles = static_cast<int>(series.obstacles.size());
    for (const QPointF& p : series.repulsive) {
      if (std::isfinite(p.y())) f.repulsive_peak = std::max(f.repulsive_peak, p.y());
    }
    if (room && frame.pose_world) {
      const apfm::sim::Room at = room->hasMovingObstacles() && frame.time_s
                                     ? room->at(std::max(0.0, *frame.time_s))
                                     : *room;
      const double gap = footprint.clearanceM(at, *frame.pose_world);
      if (std::isfinite(gap)) f.clearance_m = gap;
    }
    if (i > 0 && f.safe_angle_deg && out.frames.back().safe_angle_deg) {
      const double turn =
          std::abs(apfm::wrapAngleDeg(*f.safe_angle_deg - *out.frames.back().safe_angle_deg));
      const auto& before = run.frames[i - 1].time_s;
      if (!out.rate_per_second) {
        f.safe_rate = turn;
      } else if (before && frame.time_s && *frame.time_s > *before) {
        f.safe_rate = turn / (*frame.time_s - *before);
      }
    }
    out.frames.push_back(f);
  }
}

}  // namespace apfm::plotter
