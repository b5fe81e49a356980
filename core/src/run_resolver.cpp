#include "apfm/run_resolver.h"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "apfm/angles.h"
#include "apfm/error.h"
#include "apfm/forces_file.h"
#include "apfm/obstacle_detector.h"
#include "apfm/planner.h"
#include "apfm/solution.h"

namespace apfm {

namespace {

// Frames solved ahead of the sink, at most: enough to keep the solving threads busy while the
// sink writes, few enough that a long run is never held.
constexpr std::size_t kFramesAhead = 256;
// Below this many frames per thread, starting a thread costs more than it saves.
constexpr std::size_t kFramesPerThread = 512;

// Frame i of `run` re-solved (or as it was, without a scan); `solved` says which.
Frame resolveOne(const Run& run, std::size_t i, const Planner& planner, Frame& scratch,
                 Solution& solution, bool& solved) {
  const Frame& in = run.frameAt(i, scratch);
  solved = in.scan.has_value();
  if (!solved) return in;
  planner.solveInto(*in.scan, solution);
  Frame f = frameFromSolution(*in.scan, solution);
  f.time_s = in.time_s;
  f.pose_world = in.pose_world;
  return f;
}

// The solving threads and the ring of frames they hand to the sink in order.
class FramePipeline {
 public:
  FramePipeline(const Run& run, const Planner& planner, std::size_t threads)
      : run_(run), planner_(planner), threads_(threads), ring_(kFramesAhead) {}

  std::size_t run(const std::function<void(std::size_t, Frame&&)>& sink) {
    std::vector<std::thread> workers;
    workers.reserve(threads_);
    for (std::size_t t = 0; t < threads_; ++t) workers.emplace_back([this, t] { solve(t); });
    std::size_t solved = 0;
    const std::size_t n = run_.frames.size();
    for (std::size_t i = 0; i < n; ++i) {
      Slot& slot = ring_[i % ring_.size()];
      Frame frame;
      bool did = false;
      {
        std::unique_lock lock(mutex_);
        produced_.wait(lock, [&] { return stop_ || slot.ready; });
        if (stop_) break;
        frame = std::move(slot.frame);
        did = slot.solved;
        slot.ready = false;
        ++consumed_;
      }
      consumed_cv_.notify_all();
      try {
        sink(i, std::move(frame));
      } catch (...) {
        fail(std::current_exception());
        break;
      }
      if (did) ++solved;
    }
    for (std::thread& worker : workers) worker.join();
    if (failure_) std::rethrow_exception(failure_);
    return solved;
  }

 private:
  struct Slot {
    Frame frame;
    bool ready = false;
    bool solved = false;
  };

  // Thread t solves frames t, t + threads, t + 2 threads, ...
  void solve(std::size_t t) {
    Frame scratch;
    Solution solution;
    const std::size_t n = run_.frames.size();
    for (std::size_t i = t; i < n; i += threads_) {
      {
        std::unique_lock lock(mutex_);
        consumed_cv_.wait(lock, [&] { return stop_ || i < consumed_ + ring_.size(); });
        if (stop_) return;
      }
      bool did = false;
      Frame frame;
      try {
        frame = resolveOne(run_, i, planner_, scratch, solution, did);
      } catch (...) {
        fail(std::current_exception());
        return;
      }
      {
        std::lock_guard lock(mutex_);
        Slot& slot = ring_[i % ring_.size()];
        slot.frame = std::move(frame);
        slot.solved = did;
        slot.ready = true;
      }
      produced_.notify_all();
    }
  }

  void fail(std::exception_ptr failure) {
    {
      std::lock_guard lock(mutex_);
      if (!failure_) failure_ = std::move(failure);
      stop_ = true;
    }
    produced_.notify_all();
    consumed_cv_.notify_all();
  }

  const Run& run_;
  const Planner& planner_;
  const std::size_t threads_;
  std::vector<Slot> ring_;
  std::mutex mutex_;
  std::condition_variable produced_;
  std::condition_variable consumed_cv_;
  std::size_t consumed_ = 0;
  bool stop_ = false;
  std::exception_ptr failure_;
};

}  // namespace

std::size_t resolveFrames(const Run& run, const Parameters& params,
                          const std::function<void(std::size_t, Frame&&)>& sink,
                          unsigned threads) {
  const auto planner = makePlanner(params);
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t useful = std::max<std::size_t>(1, run.frames.size() / kFramesPerThread);
  FramePipeline pipeline(run, *planner, std::min<std::size_t>(threads, useful));
  return pipeline.run(sink);
}

Run resolveRun(const Run& run, const Parameters& params, const std::string& source) {
  Run out;
  out.meta = run.meta.value_or(RecordingMeta{});
  out.meta->parameters = params;
  out.start_time_ns = run.start_time_ns;  // a bag's clock: the re-solved run keeps its stamps
  out.frames.reserve(run.frames.size());
  const std::size_t solved = resolveFrames(
      run, params, [&out](std::size_t, Frame&& frame) { out.frames.push_back(std::move(frame)); });
  if (solved == 0) {
    throw Error(source + ": has no scans to re-solve (no `lidar` in the file)");
  }
  if (solved < run.frames.size()) {
    out.warnings.push_back(source + ": " + std::to_string(run.frames.size() - solved) +
                           " frames have no scan and keep their recorded fields");
  }
  return out;
}

std::optional<double> recordedSafeAngleDeg(const Frame& frame, double goal_deg) {
  if (frame.safe_angle_deg) return wrapAngleDeg(*frame.safe_angle_deg);
  if (frame.total.empty()) return std::nullopt;
  std::vector<double> values;
  std::vector<double> angles_rad;
  values.reserve(frame.total.size());
  angles_rad.reserve(frame.total.size());
  for (const FieldSample& s : frame.total) {
    values.push_back(s.magnitude);
    angles_rad.push_back(degToRad(s.angle_deg));
  }
  const std::size_t best = selectSafeBeam(values, angles_rad, degToRad(goal_deg));
  return wrapAngleDeg(frame.total[best].angle_deg);
}

std::vector<std::size_t> changedSafeDirections(const Run& a, const Run& b, double goal_deg) {
  std::vector<std::size_t> changed;
  const std::size_t n = std::min(a.frames.size(), b.frames.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (safeDirectionChanged(a.frames[i], b.frames[i], goal_deg)) changed.push_back(i);
  }
  return changed;
}

bool safeDirectionChanged(const Frame& a, const Frame& b, double goal_deg) {
  const auto x = recordedSafeAngleDeg(a, goal_deg);
  const auto y = recordedSafeAngleDeg(b, goal_deg);
  return x.has_value() != y.has_value() || (x && std::abs(wrapAngleDeg(*x - *y)) > 1e-6);
}

}  // namespace apfm
