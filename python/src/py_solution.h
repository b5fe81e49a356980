#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>

#include "apfm/solution.h"

namespace apfm::python {

namespace py = pybind11;

/// apfm.Solution: what the planner made of one scan, as `apfm fields` prints it. The arrays are
/// made when read, so that a caller who wants only the safe direction pays for no copies.
class PySolution {
 public:
  /// A Solution to fill, its buffers those of a dropped apfm.Solution when there is one (a loop
  /// over scans then allocates nothing once they have grown). With the GIL held.
  PySolution();
  PySolution(PySolution&&) noexcept = default;
  PySolution& operator=(PySolution&&) noexcept = default;
  /// Gives the buffers back for the next solve (the GIL is held: a Python object is dropped).
  ~PySolution();

  /// The solution to fill (before it is handed to Python).
  Solution& solution() { return *s_; }

  double safeAngleDeg() const;
  py::array_t<double> anglesDeg() const;
  py::array_t<double> repulsive() const { return array(s_->repulsive); }
  py::array_t<double> attractive() const { return array(s_->attractive); }
  py::array_t<double> total() const { return array(s_->total); }
  py::list obstacles() const;
  std::size_t safeIndex() const { return s_->safe_index; }
  std::size_t size() const { return s_->total.size(); }

 private:
  static py::array_t<double> array(const std::vector<double>& v);

  std::unique_ptr<Solution> s_;
};

void bindSolution(py::module_& m);

}  // namespace apfm::python
