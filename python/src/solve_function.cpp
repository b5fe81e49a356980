#include <memory>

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

PySolution solve(const PyScan& scan, const py::object& params, const py::kwargs& overrides) {
  // As `apfm fields`: the scan's own range is the sensor's and beats a parameters file; a
  // keyword beats it.
  const Parameters p = callParameters(params, overrides, scan.scan().range_max_m);
  auto solution = std::make_shared<Solution>();
  {
    py::gil_scoped_release nogil;
    plannerFor(p).solveInto(scan.scan(), *solution);
  }
  return PySolution(std::move(solution));
}

}  // namespace

void bindSolve(py::module_& m) {
  m.def("solve", &solve, py::arg("scan"), py::arg("params") = py::none(),
        R"doc(Solves one scan as `apfm fields` does: the obstacles, the three fields and the safe
direction (apfm.Solution).

params: None (the paper's Table 2), a dict as a parameters file holds it, or its path. The
scan's range_max is the sensor's and beats it; keyword overrides beat both: threshold=,
gamma=, goal_deg=, robot_width=, range_max=, kernel= (laplace, gaussian, sech, logistic),
method= (apfm, apf, or a kernel's name), and any other parameters-file key.
Raises apfm.Error naming a bad parameter.)doc");
}

}  // namespace apfm::python
