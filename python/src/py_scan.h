#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "apfm/scan.h"

namespace apfm::python {

namespace py = pybind11;

/// apfm.Scan: one LiDAR sweep (robot frame, degrees outside, radians inside as apfm::Scan).
/// Beam i points at angle_min_deg + i * angle_increment_deg; a reading that is not finite or
/// lies outside [range_min, range_max] is no return (NaN), as a bag's LaserScan is read (REP 117).
class PyScan {
 public:
  /// Throws apfm::Error for no beams, a bad range or a scan outside the planners' bounds.
  PyScan(const py::array_t<double, py::array::c_style | py::array::forcecast>& ranges_m,
         double angle_min_deg, double angle_increment_deg, double range_max_m, double range_min_m);
  /// A scan as a reader or the simulator made it (kept as it is).
  explicit PyScan(Scan scan) : scan_(std::move(scan)) {}

  const Scan& scan() const { return scan_; }
  py::array_t<double> ranges() const;
  py::array_t<double> anglesDeg() const;
  double angleMinDeg() const;
  double angleIncrementDeg() const;
  /// The sensor's range (NaN when the source gave none).
  double rangeMax() const;
  double rangeMin() const { return range_min_m_; }
  std::size_t size() const { return scan_.size(); }

 private:
  Scan scan_;
  double range_min_m_ = 0.0;
};

void bindScan(py::module_& m);

}  // namespace apfm::python
