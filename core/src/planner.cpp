#include "apfm/planner.h"

#include "apf_planner.h"
#include "apfm_planner.h"
#include "reference_apfm_planner.h"

namespace apfm {

std::unique_ptr<Planner> makePlanner(const Parameters& params) {
  params.validate();
  if (params.method == "apf") return std::make_unique<ApfPlanner>(params);
  return std::make_unique<ApfmPlanner>(params, kernelByName(params.kernel));
}

std::unique_ptr<Planner> makeReferencePlanner(const Parameters& params) {
  params.validate();
  // The classic field is one pass over the beams already: it is its own reference.
  if (params.method == "apf") return std::make_unique<ApfPlanner>(params);
  return std::make_unique<ReferenceApfmPlanner>(params, kernelByName(params.kernel));
}

}  // namespace apfm
