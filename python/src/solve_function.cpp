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

/// The GIL given up for a scope, without pybind11's bookkeeping of its thread states.
class GilReleased {
 public:
  GilReleased() : state_(PyEval_SaveThread()) {}
  ~GilReleased() { PyEval_RestoreThread(state_); }
  GilReleased(const GilReleased&) = delete;
  GilReleased& operator=(const GilReleased&) = delete;

 private:
  PyThreadState* state_;
};

/// solve() as pybind11 dispatches it: every call but the plainest, and every error.
PyObject* parsedSolve = nullptr;

/// apfm.solve(scan) with nothing else, the call of a loop over a run's scans, without pybind11's
/// dispatcher (its argument vectors, the keyword dict, the overload loop): a vectorcall function
/// that takes the Scan, solves it with the GIL released and returns the Solution. Any other call
/// (params, keywords, not a Scan) and any error go to parsedSolve, which parses, solves and
/// raises exactly as it always did.
PyObject* fastSolve(PyObject*, PyObject* const* args, Py_ssize_t nargs, PyObject* kwnames) {
  if (nargs == 1 && kwnames == nullptr) {
    try {
      py::detail::make_caster<PyScan> caster;
      if (caster.load(args[0], /*convert=*/false)) {
        const PyScan& scan = py::detail::cast_op<const PyScan&>(caster);
        PySolution solution;
        {
          GilReleased nogil;
          defaultPlannerFor(scan.scan().range_max_m).solveInto(scan.scan(), solution.solution());
        }
        return py::cast(std::move(solution)).release().ptr();
      }
    } catch (...) {
      // parsedSolve raises it as apfm.Error (or what it is), with its message.
    }
  }
  return PyObject_Vectorcall(parsedSolve, args, static_cast<std::size_t>(nargs), kwnames);
}

constexpr const char* kSolveDoc =
    R"doc(solve(scan, params=None, **overrides)
--

Solves one scan as `apfm fields` does: the obstacles, the three fields and the safe
direction (apfm.Solution).

params: None (the paper's Table 2), a dict as a parameters file holds it, or its path. The
scan's range_max is the sensor's and beats it; keyword overrides beat both: threshold=,
gamma=, goal_deg=, robot_width=, range_max=, kernel= (laplace, gaussian, sech, logistic),
method= (a method with fields: laplace, gaussian, sech, logistic, apf; apfm: kernel='s), and
any other parameters-file key.
Raises apfm.Error naming a bad parameter.)doc";

PyMethodDef solveDef = {"solve",
                        reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)()>(&fastSolve)),
                        METH_FASTCALL | METH_KEYWORDS, kSolveDoc};

}  // namespace

void bindSolve(py::module_& m) {
  // The parsing function is the module's (private) attribute, which keeps it alive as long as
  // the module; apfm.solve is the fast one, a function of the module (so it pickles by name).
  py::cpp_function parsed(&solve, py::name("solve"), py::scope(m), py::arg("scan"),
                          py::arg("params") = py::none());
  m.attr("_solve_parsed") = parsed;
  parsedSolve = parsed.ptr();
  py::object fast = py::reinterpret_steal<py::object>(
      PyCFunction_NewEx(&solveDef, m.ptr(), py::str("apfm._apfm").ptr()));
  if (!fast) throw py::error_already_set();
  m.attr("solve") = fast;
}

}  // namespace apfm::python
