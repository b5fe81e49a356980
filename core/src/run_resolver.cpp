#include "apfm/run_resolver.h"

#include <cmath>

#include "apfm/angles.h"
#include "apfm/error.h"
#include "apfm/forces_file.h"
#include "apfm/obstacle_detector.h"
#include "apfm/planner.h"

namespace apfm {

Run resolveRun(const Run& run, const Parameters& params, const std::string& source) {
  const auto planner = makePlanner(params);
  Run out;
  out.meta = run.meta.value_or(RecordingMeta{});
  out.meta->parameters = params;
  out.start_time_ns = run.start_time_ns;  // a bag's clock: the re-solved run keeps its stamps
  out.frames.reserve(run.frames.size());
  std::size_t solved = 0;
  Frame scratch;
  for (std::size_t i = 0; i < run.frames.size(); ++i) {
    const Frame& in = run.frameAt(i, scratch);
    if (!in.scan) {
      out.frames.push_back(in);
      continue;
    }
    Frame f = frameFromSolution(*in.scan, planner->solve(*in.scan));
    f.time_s = in.time_s;
    f.pose_world = in.pose_world;
    out.frames.push_back(std::move(f));
    ++solved;
  }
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
    const auto x = recordedSafeAngleDeg(a.frames[i], goal_deg);
    const auto y = recordedSafeAngleDeg(b.frames[i], goal_deg);
    if (x.has_value() != y.has_value() || (x && std::abs(wrapAngleDeg(*x - *y)) > 1e-6)) {
      changed.push_back(i);
    }
  }
  return changed;
}

}  // namespace apfm
