#include "apfm/bench/paper_file.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "apfm/angles.h"
#include "apfm/bench/room_scans.h"
#include "apfm/json_file.h"
#include "apfm/planner.h"

namespace apfm::bench {
namespace {

// The node's own key order (repulsive, attractive, total): ordered_json keeps it.
using Json = nlohmann::ordered_json;

Json degrees(double angle_rad) {
  const double deg = tidyDeg(radToDeg(angle_rad));
  if (deg == std::round(deg)) return Json(static_cast<long long>(deg));  // the node writes ints
  return Json(deg);
}

Json series(const std::vector<double>& angles_rad, const std::vector<double>& values) {
  Json arr = Json::array();
  for (std::size_t i = 0; i < values.size(); ++i) {
    arr.push_back(Json{{"angle", degrees(angles_rad[i])}, {"magnitude", values[i]}});
  }
  return arr;
}

}  // namespace

std::string paperForcesText(std::size_t scans, std::uint64_t seed,
                            const SyntheticScanOptions& options) {
  const Parameters params;
  const auto planner = makePlanner(params);
  Json forces = Json::array();
  Json lidar = Json::array();
  Solution s;
  for (const Scan& scan : makeSyntheticScans(scans, seed, params, options)) {
    planner->solveInto(scan, s);
    forces.push_back(Json{{"repulsive", series(s.angles_rad, s.repulsive)},
                          {"attractive", series(s.angles_rad, s.attractive)},
                          {"total", series(s.angles_rad, s.total)}});
    Json samples = Json::array();
    for (std::size_t i = 0; i < scan.size(); ++i) {
      const double r = scan.ranges_m[i];
      samples.push_back(Json{{"angle", degrees(scan.angleRad(i))},
                             {"distance", std::isfinite(r) ? r : params.range_max}});
    }
    lidar.push_back(Json{{"samples", std::move(samples)}});
  }
  const Json doc = {{"forces", std::move(forces)}, {"lidar", std::move(lidar)}};
  return doc.dump(4) + "\n";
}

std::size_t writePaperForcesFile(const std::string& path, std::size_t scans, std::uint64_t seed,
                                 const SyntheticScanOptions& options) {
  const std::string text = paperForcesText(scans, seed, options);
  writeFileAtomic(path, text);
  return text.size();
}

}  // namespace apfm::bench
