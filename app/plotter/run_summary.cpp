#include "run_summary.h"

#include <algorithm>
#include <memory>
#include <vector>

#include "apfm/error.h"
#include "apfm/planner.h"

namespace apfm::plotter {

void RunExtents::include(const FrameFacts& frame) {
  max_magnitude = std::max(max_magnitude, frame.field_peak);
  if (frame.far_range_m) {
    has_scans = true;
    max_range_m = std::max(max_range_m, *frame.far_range_m);
  }
  has_poses = has_poses || frame.has_pose;
}

apfm::Parameters runParameters(const apfm::Run& run, bool& from_run) {
  from_run = run.meta && run.meta->parameters;
  apfm::Parameters params = from_run ? *run.meta->parameters : apfm::Parameters{};
  if (from_run || run.frames.empty()) return params;
  // A bag brings no parameters: its frames are solved with the defaults at the sensor's range.
  apfm::Frame scratch;
  const apfm::Frame& first = run.frameAt(0, scratch);
  if (first.scan && first.total.empty() && first.scan->range_max_m) {
    params.range_max = *first.scan->range_max_m;
  }
  return params;
}

double medianStepS(const apfm::Run& run) {
  std::vector<double> steps;
  for (std::size_t i = 1; i < run.frames.size() && i <= 64; ++i) {
    const auto& a = run.frames[i - 1].time_s;
    const auto& b = run.frames[i].time_s;
    if (a && b && *b > *a) steps.push_back(*b - *a);
  }
  if (steps.empty()) return 0.0;
  std::nth_element(steps.begin(), steps.begin() + static_cast<long>(steps.size() / 2), steps.end());
  return steps[steps.size() / 2];
}

RunSummary summarizeRun(const apfm::Run& run, const std::function<void(double)>& progress,
                        const std::atomic<bool>* cancel) {
  RunSummary out;
  out.params = runParameters(run, out.params_from_run);
  std::unique_ptr<apfm::Planner> planner;
  try {
    planner = apfm::makePlanner(out.params);
  } catch (const apfm::Error&) {
    // Invalid parameters (a hand-edited recording): nothing is solved, the rest is measured.
  }
  FactsOptions options;
  options.planner = planner.get();
  options.progress = progress;
  options.cancel = cancel;
  out.facts = runFacts(run, out.params, out.params_from_run, options);
  for (const FrameFacts& frame : out.facts.frames) out.extents.include(frame);
  out.extents.median_step_s = medianStepS(run);
  return out;
}

}  // namespace apfm::plotter
