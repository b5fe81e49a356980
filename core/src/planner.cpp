#include "apfm/planner.h"

#include "apf_planner.h"
#include "apfm_planner.h"

namespace apfm {

std::unique_ptr<Planner> makePlanner(const Parameters& params) {
  params.validate();
  if (params.method == "apf") return std::make_unique<ApfPlanner>(params);
  return std::make_unique<ApfmPlanner>(params, kernelByName(params.kernel));
}

}  // namespace apfm
