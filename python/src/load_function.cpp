#include <pybind11/stl.h>

#include "apfm/bag/run_reader.h"
#include "apfm/run_resolver.h"
#include "bindings.h"
#include "py_run.h"
#include "python_parameters.h"

namespace apfm::python {
namespace {

PyRun load(const py::object& path, const std::optional<std::string>& scan_topic,
           const std::optional<std::string>& odom_topic) {
  const std::string file = pathOf(path, "load");
  bag::LoadOptions options;
  options.topics.scan_topic = scan_topic.value_or("");
  options.topics.odom_topic = odom_topic.value_or("");
  // float32 scans as a bag holds them, as `apfm resolve` and the plotter read bags: half the
  // memory; Run.scan(i) expands one at a time.
  options.compact_scans = true;
  Run run;
  {
    py::gil_scoped_release nogil;
    run = bag::loadRun(file, options);
  }
  const py::object warn = py::module_::import("warnings").attr("warn");
  for (const auto& w : run.warnings)
    warn(w, py::module_::import("builtins").attr("RuntimeWarning"));
  return PyRun(std::move(run), file);
}

PyRun resolve(const PyRun& in, const py::object& params, const py::kwargs& overrides) {
  const Run& run = in.run();
  // As `apfm resolve`: the run's own parameters, or the defaults with a bag's sensor range.
  const ResolveBase base = resolveBase(run);
  const Parameters p = callParameters(params, overrides, base.sensor_range_m, base.parameters);
  Run out;
  {
    py::gil_scoped_release nogil;
    out = resolveRun(run, p, in.source());
  }
  return PyRun(std::move(out), in.source());
}

}  // namespace

void bindLoad(py::module_& m) {
  m.def("load", &load, py::arg("path"), py::arg("scan_topic") = py::none(),
        py::arg("odom_topic") = py::none(),
        R"doc(Reads any file the programs read: a recording (JSON or MCAP), a file of the paper's
ROS 2 node, or a ROS 2 bag (a folder with metadata.yaml, a .db3 or a .mcap), with the same
reader as `apfm inspect`, `apfm resolve` and the plotter. What a file is comes from its
first bytes.

scan_topic, odom_topic: a bag's topics (default: the only LaserScan / Odometry topic, or
/scan and /odom among several). A bag's frames carry scans, times and poses but are not
solved (apfm.resolve solves them). Damage that was skipped is a RuntimeWarning.
Raises apfm.Error with the command line's one-line message.)doc");
  m.def("resolve", &resolve, py::arg("run"), py::arg("params") = py::none(),
        R"doc(Solves every scan of a run again, as `apfm resolve` does: the run's own parameters
(a recording's), or the defaults with a bag's sensor range, are the base; then `params`
(a dict as a parameters file holds it, or its path), then keyword overrides (threshold=,
gamma=, kernel=, method=, ...). Any method: one without fields (dwa, vfh, ftg, exec:) decides
the frames again in order from their poses, scans and recorded motion. Returns a new Run;
times and poses are kept.)doc");
}

}  // namespace apfm::python
