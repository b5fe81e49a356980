#include "export/csv_tables.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <optional>

namespace {

std::string exact(double value) {
  if (!std::isfinite(value)) return {};
  std::array<char, 40> text{};
  std::snprintf(text.data(), text.size(), "%.17g", value);
  return text.data();
}

/// Scans keep angles in radians; files write degrees, mostly whole or short decimals. Converting
/// back lands within rounding of the written value, which is restored when that close.
double beamDegrees(const apfm::Scan& scan, std::size_t beam) {
  const double deg = scan.angleRad(beam) * 180.0 / std::numbers::pi;
  const double rounded = std::round(deg * 1e6) / 1e6;
  return std::abs(deg - rounded) < 1e-9 ? rounded : deg;
}

}  // namespace

std::string forcesCsv(const apfm::Frame& frame) {
  std::map<double, std::array<std::optional<double>, 3>> rows;
  const std::array<const apfm::FieldSeries*, 3> fields{&frame.repulsive, &frame.attractive,
                                                       &frame.total};
  for (std::size_t f = 0; f < fields.size(); ++f) {
    for (const apfm::FieldSample& sample : *fields[f]) rows[sample.angle_deg][f] = sample.magnitude;
  }
  std::string out = "angle_deg,repulsive,attractive,total\n";
  for (const auto& [angle, cells] : rows) {
    out += exact(angle);
    for (const std::optional<double>& cell : cells) {
      out += ',';
      if (cell) out += exact(*cell);
    }
    out += '\n';
  }
  return out;
}

std::string scanCsv(const apfm::Scan& scan) {
  std::string out = "angle_deg,range\n";
  for (std::size_t i = 0; i < scan.size(); ++i) {
    out += exact(beamDegrees(scan, i));
    out += ',';
    out += exact(scan.ranges_m[i]);
    out += '\n';
  }
  return out;
}
