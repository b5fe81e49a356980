#include <pybind11/pybind11.h>

#include "apfm/error.h"
#include "bindings.h"
#include "py_run.h"
#include "py_scan.h"
#include "py_solution.h"

PYBIND11_MODULE(_apfm, m) {
  namespace py = pybind11;
  m.doc() = "The APFM Plotter's libraries: runs, fields, simulations and evaluations";
  m.attr("__version__") = APFM_VERSION;
  // Every reader's and validator's error, with the one-line message the command line prints
  // after "apfm: ".
  py::register_exception<apfm::Error>(m, "Error", PyExc_ValueError);
  apfm::python::bindScan(m);
  apfm::python::bindSolution(m);
  apfm::python::bindRun(m);
  apfm::python::bindLoad(m);
  apfm::python::bindSolve(m);
  apfm::python::bindSimulate(m);
  apfm::python::bindEvaluate(m);
}
