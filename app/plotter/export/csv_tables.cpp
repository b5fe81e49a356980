#include "export/csv_tables.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <optional>

namespace apfm::plotter {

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

/// The rows of forcesCsv over several frames: three cells per frame (a null frame leaves its
/// cells empty), columns named with `suffix(n)` for the n-th frame.
template <typename Suffix>
std::string fieldRows(const std::vector<const apfm::Frame*>& frames, Suffix suffix) {
  std::map<double, std::vector<std::optional<double>>> rows;
  for (std::size_t n = 0; n < frames.size(); ++n) {
    if (!frames[n]) continue;
    const std::array<const apfm::FieldSeries*, 3> fields{&frames[n]->repulsive,
                                                         &frames[n]->attractive, &frames[n]->total};
    for (std::size_t f = 0; f < fields.size(); ++f) {
      for (const apfm::FieldSample& sample : *fields[f]) {
        auto& cells = rows[sample.angle_deg];
        cells.resize(3 * frames.size());
        cells[3 * n + f] = sample.magnitude;
      }
    }
  }
  std::string out = "angle_deg";
  for (std::size_t n = 0; n < frames.size(); ++n) {
    for (const char* name : {"repulsive", "attractive", "total"}) out += "," + (name + suffix(n));
  }
  out += '\n';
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

}  // namespace

std::string forcesCsv(const apfm::Frame& frame) {
  return fieldRows({&frame}, [](std::size_t) { return std::string(); });
}

std::string comparisonForcesCsv(const std::vector<const apfm::Frame*>& frames) {
  return fieldRows(frames, [](std::size_t n) { return "_" + std::to_string(n + 1); });
}

std::string seriesCsv(const std::vector<FrameFacts>& facts) {
  std::string out =
      "frame,time_s,safe_angle_deg,min_range_m,obstacles,repulsive_peak,clearance_m\n";
  const auto cell = [](const std::optional<double>& value) {
    return value ? exact(*value) : std::string();
  };
  for (const FrameFacts& f : facts) {
    out += std::to_string(f.frame) + ',' + cell(f.time_s) + ',' + cell(f.safe_angle_deg) + ',' +
           cell(f.min_range_m) + ',' + std::to_string(f.obstacles) + ',' + exact(f.repulsive_peak) +
           ',' + cell(f.clearance_m) + '\n';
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

}  // namespace apfm::plotter
