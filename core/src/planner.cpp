#include "apfm/planner.h"

#include "apf_planner.h"
#include "apfm/error.h"
#include "apfm/kernel.h"
#include "apfm/method_registry.h"
#include "reference_apfm_planner.h"

namespace apfm {

std::unique_ptr<Planner> makePlanner(const Parameters& params) {
  params.validate();
  const Method& m = methodByName(methodWord(params));
  if (m.fields == nullptr) {
    throw Error("method '" + methodWord(params) + "' has no fields to solve a scan into");
  }
  return m.fields(params);
}

std::unique_ptr<Planner> makeReferencePlanner(const Parameters& params) {
  params.validate();
  // The classic field is one pass over the beams already: it is its own reference.
  if (params.method == "apfm") {
    return std::make_unique<ReferenceApfmPlanner>(params, kernelByName(params.kernel));
  }
  return makePlanner(params);
}

}  // namespace apfm
