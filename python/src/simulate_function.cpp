#include <pybind11/stl.h>

#include <atomic>
#include <cmath>

#include "apfm/angles.h"
#include "apfm/error.h"
#include "apfm/json_path.h"
#include "apfm/sim/navigator.h"
#include "apfm/sim/recorder.h"
#include "apfm/sim/room_file.h"
#include "apfm/sim/room_loader.h"
#include "bindings.h"
#include "py_planner.h"
#include "py_run.h"
#include "python_json.h"
#include "python_parameters.h"

namespace apfm::python {
namespace {

/// `count` finite numbers from a sequence, or an error naming `what` and the form wanted.
std::vector<double> numbers(const py::object& value, std::size_t count, const std::string& what,
                            const std::string& form) {
  std::vector<double> v;
  try {
    v = value.cast<std::vector<double>>();
  } catch (const py::cast_error&) {
  }
  if (v.size() != count ||
      !std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); })) {
    throw Error(what + ": " + py::repr(value).cast<std::string>() + " is not " + form);
  }
  return v;
}

sim::Room roomFrom(const py::object& room, const Parameters& params,
                   const std::vector<std::string>& model_paths) {
  if (py::isinstance<py::dict>(room)) {
    return sim::roomFromJson(toJson(room, "room"), JsonPath("room"));
  }
  const std::string path = pathOf(room, "room");
  std::vector<std::string> warnings;
  sim::Room out;
  {
    py::gil_scoped_release nogil;
    out = sim::loadRoom(path, params, "", &warnings, model_paths);
  }
  const py::object warn = py::module_::import("warnings").attr("warn");
  for (const auto& w : warnings) warn(w, py::module_::import("builtins").attr("RuntimeWarning"));
  return out;
}

PyRun simulate(const py::object& room_arg, const py::object& params, const py::object& planner,
               const py::object& start, const py::object& goal, const py::object& method,
               const std::vector<std::string>& model_paths, const py::kwargs& kwargs) {
  py::dict overrides(kwargs);
  if (!planner.is_none()) {
    PyPlanner::check(planner);
    if (!method.is_none()) throw Error("simulate: give planner or method, not both");
  }
  if (!method.is_none()) overrides["method"] = method;
  const Parameters p = callParameters(params, overrides);
  sim::Room room = roomFrom(room_arg, p, model_paths);
  // As `apfm simulate --start X,Y,YAW_DEG --goal X,Y`.
  if (!start.is_none()) {
    const auto v = numbers(start, 3, "start", "(x, y, yaw_deg)");
    room.setStart(Pose2D{v[0], v[1], degToRad(v[2])});
  }
  if (!goal.is_none()) {
    const auto v = numbers(goal, 2, "goal", "(x, y)");
    room.setGoal(Eigen::Vector2d(v[0], v[1]));
  }
  sim::validateRoom(room, JsonPath(start.is_none() && goal.is_none() ? "the room" : "start/goal"));

  std::atomic<bool> interrupted{false};
  sim::Navigator navigator =
      planner.is_none()
          ? sim::Navigator(room, p)
          : sim::Navigator(room, p, std::make_unique<PyPlanner>(planner, &interrupted));
  navigator.keepNewestFrameOnly();
  sim::Recorder recorder(p, sim::roomToJson(room));
  {
    py::gil_scoped_release nogil;
    for (std::size_t step = 1;; ++step) {
      const std::size_t before = navigator.frameCount();
      const bool more = navigator.step();
      // A step whose planner failed records no frame: the frames before it are the run.
      if (navigator.frameCount() > before) recorder.addFrame(navigator.frames().back());
      if (!more) break;
      // Ctrl+C between steps, as `apfm simulate` takes SIGINT.
      if (step % 64 == 0) {
        py::gil_scoped_acquire gil;
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      }
    }
    recorder.finish(std::string(sim::statusName(navigator.status())), navigator.pose());
  }
  if (interrupted) {
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw py::error_already_set();
  }
  if (navigator.status() == sim::NavigationStatus::kPlannerError) {
    // As `apfm simulate` says it on stderr; the Run keeps the frames before the step.
    py::module_::import("warnings")
        .attr("warn")("simulate: " + navigator.plannerError(),
                      py::module_::import("builtins").attr("RuntimeWarning"));
  }
  return PyRun(Run(recorder.run()), "simulate");
}

}  // namespace

void bindSimulate(py::module_& m) {
  m.def("simulate", &simulate, py::arg("room"), py::arg("params") = py::none(),
        py::arg("planner") = py::none(), py::arg("start") = py::none(),
        py::arg("goal") = py::none(), py::arg("method") = py::none(),
        py::arg("model_paths") = std::vector<std::string>{},
        R"doc(Runs the paper's navigation loop in a room, as `apfm simulate` does, and returns the
recording as a Run (run.status says how it ended; run.save(path) writes it).

room: a room file or a Gazebo world (.sdf, .world) path, or a room file's dict.
params: None, a dict as a parameters file holds it, or its path; keyword overrides beat it.
start: (x, y, yaw_deg) and goal: (x, y), world frame, instead of the room's.
planner: a callable planner(request: dict) -> dict speaking the exec protocol (README, "Your
  own planner"): each step it gets {"step", "time_s", "pose": {"x", "y", "yaw_deg"}, "goal":
  {"x", "y"} or None, "robot", "scan": {"angle_min_deg", "angle_increment_deg", "range_min",
  "range_max", "ranges" (m, None for no return)}} and answers {"safe_angle_deg": H} (turn by H,
  drive speed * step_time, turn back) or {"v": m/s, "w": rad/s} (an exact arc for step_time,
  clamped to the robot's limits), optionally with "fields" and "debug". An exception or a bad
  answer ends the run as status planner_error (a RuntimeWarning says the step and why), the
  frames before kept. The C++ loop runs with the GIL released and takes it for each call.
  run.parameters are the loop's (the method recorded is not the callable's).
method: one word of the method registry: laplace, gaussian, sech, logistic (APFM with that
  kernel), apf, dwa, vfh, ftg, or exec:COMMAND (a planner program, as --method takes it);
  apfm is APFM with the kernel= keyword's kernel. Not with planner.
model_paths: folders searched first for a world's model:// URIs.
Raises apfm.Error with the command line's one-line message.)doc");
}

}  // namespace apfm::python
