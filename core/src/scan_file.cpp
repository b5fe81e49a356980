#include "apfm/scan_file.h"

#include <cmath>

#include "apfm/angles.h"
#include "apfm/json_file.h"

namespace apfm {

Scan scanFromJson(const nlohmann::json& value, const JsonPath& where) {
  Scan scan;
  where.object(value);
  const double min_deg = where.key("angle_min_deg").number(where.required(value, "angle_min_deg"));
  const double inc_deg =
      where.key("angle_increment_deg").number(where.required(value, "angle_increment_deg"));
  if (inc_deg == 0.0) where.key("angle_increment_deg").fail("the increment must not be zero");
  scan.angle_min_rad = degToRad(min_deg);
  scan.increment_rad = degToRad(inc_deg);
  if (auto it = value.find("range_max"); it != value.end() && !it->is_null()) {
    const double r = where.key("range_max").number(*it);
    if (r <= 0.0) where.key("range_max").fail("must be a positive length (m)");
    scan.range_max_m = r;
  }
  const JsonPath rp = where.key("ranges");
  const nlohmann::json& ranges = rp.array(where.required(value, "ranges"));
  if (ranges.empty()) rp.fail("a scan needs at least one beam");
  if (const std::string problem = scanBoundsProblem(min_deg, inc_deg, ranges.size());
      !problem.empty()) {
    where.fail(problem);
  }
  scan.ranges_m.reserve(ranges.size());
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    scan.ranges_m.push_back(rp.index(i).numberOrNull(ranges[i]));
  }
  return scan;
}

Scan readScanFile(const std::string& path) {
  return scanFromJson(readJsonFile(path), JsonPath(path));
}

nlohmann::json scanToJson(const Scan& scan) {
  nlohmann::json j;
  j["angle_min_deg"] = tidyDeg(radToDeg(scan.angle_min_rad));
  j["angle_increment_deg"] = tidyDeg(radToDeg(scan.increment_rad));
  if (scan.range_max_m) j["range_max"] = *scan.range_max_m;
  nlohmann::json ranges = nlohmann::json::array();
  for (double r : scan.ranges_m) {
    if (std::isfinite(r) && r > 0.0)
      ranges.push_back(r);
    else
      ranges.push_back(nullptr);
  }
  j["ranges"] = std::move(ranges);
  return j;
}

}  // namespace apfm
