#include <pybind11/stl.h>

#include <atomic>
#include <filesystem>
#include <map>
#include <set>

#include "apfm/error.h"
#include "apfm/eval/benchmark.h"
#include "apfm/eval/evaluator.h"
#include "bindings.h"
#include "py_planner.h"
#include "python_parameters.h"

namespace apfm::python {
namespace {

std::vector<std::string> methodList(const py::object& methods, bool planner) {
  if (methods.is_none())
    return planner ? std::vector<std::string>{} : std::vector<std::string>{"laplace"};
  // A str is a comma-separated list, as --kernels takes it.
  const py::object items = py::isinstance<py::str>(methods) ? methods.attr("split")(",") : methods;
  std::vector<std::string> out;
  for (const auto& m : items) {
    const std::string name = py::str(m).attr("strip")().cast<std::string>();
    if (!name.empty()) out.push_back(name);
  }
  if (out.empty()) throw Error("evaluate: methods names no method");
  return out;
}

/// The rows' name of a planner callable: python:NAME, its __qualname__ (or its type's name).
std::string plannerName(const py::handle& planner) {
  for (const char* attr : {"__qualname__", "__name__"}) {
    if (py::hasattr(planner, attr) && py::isinstance<py::str>(planner.attr(attr))) {
      return "python:" + planner.attr(attr).cast<std::string>();
    }
  }
  return "python:" + py::type::handle_of(planner).attr("__qualname__").cast<std::string>();
}

py::dict rowToDict(const eval::RunMetrics& r) {
  py::dict d;
  d["room"] = r.room;
  d["difficulty"] = r.difficulty;
  d["method"] = r.method;
  d["status"] = r.status;
  d["steps"] = r.steps;
  d["path_length_m"] = r.path_length_m;
  d["path_efficiency"] = r.path_efficiency;
  d["min_clearance_m"] = r.min_clearance_m;
  d["mean_clearance_m"] = r.mean_clearance_m;
  d["heading_oscillation_deg"] = r.heading_oscillation_deg;
  d["mean_compute_us"] = r.mean_compute_us;
  d["max_compute_us"] = r.max_compute_us;
  d["time_s"] = r.time_s;
  d["score"] = r.score ? py::object(py::float_(*r.score)) : py::object(py::none());
  return d;
}

py::list evaluate(const py::object& rooms_arg, const std::optional<std::string>& benchmark,
                  const py::object& methods_arg, const py::object& params,
                  const py::object& planner, const std::optional<int> jobs,
                  const std::vector<std::string>& model_paths) {
  // The steps of `apfm evaluate --rooms ... [--benchmark B] [--kernels M] [--params P]`.
  const eval::Benchmark protocol = eval::Benchmark::load(benchmark.value_or("rooms"));
  const nlohmann::json user = parametersJson(params);
  if (!planner.is_none()) PyPlanner::check(planner);
  const std::vector<std::string> methods = methodList(methods_arg, !planner.is_none());
  std::map<std::string, Parameters> per_method;
  for (const auto& m : methods) {
    per_method[m] = protocol.parametersFor(m, user, parametersSource(params));
  }
  // A planner's runs take the parameters the protocol gives an exec: planner (its rules and
  // robot, no method's own row); the method fields stay the defaults, unused by its loop.
  Parameters planner_params;
  if (!planner.is_none()) {
    planner_params = protocol.parametersFor("exec:python", user, parametersSource(params));
    const Parameters defaults;
    planner_params.method = defaults.method;
    planner_params.kernel = defaults.kernel;
    planner_params.exec_command = defaults.exec_command;
  }
  const Parameters base = per_method.empty() ? planner_params : per_method.begin()->second;
  const std::string planner_name = planner.is_none() ? "" : plannerName(planner);
  // A folder as --rooms names one, or files of rooms and worlds; a benchmark's reference file
  // is looked up in each folder they come from.
  std::vector<std::string> files, folders;
  const bool is_folder =
      !py::isinstance<py::list>(rooms_arg) && !py::isinstance<py::tuple>(rooms_arg);
  if (is_folder) {
    folders.push_back(pathOf(rooms_arg, "evaluate: rooms"));
  } else {
    std::set<std::string> seen;
    for (const auto& r : rooms_arg) {
      files.push_back(pathOf(r, "evaluate: rooms"));
      const std::string dir = std::filesystem::path(files.back()).parent_path().string();
      if (seen.insert(dir).second) folders.push_back(dir.empty() ? "." : dir);
    }
    if (files.empty()) throw Error("evaluate: rooms is an empty list");
  }
  if (jobs && *jobs < 1) throw Error("evaluate: jobs: want at least 1 (None: every core)");

  std::vector<eval::RunMetrics> rows;
  std::vector<std::string> warnings;
  std::atomic<bool> interrupted{false};
  {
    py::gil_scoped_release nogil;
    std::vector<eval::GeneratedRoom> rooms = is_folder
                                                 ? eval::loadRoomDir(folders[0], base, model_paths)
                                                 : eval::loadRoomFiles(files, base, model_paths);
    for (auto& room : rooms) protocol.prepare(room);
    std::map<std::string, double> reference;
    if (protocol.scored()) {
      for (const auto& dir : folders) reference.merge(protocol.readReference(dir, &warnings));
    }
    eval::Evaluator evaluator(methods, base, jobs.value_or(0));
    if (!planner.is_none()) per_method[planner_name] = planner_params;
    evaluator.setMethodParameters(per_method);
    if (!planner.is_none()) {
      // The handle is not counted: the caller's argument keeps the callable alive for the call.
      const py::handle callable = planner;
      evaluator.addExternalMethod(planner_name, [callable, &interrupted] {
        // After a Ctrl+C in the planner the runs left end at once.
        if (interrupted) throw Error("interrupted");
        py::gil_scoped_acquire gil;
        return std::make_unique<PyPlanner>(callable, &interrupted);
      });
    }
    try {
      rows = evaluator.run(rooms);
      protocol.score(rows, reference, &warnings);
    } catch (const Error&) {
      if (!interrupted) throw;
    }
  }
  if (interrupted) {
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw py::error_already_set();
  }
  const py::object warn = py::module_::import("warnings").attr("warn");
  for (const auto& w : warnings) warn(w, py::module_::import("builtins").attr("RuntimeWarning"));
  py::list out;
  for (const auto& r : rows) out.append(rowToDict(r));
  return out;
}

}  // namespace

void bindEvaluate(py::module_& m) {
  m.def(
      "evaluate", &evaluate, py::arg("rooms"), py::arg("benchmark") = py::none(),
      py::arg("methods") = py::none(), py::arg("params") = py::none(),
      py::arg("planner") = py::none(), py::arg("jobs") = py::none(),
      py::arg("model_paths") = std::vector<std::string>{},
      R"doc(Runs every method in every room, as `apfm evaluate --rooms` does, and returns the rows of
results.csv as dicts (room, difficulty, method, status, steps, path_length_m,
path_efficiency, min_clearance_m, mean_clearance_m, heading_oscillation_deg,
mean_compute_us, max_compute_us, time_s, score; score None when not scored).

rooms: a folder of room files and worlds, or a list of their paths (a benchmark's
reference file, BARN's optimal_paths.csv, is read from their folders).
benchmark: a built-in protocol (barn) or a protocol file; None: our own rooms' protocol.
methods: a list or a comma-separated str of the method registry's words (laplace, gaussian,
  sech, logistic, apf, dwa, vfh, ftg, exec:COMMAND); default laplace, or none with planner.
params: a dict as a parameters file holds it, or its path: the base of every run.
planner: a callable planner(request: dict) -> dict speaking the exec protocol, as simulate's
  planner: evaluated after the methods, its rows' method python:NAME (its __qualname__), with
  the parameters the benchmark gives an exec: planner. A run whose planner raises or answers badly is
  status planner_error (one line on stderr) and the evaluation goes on.
jobs: threads (None: every core). The GIL is released while the runs go; a Python planner
  takes it for each call, so with jobs > 1 the calls take turns (the simulation still runs in
  parallel).
Raises apfm.Error with the command line's one-line message.)doc");
}

}  // namespace apfm::python
