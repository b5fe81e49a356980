#include "run_facts.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <thread>

#include "apfm/angles.h"
#include "apfm/forces_file.h"
#include "apfm/sim/footprint.h"
#include "apfm/sim/room.h"
#include "apfm/solution.h"
#include "frame_series.h"
#include "run_outcome.h"

namespace apfm::plotter {

namespace {

// Below this many frames to solve, a second thread costs more than it saves.
constexpr std::size_t kFramesPerThread = 2048;

double finiteMax(const std::vector<double>& values, double top) {
  for (double v : values) {
    if (std::isfinite(v)) top = std::max(top, v);
  }
  return top;
}

double finiteMax(const apfm::FieldSeries& field, double top) {
  for (const apfm::FieldSample& s : field) {
    if (std::isfinite(s.magnitude)) top = std::max(top, s.magnitude);
  }
  return top;
}

// Measures frames one at a time with its own buffers: one per thread.
class FrameMeter {
 public:
  FrameMeter(const apfm::Run& run, const apfm::Parameters& params, bool params_from_run,
             const std::optional<apfm::sim::Room>& room, const apfm::Planner* planner)
      : run_(run),
        params_(params),
        params_from_run_(params_from_run),
        room_(room),
        planner_(planner),
        // The run's own robot: a Jackal's clearance is its rectangle's, not the disc of
        // robot_width.
        footprint_(params.robot, params.robot_width) {}

  // Everything but the turn rate, which needs the frame before (rateOf).
  FrameFacts measure(std::size_t i) {
    const apfm::Frame& frame = run_.frameAt(i, scratch_);
    FrameFacts f;
    f.frame = static_cast<int>(i);
    f.time_s = frame.time_s;
    f.has_pose = frame.pose_world.has_value();
    f.debug = frame.debug;
    if (frame.scan && frame.total.empty() && planner_) {
      // As RunModel shows such a frame: solved from its scan (shownFrameSeries).
      planner_->solveInto(*frame.scan, solution_);
      f.safe_angle_deg = apfm::wrapAngleDeg(apfm::safeAngleDeg(solution_));
      f.obstacles = static_cast<int>(solution_.obstacles.size());
      f.repulsive_peak = finiteMax(solution_.repulsive, 0.0);
      f.field_peak = finiteMax(solution_.total, finiteMax(solution_.attractive, f.repulsive_peak));
    } else {
      const FrameSeries series = makeFrameSeries(frame, params_);
      f.safe_angle_deg = series.safe_angle_deg;
      f.obstacles = static_cast<int>(series.obstacles.size());
      f.repulsive_peak = finiteMax(frame.repulsive, 0.0);
      f.field_peak = finiteMax(frame.total, finiteMax(frame.attractive, f.repulsive_peak));
    }
    if (frame.scan) {
      const double cap = effectiveRangeMax(frame, params_, params_from_run_);
      std::optional<double> nearest;
      double farthest = 0.0;
      for (double r : frame.scan->ranges_m) {
        if (!std::isfinite(r) || r <= 0.0) continue;
        farthest = std::max(farthest, std::min(r, cap));
        if (r <= cap) nearest = std::min(nearest.value_or(r), r);
      }
      f.min_range_m = nearest.value_or(cap);
      f.far_range_m = farthest;
    }
    if (room_ && frame.pose_world) {
      const apfm::sim::Room at = room_->hasMovingObstacles() && frame.time_s
                                     ? room_->at(std::max(0.0, *frame.time_s))
                                     : *room_;
      const double gap = footprint_.clearanceM(at, *frame.pose_world);
      if (std::isfinite(gap)) f.clearance_m = gap;
    }
    return f;
  }

