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

// Frames are handed from the solving threads to the sink a block at a time: a hand-off between
// threads (a futex wake) costs more than solving a frame on a virtual machine's cores.
constexpr std::size_t kBlockFrames = 64;
// Blocks solved ahead of the sink, at most: enough to keep the solving threads busy while the
// sink writes, few enough that a long run is never held.
constexpr std::size_t kBlocksAhead = 8;
// Below this many frames per thread, starting a thread costs more than it saves.
constexpr std::size_t kFramesPerThread = 512;

// Frame i of `run` re-solved (or as it was, without a scan); `solved` says which.
Frame resolveOne(const Run& run, std::size_t i, const Planner& planner, Frame& scratch,
                 Solution& solution, bool& solved) {
  const Frame& in = run.frameAt(i, scratch);
  solved = in.scan.has_value();
  if (!solved) return in;
  return resolveFrame(in, planner, solution);
}

// The solving threads and the ring of blocks of frames they hand to the sink in order.
class FramePipeline {
 public:
  FramePipeline(const Run& run, const Planner& planner, std::size_t threads)
      : run_(run),
        planner_(planner),
        threads_(threads),
        blocks_((run.frames.size() + kBlockFrames - 1) / kBlockFrames),
        ring_(kBlocksAhead) {}

  std::size_t run(const std::function<void(std::size_t, Frame&&)>& sink) {
    std::vector<std::thread> workers;
    workers.reserve(threads_);
    for (std::size_t t = 0; t < threads_; ++t) workers.emplace_back([this, t] { solve(t); });
    std::size_t solved = 0;
    Block block;
    for (std::size_t b = 0; b < blocks_; ++b) {
      Block& slot = ring_[b % ring_.size()];
      {
        std::unique_lock lock(mutex_);
        produced_.wait(lock, [&] { return stop_ || slot.ready; });
        if (stop_) break;
        std::swap(block, slot);
        slot.ready = false;
        ++consumed_;
      }
      consumed_cv_.notify_all();
      try {
        for (std::size_t k = 0; k < block.frames.size(); ++k) {
          sink(b * kBlockFrames + k, std::move(block.frames[k]));
        }
      } catch (...) {
        fail(std::current_exception());
        break;
      }
      solved += block.solved;
    }
    for (std::thread& worker : workers) worker.join();
    if (failure_) std::rethrow_exception(failure_);
    return solved;
  }

 private:
  struct Block {
    std::vector<Frame> frames;
    std::size_t solved = 0;
    bool ready = false;
  };

  // Thread t solves blocks t, t + threads, t + 2 threads, ...
  void solve(std::size_t t) {
    Frame scratch;
    Solution solution;
    const std::size_t n = run_.frames.size();
    for (std::size_t b = t; b < blocks_; b += threads_) {
      {
        std::unique_lock lock(mutex_);
        consumed_cv_.wait(lock, [&] { return stop_ || b < consumed_ + ring_.size(); });
        if (stop_) return;
      }
      Block block;
      try {
        for (std::size_t i = b * kBlockFrames; i < std::min(n, (b + 1) * kBlockFrames); ++i) {
          bool did = false;
          block.frames.push_back(resolveOne(run_, i, planner_, scratch, solution, did));
          if (did) ++block.solved;
        }
      } catch (...) {
        fail(std::current_exception());
        return;
      }
      {
        std::lock_guard lock(mutex_);
        block.ready = true;
        ring_[b % ring_.size()] = std::move(block);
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
  const std::size_t blocks_;
  std::vector<Block> ring_;
  std::mutex mutex_;
  std::condition_variable produced_;
  std::condition_variable consumed_cv_;
  std::size_t consumed_ = 0;  ///< blocks taken by the sink
  bool stop_ = false;
  std::exception_ptr failure_;
};

}  // namespace

Frame resolveFrame(const Frame& frame, const Planner& planner, Solution& solution) {
  planner.solveInto(*frame.scan, solution);
  Frame f = frameFromSolution(*frame.scan, solution);
  f.time_s = frame.time_s;
  f.pose_world = frame.pose_world;
  return f;
}

ResolvedFrames resolveFrames(const Run& run, const Parameters& params, const std::string& source,
                             const std::function<void(std::size_t, Frame&&)>& sink,
                             unsigned threads) {
  const auto planner = makePlanner(params);
  bool any_scan = false;
  for (std::size_t i = 0; i < run.frames.size() && !any_scan; ++i) any_scan = run.hasScan(i);
  if (!any_scan) throw Error(source + ": has no scans to re-solve (no `lidar` in the file)");
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t useful = std::max<std::size_t>(1, run.frames.size() / kFramesPerThread);
  FramePipeline pipeline(run, *planner, std::min<std::size_t>(threads, useful));
  ResolvedFrames out;
  out.solved = pipeline.run(sink);
  if (out.solved < run.frames.size()) {
    out.warnings.push_back(source + ": " + std::to_string(run.frames.size() - out.solved) +
                           " frames have no scan and keep their recorded fields");
  }
  return out;
}

Run resolveRun(const Run& run, const Parameters& params, const std::string& source) {
  Run out;
  out.meta = run.meta.value_or(RecordingMeta{});
  out.meta->parameters = params;
  out.start_time_ns = run.start_time_ns;  // a bag's clock: the re-solved run keeps its stamps
  out.frames.reserve(run.frames.size());
  out.warnings = resolveFrames(run, params, source, [&out](std::size_t, Frame&& frame) {
                   out.frames.push_back(std::move(frame));
                 }).warnings;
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
