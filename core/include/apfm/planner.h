#pragma once

#include <memory>

#include "apfm/parameters.h"
#include "apfm/scan.h"
#include "apfm/solution.h"

namespace apfm {

/// A local planner: one scan in, the fields and the safe direction out. Stateless between
/// scans, so one planner may serve many threads. A new planner is one new subclass plus its
/// case in makePlanner.
class Planner {
 public:
  virtual ~Planner() = default;
  virtual Solution solve(const Scan& scan) const = 0;
  /// The same answer as solve(), written into `out`: its vectors are overwritten but keep their
  /// capacity, so a caller that solves scan after scan with one Solution allocates nothing once
  /// the buffers have grown. The default copies solve()'s result.
  virtual void solveInto(const Scan& scan, Solution& out) const { out = solve(scan); }
};

/// The planner that `params.method` (and for "apfm", `params.kernel`) names. Validates params
/// first; throws apfm::Error on bad ones.
std::unique_ptr<Planner> makePlanner(const Parameters& params);

/// The spec transcribed literally (for each beam, for each obstacle, one kernel shape): the
/// oracle the fast planners are tested against and the baseline the benchmarks compare with.
/// Same parameters and answers as makePlanner, within the spec's tolerance.
std::unique_ptr<Planner> makeReferencePlanner(const Parameters& params);

}  // namespace apfm
