#include "apfm/run_resolver.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <thread>

#include "apfm/angles.h"
#include "apfm/block_pipeline.h"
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

// One block of frames as its thread hands it to the sink.
struct FrameBlock {
  std::vector<Frame> frames;
  std::size_t solved = 0;
};

// What one solving thread keeps from block to block.
struct SolverState {
  Frame scratch;
  Solution solution;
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
  requireScans(run, source);
  threads = static_cast<unsigned>(resolveThreads(run.frames.size(), threads));
  const std::size_t n = run.frames.size();
  std::vector<SolverState> states(threads);
  ResolvedFrames out;
  BlockPipeline<FrameBlock>::run(
      (n + kBlockFrames - 1) / kBlockFrames, threads, kBlocksAhead,
      [&](std::size_t b, std::size_t t) {
        FrameBlock block;
        SolverState& s = states[t];
        for (std::size_t i = b * kBlockFrames; i < std::min(n, (b + 1) * kBlockFrames); ++i) {
          bool did = false;
          block.frames.push_back(resolveOne(run, i, *planner, s.scratch, s.solution, did));
          if (did) ++block.solved;
        }
        return block;
      },
      [&](std::size_t b, FrameBlock&& block) {
        for (std::size_t k = 0; k < block.frames.size(); ++k) {
          sink(b * kBlockFrames + k, std::move(block.frames[k]));
        }
        out.solved += block.solved;
      });
  out.warnings = resolveWarnings(run, out.solved, source);
  return out;
}

void requireScans(const Run& run, const std::string& source) {
  for (std::size_t i = 0; i < run.frames.size(); ++i) {
    if (run.hasScan(i)) return;
  }
  throw Error(source + ": has no scans to re-solve (no `lidar` in the file)");
}

std::vector<std::string> resolveWarnings(const Run& run, std::size_t solved,
                                         const std::string& source) {
  if (solved >= run.frames.size()) return {};
  return {source + ": " + std::to_string(run.frames.size() - solved) +
          " frames have no scan and keep their recorded fields"};
}

std::size_t resolveThreads(std::size_t frames, unsigned threads) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  return std::min<std::size_t>(threads, std::max<std::size_t>(1, frames / kFramesPerThread));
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
  return changedSafeDirections(a, b, goal_deg, std::function<std::optional<double>(std::size_t)>());
}

std::vector<std::size_t> changedSafeDirections(
    const Run& a, const Run& b, double goal_deg,
    const std::function<std::optional<double>(std::size_t)>& unrecorded) {
  std::vector<std::size_t> changed;
  const std::size_t n = std::min(a.frames.size(), b.frames.size());
  for (std::size_t i = 0; i < n; ++i) {
    std::optional<double> before = recordedSafeAngleDeg(a.frames[i], goal_deg);
    if (!before && unrecorded) before = unrecorded(i);
    if (safeDirectionsDiffer(before, recordedSafeAngleDeg(b.frames[i], goal_deg))) {
      changed.push_back(i);
    }
  }
  return changed;
}

std::vector<std::size_t> changedSafeDirections(const Run& a, const Run& b, double goal_deg,
                                               const Parameters* shown) {
  if (!shown) return changedSafeDirections(a, b, goal_deg);
  const bool b_is_shown = b.meta && b.meta->parameters && *b.meta->parameters == *shown;
  std::unique_ptr<Planner> planner;
  Frame scratch;
  Solution solution;
  return changedSafeDirections(a, b, goal_deg, [&](std::size_t i) -> std::optional<double> {
    if (!a.hasScan(i)) return std::nullopt;
    if (b_is_shown) return recordedSafeAngleDeg(b.frames[i], goal_deg);
    if (!planner) planner = makePlanner(*shown);
    planner->solveInto(*a.frameAt(i, scratch).scan, solution);
    return safeAngleDeg(solution);
  });
}

bool safeDirectionsDiffer(std::optional<double> a_deg, std::optional<double> b_deg) {
  return a_deg.has_value() != b_deg.has_value() ||
         (a_deg && std::abs(wrapAngleDeg(*a_deg - wrapAngleDeg(*b_deg))) > 1e-6);
}

}  // namespace apfm
