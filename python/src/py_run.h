#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <string>

#include "apfm/run.h"

namespace apfm::python {

namespace py = pybind11;

/// apfm.Run: a run as the programs read it (bag::loadRun) or the simulator made it, held once
/// and never changed (copies of a Run share it). Arrays are made on each access.
class PyRun {
 public:
  PyRun(Run run, std::string source)
      : run_(std::make_shared<const Run>(std::move(run))), source_(std::move(source)) {}

  const Run& run() const { return *run_; }
  /// The file it came from, or what made it ("simulate"), for messages.
  const std::string& source() const { return source_; }
  std::size_t size() const { return run_->frames.size(); }

  py::array_t<double> timeS() const;
  /// [N, 3]: x (m), y (m), yaw (degrees), world frame; NaN rows where a frame has no pose.
  py::array_t<double> pose() const;
  /// Degrees, robot frame, (-180, 180]: recorded, or for a paper-node file the spec's smallest
  /// total; NaN where a frame has none (a bag's frames are not solved).
  py::array_t<double> safeAngleDeg() const;
  /// Frame i's scan (negative i counts from the end), or None. Throws IndexError.
  py::object scan(long long i) const;
  py::dict parameters() const;
  py::object status() const;

 private:
  std::size_t index(long long i) const;

  std::shared_ptr<const Run> run_;
  std::string source_;
};

void bindRun(py::module_& m);

}  // namespace apfm::python
