#pragma once

#include <pybind11/pybind11.h>

#include <atomic>
#include <nlohmann/json.hpp>

#include "apfm/external_planner.h"

namespace apfm::python {

namespace py = pybind11;

/// A Python callable as the exec protocol's planner: each step it is called with the request
/// as a dict and returns the answer as a dict (README, "Your own planner"). The loop runs with
/// the GIL released; answer() takes it for the call alone, so runs on several threads take
/// turns in the callable. A Python exception, or an answer that is not JSON, is a PlannerError
/// (the run ends as planner_error); a KeyboardInterrupt also sets `*interrupted`, so that the
/// caller raises it again once the run has ended.
class PyPlanner final : public ExternalPlanner {
 public:
  /// Takes a reference to `callable`: call with the GIL held.
  PyPlanner(const py::handle& callable, std::atomic<bool>* interrupted);
  /// Drops the reference, taking the GIL (the loop may end a planner without it).
  ~PyPlanner() override;
  PyPlanner(const PyPlanner&) = delete;
  PyPlanner& operator=(const PyPlanner&) = delete;

  nlohmann::json answer(const nlohmann::json& request) override;

  /// Throws apfm::Error unless `planner` is callable (GIL held).
  static void check(const py::handle& planner);

 private:
  py::object callable_;
  std::atomic<bool>* interrupted_;
};

}  // namespace apfm::python
