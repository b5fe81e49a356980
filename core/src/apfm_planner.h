#pragma once

#include "apfm/kernel.h"
#include "apfm/planner.h"

namespace apfm {

/// The artificial potential field method of the spec, sections 1-5, with any kernel.
class ApfmPlanner final : public Planner {
 public:
  ApfmPlanner(const Parameters& params, const Kernel& kernel);
  Solution solve(const Scan& scan) const override;

 private:
  Parameters params_;
  const Kernel& kernel_;
};

}  // namespace apfm
