#include "py_scan.h"

#include <cmath>
#include <limits>

#include "apfm/angles.h"
#include "apfm/error.h"

namespace apfm::python {

PyScan::PyScan(const py::array_t<double, py::array::c_style | py::array::forcecast>& ranges_m,
               double angle_min_deg, double angle_increment_deg, double range_max_m,
               double range_min_m)
    : range_min_m_(range_min_m) {
  if (ranges_m.ndim() != 1) throw Error("Scan: ranges: want a 1-D array of metres");
  if (!std::isfinite(range_max_m) || range_max_m <= 0.0) {
    throw Error("Scan: range_max: want a positive number of metres");
  }
  if (!std::isfinite(range_min_m) || range_min_m < 0.0 || range_min_m > range_max_m) {
    throw Error("Scan: range_min: want metres in [0, range_max]");
  }
  const auto n = static_cast<std::size_t>(ranges_m.shape(0));
  if (n == 0) throw Error("Scan: ranges: no beams");
  if (const std::string problem = scanBoundsProblem(angle_min_deg, angle_increment_deg, n);
      !problem.empty()) {
    throw Error("Scan: " + problem);
  }
  scan_.angle_min_rad = degToRad(angle_min_deg);
  scan_.increment_rad = degToRad(angle_increment_deg);
  scan_.range_max_m = range_max_m;
  scan_.ranges_m.resize(n);
  const double* in = ranges_m.data();
  for (std::size_t i = 0; i < n; ++i) {
    const double r = in[i];
    scan_.ranges_m[i] = std::isfinite(r) && r >= range_min_m && r <= range_max_m
                            ? r
                            : std::numeric_limits<double>::quiet_NaN();
  }
}

py::array_t<double> PyScan::ranges() const {
  py::array_t<double> out(static_cast<py::ssize_t>(scan_.size()));
  std::copy(scan_.ranges_m.begin(), scan_.ranges_m.end(), out.mutable_data());
  return out;
}

py::array_t<double> PyScan::anglesDeg() const {
  py::array_t<double> out(static_cast<py::ssize_t>(scan_.size()));
  double* o = out.mutable_data();
  for (std::size_t i = 0; i < scan_.size(); ++i) o[i] = tidyDeg(radToDeg(scan_.angleRad(i)));
  return out;
}

double PyScan::angleMinDeg() const { return tidyDeg(radToDeg(scan_.angle_min_rad)); }
double PyScan::angleIncrementDeg() const { return tidyDeg(radToDeg(scan_.increment_rad)); }
double PyScan::rangeMax() const {
  return scan_.range_max_m.value_or(std::numeric_limits<double>::quiet_NaN());
}

void bindScan(py::module_& m) {
  py::class_<PyScan>(
      m, "Scan",
      R"doc(One LiDAR sweep in the robot frame (x forward, y left, angles counter-clockwise).

Scan(ranges, angle_min_deg, angle_increment_deg, range_max, range_min=0.0)

ranges: metres, one per beam; beam i points at angle_min_deg + i * angle_increment_deg.
A reading that is NaN, infinite or outside [range_min, range_max] is "no return" (NaN), as a
ROS 2 LaserScan is read (REP 117). Raises apfm.Error for an empty or malformed scan.)doc")
      .def(py::init<const py::array_t<double, py::array::c_style | py::array::forcecast>&, double,
                    double, double, double>(),
           py::arg("ranges"), py::arg("angle_min_deg"), py::arg("angle_increment_deg"),
           py::arg("range_max"), py::arg("range_min") = 0.0)
      .def_property_readonly("ranges", &PyScan::ranges,
                             "float64 [N]: metres, NaN where the beam had no return")
      .def_property_readonly("angles_deg", &PyScan::anglesDeg,
                             "float64 [N]: each beam's angle, degrees, robot frame (not wrapped)")
      .def_property_readonly("angle_min_deg", &PyScan::angleMinDeg, "Beam 0's angle (degrees)")
      .def_property_readonly("angle_increment_deg", &PyScan::angleIncrementDeg,
                             "Angle between beams (degrees; may be negative)")
      .def_property_readonly("range_max", &PyScan::rangeMax,
                             "The sensor's range (metres; NaN when the file gave none)")
      .def_property_readonly("range_min", &PyScan::rangeMin,
                             "Readings below it were no return (metres)")
      .def("__len__", &PyScan::size)
      .def("__repr__", [](const PyScan& s) {
        return "<apfm.Scan " + std::to_string(s.size()) + " beams from " +
               py::repr(py::float_(s.angleMinDeg())).cast<std::string>() + " deg>";
      });
}

}  // namespace apfm::python
