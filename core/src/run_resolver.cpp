#include "apfm/run_resolver.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <thread>

#include "apfm/angles.h"
#include "apfm/block_pipeline.h"
#include "apfm/error.h"
#include "apfm/forces_file.h"
#include "apfm/method_planner.h"
#include "apfm/method_registry.h"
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

bool hasFields(const Parameters& params) {
  return methodByName(methodWord(params)).fields != nullptr;
}

// The goal point of a recording's room (meta.room.goal {x, y}), if it names one.
std::optional<Eigen::Vector2d> recordedGoal(const Run& run) {
  if (!run.meta || !run.meta->room.is_object()) return std::nullopt;
  const auto it = run.meta->room.find("goal");
  if (it == run.meta->room.end() || !it->is_object()) return std::nullopt;
  const auto x = it->find("x"), y = it->find("y");
  if (x == it->end() || y == it->end() || !x->is_number() || !y->is_number()) return std::nullopt;
  return Eigen::Vector2d(x->get<double>(), y->get<double>());
}

// Every frame decided again in order by one instance of the method (it may keep state between
// frames; an exec planner is one process for the run).
ResolvedFrames decideFrames(const Run& run, const Parameters& params,
                            const std::function<void(std::size_t, Frame&&)>& sink) {
  const auto method = makeMethodPlanner(params);
  ResolvedFrames out;
  Frame scratch;
  for (std::size_t i = 0; i < run.frames.size(); ++i) {
    const Frame& in = run.frameAt(i, scratch);
    if (!in.scan) {
      sink(i, Frame(in));
      continue;
    }
    sink(i, redecideFrame(in, recordedRequest(run, i, in, params), *method));
    ++out.solved;
  }
  return out;
}

}  // namespace

PlannerRequest recordedRequest(const Run& run, std::size_t index, const Frame& frame,
                               const Parameters& params) {
  PlannerRequest request;
  request.step = index;
  request.time_s = frame.time_s.value_or(static_cast<double>(index) * params.step_time);
  request.pose_world = frame.pose_world.value_or(Pose2D{});
  request.goal_world = recordedGoal(run);
  request.goal_rad = degToRad(params.goal_deg);
  if (request.goal_world && frame.pose_world) {
    const Eigen::Vector2d to_goal =
        *request.goal_world - Eigen::Vector2d(frame.pose_world->x_m, frame.pose_world->y_m);
    request.goal_rad = wrapAngle(std::atan2(to_goal.y(), to_goal.x()) - frame.pose_world->yaw_rad);
  }
  request.scan = &*frame.scan;
  request.params = &params;
  if (index == 0) return request;  // at rest at the start
  const Frame& before = run.frames[index - 1];
  if (before.command_v_mps && before.command_w_rad_s) {
    request.v_mps = *before.command_v_mps;
    request.w_rad_s = *before.command_w_rad_s;
  } else if (recordedSafeAngleDeg(before)) {
    // After a heading the loop drives at the run's speed and turns back: no turn rate.
    request.v_mps = run.meta && run.meta->parameters ? run.meta->parameters->speed : params.speed;
  } else if (before.pose_world && frame.pose_world && before.time_s && frame.time_s &&
             *frame.time_s > *before.time_s) {
    const double dt = *frame.time_s - *before.time_s;
    const Pose2D& a = *before.pose_world;
    const Pose2D& b = *frame.pose_world;
    // Forward speed along the earlier heading (negative when it backed up).
    request.v_mps =
        ((b.x_m - a.x_m) * std::cos(a.yaw_rad) + (b.y_m - a.y_m) * std::sin(a.yaw_rad)) / dt;
    request.w_rad_s = wrapAngle(b.yaw_rad - a.yaw_rad) / dt;
  }
  return request;
}

Frame redecideFrame(const Frame& frame, const PlannerRequest& request, MethodPlanner& method) {
  PlannerCommand command;
  try {
    method.plan(request, command);
  } catch (const PlannerError& e) {
    throw Error("frame " + std::to_string(request.step) + ": " + e.what());
  }
  clampToRobot(command, *request.params);
  Frame out = frameFromCommand(*frame.scan, command);
  out.time_s = frame.time_s;
  out.pose_world = frame.pose_world;
  return out;
}

Frame resolveRunFrame(const Run& run, std::size_t index, const Parameters& params) {
  Frame scratch;
  const Frame& frame = run.frameAt(index, scratch);
  if (!frame.scan) throw Error("frame " + std::to_string(index) + ": no scan to re-solve");
  if (hasFields(params)) {
    Solution solution;
    return resolveFrame(frame, *makePlanner(params), solution);
  }
  if (params.method == "exec") {
    throw Error("frame " + std::to_string(index) +
                ": an exec planner re-decides the whole run only (one process a run)");
  }
  const auto method = makeMethodPlanner(params);
  return redecideFrame(frame, recordedRequest(run, index, frame, params), *method);
}

ResolveBase resolveBase(const Run& run) {
  ResolveBase out;
  if (run.meta && run.meta->parameters) out.parameters = *run.meta->parameters;
  Frame scratch;
  if (!run.meta && !run.frames.empty()) {
    const Frame& first = run.frameAt(0, scratch);
    if (first.scan) out.sensor_range_m = first.scan->range_max_m;
  }
  return out;
}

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
  if (!hasFields(params)) {
    params.validate();
    requireScans(run, source);
    ResolvedFrames out = decideFrames(run, params, sink);
    out.warnings = resolveWarnings(run, out.solved, source);
    return out;
  }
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
    if (safeDirectionsDiffer(before, recordedSafeAngleDeg(b.frames[i], goal_deg)) ||
        commandsDiffer(a.frames[i], b.frames[i])) {
      changed.push_back(i);
    }
  }
  return changed;
}

std::vector<std::size_t> changedSafeDirections(const Run& a, const Run& b, double goal_deg,
                                               const Parameters* shown) {
  if (!shown) return changedSafeDirections(a, b, goal_deg);
  const bool b_is_shown = b.meta && b.meta->parameters && *b.meta->parameters == *shown;
  // A shown method without fields is not solved: such a frame then counts as changed.
  if (!b_is_shown && !hasFields(*shown)) return changedSafeDirections(a, b, goal_deg);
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

bool commandsDiffer(const Frame& a, const Frame& b) {
  const bool a_has = a.command_v_mps && a.command_w_rad_s;
  const bool b_has = b.command_v_mps && b.command_w_rad_s;
  if (a_has != b_has) return true;
  return a_has && (std::abs(*a.command_v_mps - *b.command_v_mps) > 1e-9 ||
                   std::abs(*a.command_w_rad_s - *b.command_w_rad_s) > 1e-9);
}

}  // namespace apfm
