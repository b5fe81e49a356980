#pragma once

#include <pybind11/pybind11.h>

namespace apfm::python {

namespace py = pybind11;

// The module's functions, each in its own file; module.cpp adds them and the classes.
void bindLoad(py::module_& m);      ///< load, resolve (load_function.cpp)
void bindSolve(py::module_& m);     ///< solve (solve_function.cpp)
void bindSimulate(py::module_& m);  ///< simulate (simulate_function.cpp)
void bindEvaluate(py::module_& m);  ///< evaluate (evaluate_function.cpp)

}  // namespace apfm::python
