#pragma once

#include "apfm/kernel.h"
#include "apfm/planner.h"

namespace apfm {

/// The spec's sections 1-5 as written: for each beam, for each obstacle, one kernel shape. Slow
/// and obviously right: the oracle of the tests and the baseline of the benchmarks.
class ReferenceApfmPlanner final : public Planner {
 public:
  ReferenceApfmPlanner(const Parameters& params, const Kernel& kernel);
  Solution solve(const Scan& scan) const override;

 private:
  Parameters params_;
  const Kernel& kernel_;
};

}  // namespace apfm