 private:
  const apfm::Run& run_;
  const apfm::Parameters& params_;
  bool params_from_run_;
  const std::optional<apfm::sim::Room>& room_;
  const apfm::Planner* planner_;
  apfm::sim::Footprint footprint_;
  apfm::Frame scratch_;
  apfm::Solution solution_;
};

// How fast the safe direction turned from `before` to `f`.
std::optional<double> rateOf(const FrameFacts& before, const FrameFacts& f, bool per_second) {
  if (!f.safe_angle_deg || !before.safe_angle_deg) return std::nullopt;
  const double turn = std::abs(apfm::wrapAngleDeg(*f.safe_angle_deg - *before.safe_angle_deg));
  if (!per_second) return turn;
  if (before.time_s && f.time_s && *f.time_s > *before.time_s) {
    return turn / (*f.time_s - *before.time_s);
  }
  return std::nullopt;
}

bool cancelled(const FactsOptions& options) {
  return options.cancel && options.cancel->load(std::memory_order_relaxed);
}

// Measures frames [begin, end) into out[begin, end).
void measureRange(FrameMeter& meter, std::vector<FrameFacts>& out, std::size_t begin,
                  std::size_t end, const FactsOptions& options, bool reports) {
  for (std::size_t i = begin; i < end; ++i) {
    if ((i - begin) % 256 == 0) {
      if (cancelled(options)) return;
      if (reports && options.progress) {
        options.progress(static_cast<double>(i - begin) / static_cast<double>(end - begin));
      }
    }
    out[i] = meter.measure(i);
  }
}

}  // namespace

RunFacts runFacts(const apfm::Run& run, const apfm::Parameters& params, bool params_from_run,
                  const FactsOptions& options) {
  RunFacts out;
  extendRunFacts(out, run, params, params_from_run, options);
  return out;
}

void extendRunFacts(RunFacts& out, const apfm::Run& run, const apfm::Parameters& params,
                    bool params_from_run, const FactsOptions& options) {
  const std::optional<apfm::sim::Room> room = recordedRoom(run);
  out.has_room = room.has_value();
  out.rate_per_second = !run.frames.empty() && run.frames.front().time_s.has_value();
  if (out.frames.size() > run.frames.size()) out.frames.clear();
  const std::size_t first = out.frames.size();
  const std::size_t end = run.frames.size();
  out.frames.resize(end);
  // Solving a long bag's scans is most of the measuring, and each frame stands alone: it is
  // split over the cores (the plotter measures while the window waits for the file).
  const std::size_t threads =
      options.planner ? std::clamp<std::size_t>((end - first) / kFramesPerThread, 1,
                                                std::max(1u, std::thread::hardware_concurrency()))
                      : 1;
  const std::size_t share = (end - first + threads - 1) / threads;
  std::vector<std::thread> helpers;
  std::vector<std::exception_ptr> failures(threads);
  for (std::size_t t = 1; t < threads; ++t) {
    helpers.emplace_back([&, t] {
      try {
        FrameMeter meter(run, params, params_from_run, room, options.planner);
        measureRange(meter, out.frames, first + t * share, std::min(end, first + (t + 1) * share),
                     options, false);
      } catch (...) {
        failures[t] = std::current_exception();
      }
    });
  }
  try {
    FrameMeter meter(run, params, params_from_run, room, options.planner);
    measureRange(meter, out.frames, first, std::min(end, first + share), options, true);
  } catch (...) {
    failures[0] = std::current_exception();
  }
  for (std::thread& helper : helpers) helper.join();
  // What failed on a helper thread fails the caller, as it would have without threads.
  for (const std::exception_ptr& failure : failures) {
    if (failure) std::rethrow_exception(failure);
  }
  if (cancelled(options)) return;
  for (std::size_t i = std::max<std::size_t>(first, 1); i < end; ++i) {
    out.frames[i].safe_rate = rateOf(out.frames[i - 1], out.frames[i], out.rate_per_second);
  }
  if (options.progress) options.progress(1.0);
}

void refreshFrameFacts(RunFacts& out, const apfm::Run& run, std::size_t index,
                       const apfm::Parameters& params, bool params_from_run,
                       const FactsOptions& options) {
  if (index >= out.frames.size() || index >= run.frames.size()) return;
  const std::optional<apfm::sim::Room> room = recordedRoom(run);
  FrameMeter meter(run, params, params_from_run, room, options.planner);
  out.frames[index] = meter.measure(index);
  for (std::size_t i = std::max<std::size_t>(index, 1); i <= index + 1 && i < out.frames.size();
       ++i) {
    out.frames[i].safe_rate = rateOf(out.frames[i - 1], out.frames[i], out.rate_per_second);
  }
}

}  // namespace apfm::plotter
