#include <memory>

#include "apf_planner.h"
#include "apfm/kernel.h"
#include "apfm_planner.h"
#include "methods.h"

namespace apfm {
namespace {

// The APFM (with its kernel) and the classic APF drive by the safe direction of their fields,
// as the paper's loop always did.
class FieldMethod final : public MethodPlanner {
 public:
  explicit FieldMethod(std::unique_ptr<Planner> planner) : planner_(std::move(planner)) {}
  void plan(const PlannerRequest& request, PlannerCommand& out) override {
    planner_->solveInto(*request.scan, out.solution);
    out.has_fields = true;
    out.velocity = false;
    out.safe_angle_rad = out.solution.safe_angle_rad;
  }

 private:
  std::unique_ptr<Planner> planner_;
};

}  // namespace

std::unique_ptr<Planner> makeApfmFields(const Parameters& params) {
  return std::make_unique<ApfmPlanner>(params, kernelByName(params.kernel));
}

std::unique_ptr<Planner> makeApfFields(const Parameters& params) {
  return std::make_unique<ApfPlanner>(params);
}

std::unique_ptr<MethodPlanner> makeFieldMethod(const Parameters& params) {
  return std::make_unique<FieldMethod>(params.method == "apf" ? makeApfFields(params)
                                                              : makeApfmFields(params));
}

}  // namespace apfm
