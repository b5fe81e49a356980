#include "py_run.h"

#include <limits>

#include "apfm/angles.h"
#include "apfm/bag/recording_file.h"
#include "apfm/parameters_file.h"
#include "apfm/run_resolver.h"
#include "py_scan.h"
#include "python_json.h"
#include "python_parameters.h"

namespace apfm::python {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

py::array_t<double> PyRun::timeS() const {
  py::array_t<double> out(static_cast<py::ssize_t>(size()));
  double* o = out.mutable_data();
  for (std::size_t i = 0; i < size(); ++i) o[i] = run_->frames[i].time_s.value_or(kNaN);
  return out;
}

py::array_t<double> PyRun::pose() const {
  py::array_t<double> out({static_cast<py::ssize_t>(size()), py::ssize_t{3}});
  double* o = out.mutable_data();
  for (std::size_t i = 0; i < size(); ++i, o += 3) {
    const auto& p = run_->frames[i].pose_world;
    o[0] = p ? p->x_m : kNaN;
    o[1] = p ? p->y_m : kNaN;
    o[2] = p ? tidyDeg(radToDeg(p->yaw_rad)) : kNaN;
  }
  return out;
}

py::array_t<double> PyRun::safeAngleDeg() const {
  const double goal_deg =
      run_->meta && run_->meta->parameters ? run_->meta->parameters->goal_deg : 0.0;
  py::array_t<double> out(static_cast<py::ssize_t>(size()));
  double* o = out.mutable_data();
  for (std::size_t i = 0; i < size(); ++i) {
    o[i] = recordedSafeAngleDeg(run_->frames[i], goal_deg).value_or(kNaN);
  }
  return out;
}

std::size_t PyRun::index(long long i) const {
  const auto n = static_cast<long long>(size());
  if (i < -n || i >= n) {
    throw py::index_error("frame " + std::to_string(i) + " of a run of " + std::to_string(n));
  }
  return static_cast<std::size_t>(i < 0 ? i + n : i);
}

py::object PyRun::scan(long long i) const {
  const std::size_t k = index(i);
  Frame scratch;
  const Frame& f = run_->frameAt(k, scratch);
  if (!f.scan) return py::none();
  return py::cast(PyScan(*f.scan));
}

py::dict PyRun::parameters() const {
  if (!run_->meta || !run_->meta->parameters) return py::dict();
  return fromJson(parametersToJson(*run_->meta->parameters));
}

py::object PyRun::status() const {
  if (!run_->meta || run_->meta->status.empty()) return py::none();
  return py::str(run_->meta->status);
}

void bindRun(py::module_& m) {
  py::class_<PyRun>(m, "Run",
                    R"doc(A run: frames of one recording, paper-node file, ROS 2 bag or simulation.

Made by apfm.load, apfm.simulate and apfm.resolve; read-only. len(run) is its number of
frames; the arrays have one row per frame, frame 0 first.)doc")
      .def("__len__", &PyRun::size)
      .def_property_readonly("time_s", &PyRun::timeS,
                             "float64 [N]: seconds since frame 0 (NaN where a frame has none)")
      .def_property_readonly(
          "pose", &PyRun::pose,
          "float64 [N, 3]: x (m), y (m), yaw_deg, world frame; NaN rows where no pose")
      .def_property_readonly(
          "safe_angle_deg", &PyRun::safeAngleDeg,
          "float64 [N]: the safe direction (degrees, robot frame); NaN where none (a bag's "
          "frames are not solved: apfm.resolve(run) solves them)")
      .def("scan", &PyRun::scan, py::arg("i"),
           "Frame i's scan (apfm.Scan; negative i counts from the end), or None")
      .def_property_readonly("parameters", &PyRun::parameters,
                             "The parameters the run was made with, as a parameters file holds "
                             "them ({} when the file records none)")
      .def_property_readonly("status", &PyRun::status,
                             "How the run ended (reached, reached_wall_ahead, collision, stuck, "
                             "max_steps, timeout), or None when the file does not say")
      .def_property_readonly(
          "warnings", [](const PyRun& r) { return r.run().warnings; },
          "What the reader accepted but wants you to know (damaged chunks skipped, ...)")
      .def_property_readonly(
          "start_time_ns",
          [](const PyRun& r) -> py::object {
            if (!r.run().start_time_ns) return py::none();
            return py::int_(*r.run().start_time_ns);
          },
          "The clock time of frame 0 (ns since the epoch) for a bag, else None")
      .def(
          "save",
          [](const PyRun& r, const py::object& path) {
            const std::string out = pathOf(path, "save");
            py::gil_scoped_release nogil;
            bag::writeRecording(out, r.run());
          },
          py::arg("path"),
          "Writes the run as a recording, RUN.json or RUN.mcap, atomically (as apfm simulate "
          "and apfm resolve write them)")
      .def("__repr__", [](const PyRun& r) {
        std::string s = "<apfm.Run " + std::to_string(r.size()) + " frames";
        if (r.run().meta && !r.run().meta->status.empty()) s += ", " + r.run().meta->status;
        return s + ">";
      });
}

}  // namespace apfm::python
