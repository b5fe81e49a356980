#include "py_planner.h"

#include <algorithm>

#include "apfm/error.h"
#include "python_json.h"

namespace apfm::python {

PyPlanner::PyPlanner(const py::handle& callable, std::atomic<bool>* interrupted)
    : callable_(py::reinterpret_borrow<py::object>(callable)), interrupted_(interrupted) {}

PyPlanner::~PyPlanner() {
  py::gil_scoped_acquire gil;
  callable_ = py::object();
}

void PyPlanner::check(const py::handle& planner) {
  if (PyCallable_Check(planner.ptr()) == 0) {
    throw Error("planner: want a callable taking the request dict, not " +
                py::repr(planner).cast<std::string>());
  }
}

nlohmann::json PyPlanner::answer(const nlohmann::json& request) {
  py::gil_scoped_acquire gil;
  try {
    const py::object answer = callable_(fromJson(request));
    return toJson(answer, "the planner's answer");
  } catch (py::error_already_set& e) {
    if (e.matches(PyExc_KeyboardInterrupt) && interrupted_) *interrupted_ = true;
    // One line: the exception's type and message, without pybind11's traceback.
    std::string text;
    try {
      text = py::str(e.value()).cast<std::string>();
    } catch (const py::error_already_set&) {
      text = "(its message cannot be shown)";  // its __str__ raised too
    }
    std::replace(text.begin(), text.end(), '\n', ' ');
    const std::string type = e.type().attr("__name__").cast<std::string>();
    throw PlannerError("raised " + type + (text.empty() ? "" : ": " + text));
  } catch (const PlannerError&) {
    throw;
  } catch (const Error& e) {
    throw PlannerError(e.what());
  }
}

}  // namespace apfm::python
