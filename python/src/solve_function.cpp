#include <memory>
#include <optional>

#include "apfm/planner.h"
#include "bindings.h"
#include "py_scan.h"
#include "py_solution.h"
#include "python_parameters.h"

namespace apfm::python {
namespace {

/// The planner of the last parameters a thread solved with: a sweep over many scans with the
/// same parameters builds it once (a planner is stateless between scans).
struct PlannerCache {
  Parameters params;
  std::unique_ptr<Planner> planner;
};

const Planner& plannerFor(const Parameters& params) {
  thread_local PlannerCache cache;
  if (!cache.planner || !(cache.params == params)) {
    cache.planner = makePlanner(params);
    cache.params = params;
  }
  return *cache.planner;
}

/// The planner of the defaults with a scan's own range (a call with no parameters), without
/// building and comparing Parameters: the common call in a loop over a run's scans.
const Planner& defaultPlannerFor(std::optional<double> range_max_m) {
  thread_local std::unique_ptr<Planner> planner;
  thread_local std::optional<double> range;
  if (!planner || range != range_max_m) {
    Parameters p;
    if (range_max_m) p.range_max = *range_max_m;
    planner = makePlanner(p);
    range = range_max_m;
  }
  return *planner;
}

PySolution solve(const PyScan& scan, const py::object& params, const py::kwargs& overrides) {
  // As `apfm fields`: the scan's own range is the sensor's and beats a parameters file; a
  // keyword beats it. The planner validates them (makePlanner, on a change of parameters).
  std::optional<Parameters> p;
  if (!params.is_none() || !overrides.empty()) {
    p = callParameters(params, overrides, scan.scan().range_max_m, Parameters{},
                       /*validate=*/false);
  }
  PySolution solution;
  {
    py::gil_scoped_release nogil;
    const Planner& planner = p ? plannerFor(*p) : defaultPlannerFor(scan.scan().range_max_m);
    planner.solveInto(scan.scan(), solution.solution());
  }
  return solution;
}

constexpr const char* kSolveDoc =
    R"doc(Solves one scan as `apfm fields` does: the obstacles, the three fields and the safe
direction (apfm.Solution).

params: None (the paper's Table 2), a dict as a parameters file holds it, or its path. The
scan's range_max is the sensor's and beats it; keyword overrides beat both: threshold=,
gamma=, goal_deg=, robot_width=, range_max=, kernel= (laplace, gaussian, sech, logistic),
method= (a method with fields: laplace, gaussian, sech, logistic, apf; apfm: kernel='s), and
any other parameters-file key.
Raises apfm.Error naming a bad parameter.)doc";

}  // namespace

void bindSolve(py::module_& m) {
  m.def("solve", &solve, py::arg("scan"), py::arg("params") = py::none(), kSolveDoc);
}

}  // namespace apfm::python
