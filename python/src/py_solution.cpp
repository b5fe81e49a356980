#include "py_solution.h"

#include "apfm/angles.h"
#include "apfm/forces_file.h"
#include "python_json.h"

namespace apfm::python {

namespace {

/// Solutions Python has dropped, kept for the next solve. Guarded by the GIL (taken and given
/// back with it held); a few are enough for a loop that keeps the last few.
std::vector<std::unique_ptr<Solution>>& spareSolutions() {
  static std::vector<std::unique_ptr<Solution>> spare;
  return spare;
}

}  // namespace

PySolution::PySolution() {
  auto& spare = spareSolutions();
  if (spare.empty()) {
    s_ = std::make_unique<Solution>();
  } else {
    s_ = std::move(spare.back());
    spare.pop_back();
  }
}

PySolution::~PySolution() {
  if (!s_) return;  // moved from
  auto& spare = spareSolutions();
  if (spare.size() < 8) spare.push_back(std::move(s_));
}

double PySolution::safeAngleDeg() const { return apfm::safeAngleDeg(*s_); }

py::array_t<double> PySolution::anglesDeg() const {
  py::array_t<double> out(static_cast<py::ssize_t>(s_->angles_rad.size()));
  double* o = out.mutable_data();
  for (std::size_t i = 0; i < s_->angles_rad.size(); ++i) {
    o[i] = tidyDeg(radToDeg(s_->angles_rad[i]));
  }
  return out;
}

py::array_t<double> PySolution::array(const std::vector<double>& v) {
  py::array_t<double> out(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

py::list PySolution::obstacles() const { return fromJson(obstaclesToJson(s_->obstacles)); }

void bindSolution(py::module_& m) {
  py::class_<PySolution>(m, "Solution",
                         R"doc(The fields and the safe direction of one scan (apfm.solve).

The arrays have one value per beam, as `apfm fields` prints them: angles_deg, repulsive,
attractive, total; obstacles is a list of dicts (center_deg, width_deg, distance, sigma_deg,
amplitude, first_beam, count).)doc")
      .def_property_readonly("safe_angle_deg", &PySolution::safeAngleDeg,
                             "The safe direction: degrees, robot frame, (-180, 180]")
      .def_property_readonly("safe_index", &PySolution::safeIndex,
                             "The beam of the smallest total (the safe direction's)")
      .def_property_readonly("angles_deg", &PySolution::anglesDeg,
                             "float64 [N]: the beams' angles as the scan gives them (degrees)")
      .def_property_readonly("repulsive", &PySolution::repulsive, "float64 [N]")
      .def_property_readonly("attractive", &PySolution::attractive, "float64 [N]")
      .def_property_readonly("total", &PySolution::total, "float64 [N]: repulsive + attractive")
      .def_property_readonly("obstacles", &PySolution::obstacles,
                             "list of dict: the obstacles found, as `apfm fields` prints them")
      .def("__len__", &PySolution::size)
      .def("__repr__", [](const PySolution& s) {
        return "<apfm.Solution safe_angle_deg=" +
               py::repr(py::float_(s.safeAngleDeg())).cast<std::string>() + ">";
      });
}

}  // namespace apfm::python
